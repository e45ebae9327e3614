#!/usr/bin/python3
"""Draw a `monotower sweep` table as a PNG in the style of figures 8-13 of Faltinsen & Timokha (2016).

Usage: /usr/bin/python3 tools/plot_sweep.py output/sweep.csv [-o sweep.png] [--log]
Structural periods T_k solid, natural sloshing periods T_sk dashed, coupled periods T_ck dotted.
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("-o", "--output", default=None)
    ap.add_argument("--log", action="store_true", help="logarithmic parameter axis")
    ap.add_argument("--observed", nargs=2, type=float, default=None, metavar=("LO", "HI"),
                    help="shade an observed period range, e.g. 3.9 4.3 (Draugen)")
    a = ap.parse_args()
    with open(a.csv) as f:
        rows = list(csv.reader(f))
    # Headers are "NAME [unit]" (issue 24); the names below are matched without the unit.
    units = [h.split(" [", 1)[1].rstrip("]") if " [" in h else "SI" for h in rows[0]]
    head, data = [h.split(" [", 1)[0] for h in rows[0]], rows[1:]
    x = [float(r[0]) for r in data]
    fig, ax = plt.subplots(figsize=(7.0, 4.8), dpi=150)
    for j, name in enumerate(head):
        if j == 0 or name.endswith("_kind") or name in ("T0", "Tc0"):
            continue
        y = [float(r[j]) for r in data]
        if name.startswith("Tc"):
            ax.plot(x, y, ":", color="C3", lw=1.2, label="coupled $T_{ck}$" if name == "Tc1" else None)
        elif name.startswith("Ts"):
            ax.plot(x, y, "--", color="C0", lw=1.0, label="sloshing $T_{sk}$" if name == "Ts1" else None)
        else:
            ax.plot(x, y, "-", color="k", lw=1.5, label="structural $T_k$" if name == "T1" else None)
    if a.observed:
        ax.axhspan(a.observed[0], a.observed[1], color="0.85", zorder=0, label="observed range")
    if a.log:
        ax.set_xscale("log")
    ax.set_xlabel(f"{head[0]} ({units[0]})")
    ax.set_ylabel("period (s)")
    ax.set_ylim(bottom=0)
    ax.grid(True, which="both", lw=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title("eigenperiods versus " + head[0], fontsize=10)
    fig.tight_layout()
    out = a.output or a.csv.rsplit(".", 1)[0] + ".png"
    fig.savefig(out)
    print("wrote", out)


if __name__ == "__main__":
    main()
