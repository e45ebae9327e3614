#!/usr/bin/python3
"""Draw a `monotower sweep` table as a PNG in the style of figures 8-13 of Faltinsen & Timokha (2016).

Usage: /usr/bin/python3 tools/plot_sweep.py output/sweep.csv [-o sweep.png] [--log | --linear]
       [--observed LO HI] [--ymax T]

Structural periods T_k solid, natural sloshing periods T_sk dashed, coupled periods T_ck dotted, each
curve named at its right end (T1, Ts1, Tc1, ...). The parameter's unit and the spacing of the values
(linear or logarithmic, `--log` of the sweep) are read from the HDF5 file the sweep writes beside the CSV
(/parameter@units, the root attribute `spacing`), else from a `[unit]` in the CSV's first header, else
the axis says "SI"; `--log`/`--linear` override the spacing. T0 and Tc0 (heave) are drawn only with
`--heave`.
"""
import argparse
import csv
import os
import re

import h5py
import matplotlib

import figure_file  # tools/figure_file.py, beside this script

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def header_name(h):
    """`T1 [s]` -> (`T1`, `s`); `T1` -> (`T1`, None)."""
    m = re.fullmatch(r"\s*(.*?)\s*\[(.*)\]\s*", h)
    return (m.group(1), m.group(2)) if m else (h.strip(), None)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("-o", "--output", default=None, help="PNG (default: the CSV's name with .png)")
    ap.add_argument("--log", action="store_true", help="logarithmic parameter axis (default: from the file)")
    ap.add_argument("--linear", action="store_true", help="linear parameter axis (default: from the file)")
    ap.add_argument("--heave", action="store_true", help="also the heave periods T0 and Tc0")
    ap.add_argument("--ymax", type=float, default=None, help="top of the period axis (s)")
    ap.add_argument("--observed", nargs=2, type=float, default=None, metavar=("LO", "HI"),
                    help="shade an observed period range, e.g. 3.9 4.3 (Draugen)")
    a = ap.parse_args()
    with open(a.csv) as f:
        rows = list(csv.reader(f))
    head, data = [header_name(h) for h in rows[0]], rows[1:]
    param, units = head[0]
    spacing = None
    h5 = a.csv.rsplit(".", 1)[0] + ".h5"
    if os.path.exists(h5):
        with h5py.File(h5, "r") as f:
            spacing = figure_file.text(f.attrs.get("spacing", "")) or None
            if "/parameter" in f:
                u = figure_file.text(f["/parameter"].attrs.get("units", ""))
                if u and not u.startswith("SI units"):  # files before the key's unit was written say "SI units of"
                    units = u
    log = a.log or (not a.linear and spacing == "logarithmic")
    x = [float(r[0]) for r in data]
    fig, ax = plt.subplots(figsize=(8.0, 5.2), dpi=140)
    styles = {"Tc": (":", "C3", 1.3, "coupled $T_{ck}$"), "Ts": ("--", "C0", 1.0, "sloshing $T_{sk}$"),
              "T": ("-", "k", 1.4, "structural $T_k$"), "heave": ("-.", "C2", 1.0, "heave $T_0$, $T_{c0}$")}
    seen = set()
    ends = []
    for j, (name, _) in enumerate(head):
        if j == 0 or name.endswith(("_kind", "_error")) or (name in ("T0", "Tc0") and not a.heave):
            continue
        y = [float(r[j]) for r in data]
        family = "heave" if name in ("T0", "Tc0") else "Tc" if name.startswith("Tc") else \
            "Ts" if name.startswith("Ts") else "T"
        ls, colour, lw, label = styles[family]
        ax.plot(x, y, ls, color=colour, lw=lw, label=label if family not in seen else None)
        seen.add(family)
        ends.append((x[-1], y[-1], figure_file.math_name(name), colour))
    if a.observed:
        ax.axhspan(a.observed[0], a.observed[1], color="0.85", zorder=0, label="observed range")
    if log:
        ax.set_xscale("log")
    ax.set_xlabel(figure_file.key_label(param, units or "SI"))
    ax.set_ylabel("period [s]")
    ax.set_ylim(0, a.ymax)
    ax.grid(True, which="both", lw=0.3)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(f"eigenperiods versus {param} ({len(x)} values, {'logarithmic' if log else 'linear'} spacing)",
                 fontsize=10)
    fig.tight_layout(rect=(0, 0, 0.95, 1))  # room on the right for the curve names
    figure_file.end_labels(ax, ends)
    out = a.output or a.csv.rsplit(".", 1)[0] + ".png"
    figure_file.save(fig, out, a.csv, "", layout=False)


if __name__ == "__main__":
    main()
