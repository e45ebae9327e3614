#!/usr/bin/python3
"""Amplitude spectrum of a `monotower simulate` run on a log period axis, with the direct eigenperiods marked
and labelled by kind (structural / sloshing / mixed / heave) and the modes verify matched starred.

Usage: /usr/bin/python3 tools/plot_spectrum.py output/draugen-free-decay.h5 [-o spectrum.png]
       [--channel tip/displacement] [--linear] [--periods LO HI]

Uses /spectrum/frequency (Hz) and /spectrum/amplitude written by `monotower verify` when they are for the
chosen channel; otherwise computes the same spectrum here (mean removed, periodic Hann window, 4x zero
padding, one-sided, divided by the coherent gain). The direct periods are those verify checked against
(/verification@reference), else /eigen/coupled_periods with /eigen/coupled_kinds (/eigen/heave_period
for the heave channel). A label carries `*` only when verify paired a peak with that mode and the mode
passed (/verification/passed = 1); the modes verify failed are named in the title. A wave run also marks
the wave period (regular) or the peak period Tp (irregular). The span covers the first six direct periods
and every peak verify found (and the wave period), with margins; `--periods` overrides it. On an irregular
sea the raw FFT (grey) is a band of noise; the RMS over bands of 1 % of the period is drawn over it. Reads
the file with h5py only.
"""
import argparse

import h5py
import matplotlib
import numpy as np

import figure_file  # tools/figure_file.py, beside this script

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KIND_COLOURS = {"structural": "C3", "sloshing": "C0", "mixed": "C4", "heave": "C2"}
strings = figure_file.strings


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


def verify_rows(f, channel):
    """({label: fft period} of the modes verify matched and passed, [labels verify failed]) on `channel`."""
    matched, failed = {}, []
    if "/verification/label" not in f or figure_file.text(f["/verification"].attrs.get("channel", "")).strip(
            "/") != channel:
        return matched, failed
    passed = f["/verification/passed"][()] if "/verification/passed" in f else None
    for i, (label, tfft) in enumerate(zip(strings(f["/verification/label"]), f["/verification/fft_period"][()])):
        ok = passed is None or passed[i] == 1
        if ok and tfft > 0:
            matched[label] = float(tfft)
        elif not ok and label not in failed:  # a wave run's many peaks fail under the same few labels
            failed.append(label)
    return matched, failed


def wave_period(f):
    """(label, period) of the regular wave's period or the sea's peak period, or None."""
    if "/wave/elevation" not in f:
        return None
    at = f["/wave/elevation"].attrs
    if "period" in at:
        return "wave period", float(at["period"])
    if "tp" in at:
        return "Tp", float(at["tp"])
    return None


def band_rms(period, amp, width=0.01):
    """(centres, RMS of amp) over consecutive bands of period of relative width `width`."""
    if period.size == 0:
        return period, amp
    edges = np.exp(np.arange(np.log(period.min()), np.log(period.max()) + width, width))
    k = np.digitize(period, edges)
    centres, values = [], []
    for b in np.unique(k):
        sel = k == b
        centres.append(np.exp(np.log(period[sel]).mean()))
        values.append(np.sqrt(np.mean(amp[sel] ** 2)))
    return np.array(centres), np.array(values)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file", help="HDF5 output of monotower simulate (after monotower verify, or not)")
    ap.add_argument("-o", "--output", default=None, help="PNG (default: FILE without .h5 + _spectrum.png)")
    ap.add_argument("--channel", default=None, help="time history (default: the one verify used, else the tip)")
    ap.add_argument("--linear", action="store_true", help="linear amplitude axis (default logarithmic)")
    ap.add_argument("--periods", nargs=2, type=float, default=None, metavar=("LO", "HI"),
                    help="period span in s (default: the direct periods and the peaks found)")
    a = ap.parse_args()
    with h5py.File(a.file, "r") as f:
        verified = figure_file.text(f["/verification"].attrs.get("channel", "")) if "/verification" in f else ""
        channel = (a.channel or verified or "tip/displacement").strip("/")
        if "/" + channel not in f:
            raise SystemExit(f"{a.file}: no time history /{channel}")
        units = figure_file.text(f["/" + channel].attrs.get("units", ""))
        stored = "/spectrum/amplitude" in f and figure_file.text(
            f["/spectrum/amplitude"].attrs.get("channel", "")).strip("/") == channel
        if stored:
            freq, amp = f["/spectrum/frequency"][()], f["/spectrum/amplitude"][()]
        else:
            freq, amp = spectrum(f["/time"][()], f["/" + channel][()])
        direct = direct_periods(f, channel)
        ref = figure_file.text(f["/verification"].attrs.get("reference", "/eigen/coupled_periods")) if verified \
            else ("/eigen/heave_period" if channel == "heave/displacement" else "/eigen/coupled_periods")
        found, failed = verify_rows(f, channel)
        wave = wave_period(f)
        irregular = "/wave/elevation" in f and figure_file.text(f["/wave/elevation"].attrs.get("kind", "")) != \
            "regular"
        name = figure_file.toml_name(f.attrs.get("scenario", ""))
    keep = freq > 0
    period, amp = 1.0 / freq[keep], amp[keep]
    marks = [p for _, p, _ in direct]
    span = marks[:6] + list(found.values()) + ([wave[1]] if wave else [])
    lo, hi = a.periods or (0.8 * min(span), 1.3 * max(span))
    lo, hi = max(lo, period.min()), min(hi, period.max())
    shown = [(lab, p, k) for lab, p, k in direct if lo <= p <= hi]
    inside = (period >= lo) & (period <= hi)
    fig, ax = plt.subplots(figsize=(10.0, 4.8), dpi=140)
    if irregular:  # a long random record: the raw FFT is a band of noise; its RMS in 1 % bands reads
        ax.plot(period[inside], amp[inside], color="0.75", lw=0.4, label=f"|FFT| of /{channel}", zorder=2)
        pc, ac = band_rms(period[inside], amp[inside])
        ax.plot(pc, ac, color="k", lw=1.0, label="RMS over 1 % bands of period", zorder=3)
    else:
        ax.plot(period[inside], amp[inside], color="k", lw=0.6, label=f"|FFT| of /{channel}", zorder=2)
    if not a.linear:
        ax.set_yscale("log")
        top = amp[inside].max() if inside.any() and amp[inside].max() > 0 else 1.0
        # Five decades; seven under a wave, whose forced response dwarfs the transient's eigenperiod peaks.
        ax.set_ylim(top * (1e-7 if wave else 1e-5), top * 3)
    seen = set()
    for label, p, kind in shown:
        colour = KIND_COLOURS.get(kind, "0.5")
        ax.axvline(p, color=colour, lw=0.9, ls="--", label=kind if kind not in seen else None, zorder=1)
        seen.add(kind)
    if wave and lo <= wave[1] <= hi:
        ax.axvline(wave[1], color="0.45", lw=2.0, alpha=0.5, label=f"{wave[0]} {wave[1]:g} s", zorder=1)
    figure_file.period_axis(ax, lo, hi)
    ax.set_xlabel("period 1/f [s]")
    ax.set_ylabel(f"amplitude [{units}]")
    verdict = ("*: verify paired a peak with the mode and it passed" if found else
               "no mode matched by verify" if verified.strip("/") == channel else "verify not run on this channel")
    if failed:
        verdict += "; verify FAILED " + ", ".join(failed)
    ax.grid(True, which="major", lw=0.3)
    ax.grid(True, which="minor", axis="x", lw=0.2)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    title = f"{name or a.file}: amplitude spectrum of /{channel}\ndashed: direct periods ({ref}); {verdict}"
    ax.set_title(title, fontsize=8)
    fig.tight_layout()
    # The labels on the final layout, then room above them for the title.
    levels = figure_file.staggered_labels(
        ax, [p for _, p, _ in shown],
        [f"{figure_file.math_name(lab)}{' *' if lab in found else ''} {p:.4g} s" for lab, p, _ in shown],
        [KIND_COLOURS.get(k, "0.5") for _, _, k in shown], fontsize=6.5, step=0.065)
    ax.set_title(title, fontsize=8, pad=6 + 13 * levels)
    fig.subplots_adjust(top=fig.subplotpars.top - 0.035 * levels)
    figure_file.save(fig, a.output, a.file, "_spectrum.png", layout=False)


if __name__ == "__main__":
    main()
