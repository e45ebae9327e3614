#!/usr/bin/python3
"""Amplitude spectrum of a `monotower simulate` run on a period axis, with the direct eigenperiods marked and
labelled by kind (structural / sloshing / mixed).

Usage: /usr/bin/python3 tools/plot_spectrum.py output/draugen-free-decay.h5 [-o spectrum.png]
       [--channel tip/displacement] [--linear]

Uses /spectrum/frequency (Hz) and /spectrum/amplitude written by `monotower verify` when they are for the
chosen channel; otherwise computes the same spectrum here (mean removed, periodic Hann window, 4x zero
padding, one-sided, divided by the coherent gain). The direct periods are those verify checked against
(/verification@reference), else /eigen/coupled_periods with /eigen/coupled_kinds (/eigen/heave_period
for the heave channel). Reads the file with h5py only.
"""
import argparse

import h5py
import matplotlib
import matplotlib.ticker
import numpy as np

import figure_file  # tools/figure_file.py, beside this script

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KIND_COLOURS = {"structural": "C3", "sloshing": "C0", "mixed": "C4", "heave": "C2"}


def strings(ds):
    return [s.decode() if isinstance(s, bytes) else str(s) for s in ds[()]]


def spectrum(t, x):
    """One-sided amplitude spectrum as in src/spectral/AmplitudeSpectrum.hpp."""
    n = len(x)
    w = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(n) / n)
    a = 2 * np.abs(np.fft.rfft((x - x.mean()) * w, 4 * n)) / w.sum()
    return np.fft.rfftfreq(4 * n, t[1] - t[0]), a


def direct_periods(f, channel):
    """[(label, period, kind)] of the reference the record is checked against."""
    kinds = strings(f["/eigen/coupled_kinds"]) if "/eigen/coupled_kinds" in f else []
    if channel == "heave/displacement":
        return [("Tc0", float(f["/eigen/heave_period"][0]), "heave")]
    ref = str(f["/verification"].attrs.get("reference", "")) if "/verification" in f else ""
    if ref.endswith("frozen_periods") and "/eigen/frozen_labels" in f:
        out = []
        for label, period in zip(strings(f["/eigen/frozen_labels"]), f["/eigen/frozen_periods"][()]):
            if label == "Tc0":
                continue
            n = int(label[2:])
            out.append((label, float(period), kinds[n - 1] if n - 1 < len(kinds) else "unclassified"))
        return out
    periods = f["/eigen/coupled_periods"][()]
    return [(f"Tc{i + 1}", float(p), kinds[i] if i < len(kinds) else "unclassified") for i, p in enumerate(periods)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file", help="HDF5 output of monotower simulate (after monotower verify, or not)")
    ap.add_argument("-o", "--output", default=None, help="PNG (default: FILE without .h5 + _spectrum.png)")
    ap.add_argument("--channel", default=None, help="time history (default: the one verify used, else the tip)")
    ap.add_argument("--linear", action="store_true", help="linear amplitude axis (default logarithmic)")
    a = ap.parse_args()
    with h5py.File(a.file, "r") as f:
        verified = str(f["/verification"].attrs.get("channel", "")) if "/verification" in f else ""
        channel = (a.channel or verified or "tip/displacement").strip("/")
        units = f["/" + channel].attrs.get("units", "")
        stored = "/spectrum/amplitude" in f and str(f["/spectrum/amplitude"].attrs.get("channel", "")) == channel
        if stored:
            freq, amp = f["/spectrum/frequency"][()], f["/spectrum/amplitude"][()]
        else:
            freq, amp = spectrum(f["/time"][()], f["/" + channel][()])
        direct = direct_periods(f, channel)
        ref = str(f["/verification"].attrs.get("reference", "/eigen/coupled_periods")) if verified else (
            "/eigen/heave_period" if channel == "heave/displacement" else "/eigen/coupled_periods")
        found = {}
        if verified == channel and "/verification/label" in f:
            for label, tfft in zip(strings(f["/verification/label"]), f["/verification/fft_period"][()]):
                if tfft > 0:
                    found[label] = float(tfft)
    keep = freq > 0
    period, amp = 1.0 / freq[keep], amp[keep]
    # The span: around the detected peaks, else around the direct periods.
    marks = [p for _, p, _ in direct]
    span = list(found.values()) or marks[:6]
    lo, hi = 0.7 * min(span), 1.4 * max(span)
    shown = [(lab, p, k) for lab, p, k in direct if lo <= p <= hi]
    inside = (period >= lo) & (period <= hi)
    fig, ax = plt.subplots(figsize=(8.0, 4.6), dpi=150)
    ax.plot(period[inside], amp[inside], color="k", lw=0.6, label=f"|FFT| of /{channel}", zorder=2)
    if not a.linear:
        ax.set_yscale("log")
        top = amp[inside].max() if inside.any() and amp[inside].max() > 0 else 1.0
        ax.set_ylim(top * 1e-5, top * 30)
    ymax = ax.get_ylim()[1]
    seen = set()
    for label, p, kind in shown:
        colour = KIND_COLOURS.get(kind, "0.5")
        ax.axvline(p, color=colour, lw=0.9, ls="--", label=kind if kind not in seen else None, zorder=1)
        seen.add(kind)
        mark = " *" if label in found else ""
        ax.text(p, ymax / 1.3 if not a.linear else 0.98 * ymax, f"{label.replace('Tc', 'T_c')} = {p:.4f} s{mark}",
                color=colour, fontsize=6.5, rotation=90, ha="right", va="top")
    ax.set_xscale("log")
    ax.set_xlim(lo, hi)
    coarse = (0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.7, 1, 1.5, 2, 3, 4, 5, 7, 10, 15, 20, 30)
    fine = (0.1, 0.12, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.6, 0.7, 0.8, 1, 1.2, 1.4, 1.6, 1.8, 2,
            2.2, 2.5, 3, 3.5, 4, 4.5, 5, 6, 7, 8, 10, 12, 15, 20, 30)
    ticks = [t for t in (fine if hi / lo < 4 else coarse) if lo <= t <= hi]
    ax.set_xticks(ticks)
    ax.set_xticklabels([f"{t:g}" for t in ticks])
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("period 1/f [s]")
    ax.set_ylabel(f"amplitude [{units}]")
    ax.set_title(f"{a.file}: amplitude spectrum of /{channel}\ndashed: direct periods ({ref}); *: a peak verify "
                 "paired with it", fontsize=8)
    ax.grid(True, which="both", lw=0.3)
    ax.legend(loc="center right", fontsize=8)
    figure_file.save(fig, a.output, a.file, "_spectrum.png")


if __name__ == "__main__":
    main()
