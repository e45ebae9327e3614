#!/usr/bin/python3
"""A peer's hydrodynamic coefficients against monotower's (issue 22): one column per compared file, rows
A_ii(omega), B_ii(omega) and |X_i(omega)| of the DOFs asked for (default: Surge, Heave, Pitch), the peer as
markers and monotower as lines, with the relative difference on a second axis.

Usage: /usr/bin/python3 tools/plot_hydro_compare.py FILE.csv [-o compare.png] [--dofs Surge Pitch mode_7]

FILE.csv is what `monotower compare-hydro MODEL FILE... -o FILE.csv` writes: columns file, quantity (A, B,
X), dof_i, dof_j, omega (rad/s), peer_re, peer_im, monotower_re, monotower_im, SI (X per metre of wave
amplitude, time factor e^{-i omega t}).
"""
import argparse
import csv
from collections import defaultdict

import matplotlib
import numpy as np

import figure_file  # tools/figure_file.py, beside this script

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file", help="CSV of compare-hydro -o")
    ap.add_argument("-o", "--output", default=None, help="PNG (default: FILE without .csv + _compare.png)")
    ap.add_argument("--dofs", nargs="*", default=["Surge", "Heave", "Pitch"], help="DOFs to draw")
    a = ap.parse_args()
    # (file, quantity, dof) -> lists of omega, peer, monotower (complex)
    data = defaultdict(lambda: ([], [], []))
    with open(a.file) as f:
        for r in csv.DictReader(f):
            if r["quantity"] in ("A", "B") and r["dof_i"] != r["dof_j"]:
                continue
            if r["dof_i"] not in a.dofs:
                continue
            w, p, m = data[(r["file"], r["quantity"], r["dof_i"])]
            w.append(float(r["omega"]))
            p.append(complex(float(r["peer_re"]), float(r["peer_im"])))
            m.append(complex(float(r["monotower_re"]), float(r["monotower_im"])))
    files = sorted({k[0] for k in data})
    if not files:
        raise SystemExit("plot_hydro_compare: %s holds none of the DOFs %s" % (a.file, " ".join(a.dofs)))
    rows = [(q, d) for q in ("A", "B", "X") for d in a.dofs]
    fig, axes = plt.subplots(len(rows), len(files), figsize=(5.5 * len(files), 2.2 * len(rows)), squeeze=False,
                             sharex="col")
    for c, name in enumerate(files):
        for r, (q, d) in enumerate(rows):
            ax = axes[r][c]
            if (name, q, d) not in data:
                ax.set_visible(False)
                continue
            w, p, m = (np.array(v) for v in data[(name, q, d)])
            order = np.argsort(w)
            w, p, m = w[order], p[order], m[order]
            f = np.abs if q == "X" else np.real
            ax.plot(w, f(m), "-", label="monotower")
            ax.plot(w, f(p), "o", ms=3, label="peer")
            label = {"A": "A %s,%s" % (d, d), "B": "B %s,%s" % (d, d), "X": "|X %s|" % d}[q]
            ax.set_ylabel(label)
            rel = np.abs(p - m) / max(np.abs(m).max(), 1e-300)
            ax2 = ax.twinx()
            ax2.semilogy(w, np.maximum(rel, 1e-16), ":", color="gray")
            ax2.set_ylabel("|diff| / max", color="gray", fontsize=7)
            if r == 0:
                ax.set_title(name, fontsize=8)
                ax.legend(fontsize=7)
        axes[-1][c].set_xlabel("omega [rad/s]")
    figure_file.save(fig, a.output, a.file[:-4] + ".h5" if a.file.endswith(".csv") else a.file, "_compare.png")


if __name__ == "__main__":
    main()
