#!/usr/bin/python3
"""Response spectra of an earthquake run (issue 20): the record's PSA (/ground/record_spectrum, dashed) and the
deck's floor response spectrum (/floor_spectrum, solid), one curve per damping, on a log period axis, with the
structure's periods marked (/eigen/frozen_periods: the periods of what was integrated, labelled Tc1, Tc2, ...
from /eigen/frozen_labels when present). A second panel shows the spectral displacement SD of both.
Also draws the output of `monotower response-spectrum -o FILE.h5|FILE.csv` (record spectra only, no periods).

Usage: /usr/bin/python3 tools/plot_spectra.py output/draugen-earthquake.h5 [-o spectra.png] [--modes N]
Reads the file with h5py (or numpy for a CSV) only; writes FILE_spectra.png beside the input unless -o.
"""
import argparse

import h5py
import matplotlib
import numpy as np

import figure_file  # tools/figure_file.py, beside this script

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(group):
    """{damping: (period, psa, sd)} of the datasets period, damping, psa, sd of an HDF5 group or CSV table."""
    out = {}
    for z in np.unique(group["damping"]):
        sel = group["damping"] == z
        out[float(z)] = (group["period"][sel], group["psa"][sel], group["sd"][sel])
    return out


def read(path):
    """(record spectra, floor spectra or None, [(label, period)], title)."""
    if path.endswith(".csv"):
        d = np.genfromtxt(path, delimiter=",", names=True, comments="#")
        return rows({k: d[k] for k in ("period", "damping", "psa", "sd")}), None, [], path
    with h5py.File(path, "r") as f:
        def table(g):
            return {k: f[g + "/" + k][()] for k in ("period", "damping", "psa", "sd")}
        if "/floor_spectrum" not in f:  # a response-spectrum file: datasets at the root
            return rows(table("")), None, [], figure_file.text(f.attrs.get("record", path))
        record = rows(table("/ground/record_spectrum")) if "/ground/record_spectrum" in f else None
        floor = rows(table("/floor_spectrum"))
        periods = list(f["/eigen/frozen_periods"][()]) if "/eigen/frozen_periods" in f else []
        labels = (figure_file.strings(f["/eigen/frozen_labels"]) if "/eigen/frozen_labels" in f
                  else [f"T{i + 1}" for i in range(len(periods))])
        name = figure_file.toml_name(f.attrs.get("scenario", "")) or path
        return record, floor, list(zip(labels, periods)), name


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file")
    ap.add_argument("-o", "--output")
    ap.add_argument("--modes", type=int, default=8, help="structure periods marked (default 8)")
    a = ap.parse_args()
    record, floor, periods, name = read(a.file)
    fig, axes = plt.subplots(2, 1, figsize=(8, 8), sharex=True)
    for ax, k, unit in ((axes[0], 1, "PSA [m/s²]"), (axes[1], 2, "SD [m]")):
        for i, (z, curves) in enumerate(sorted((record or {}).items())):
            ax.plot(curves[0], curves[k], "--", color=f"C{i}", label=f"record, ζ = {z:g}")
        for i, (z, curves) in enumerate(sorted((floor or {}).items())):
            ax.plot(curves[0], curves[k], "-", color=f"C{i}", label=f"deck (floor), ζ = {z:g}")
        ax.set_xscale("log")
        marked = [(label, T) for label, T in periods[: a.modes] if T > 0]
        for _, T in marked:
            ax.axvline(T, color="0.5", lw=0.8, ls=":")
        if ax is axes[0] and marked:
            levels = figure_file.staggered_labels(ax, [T for _, T in marked], [lb for lb, _ in marked],
                                                  ["0.3"] * len(marked))
            axes[0].set_title(f"response spectra: {name}", pad=14 + 12 * levels)
        ax.set_ylabel(unit)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[1].set_xlabel("period T [s]")
    if not periods:
        axes[0].set_title(f"response spectra: {name}")
    figure_file.save(fig, a.output, a.file[:-4] if a.file.endswith(".csv") else a.file, "_spectra.png")


if __name__ == "__main__":
    main()
