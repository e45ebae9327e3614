#!/usr/bin/python3
"""Mode shapes of a `monotower eigen MODEL -o FILE.h5` file, in the manner of figures 6 and 7 of Faltinsen &
Timokha (2016): the structural modes W(z) along the tower (figure 6) and the coupled modes, their tower
deflection W_c(z) and the free-surface profile of the contained liquid (figure 7).

Usage: /usr/bin/python3 tools/plot_modes.py output/draugen-eigen.h5 [-o modes.png] [--modes 2] [--coupled 5]

Datasets (h5py only): /grid/z, /eigen/structural_periods, /eigen/structural_modes (rows: W(z), int W^2 dz = 1);
the coupled modes from /coupled/mode_shapes on /coupled/z (scaled to a 1-m wall elevation) with
/coupled/free_surface/r and /coupled/free_surface/elevation, when the file has them, else
/eigen/coupled_modes on /grid/z (int W^2 dz = 1) and no free-surface panel.

Scaling drawn: in the tower panel every coupled mode is scaled to max |W_c(z)| = 1 so that sloshing-type
modes (whose tower deflection is small against their wall elevation) are as visible as the structural
ones; the legend gives max |W_c| per metre of wall elevation, the file's figure-7 scaling. The free
surface is drawn as in the file: 1 m at the shaft wall for every mode (figure 7).
"""
import textwrap
import argparse

import h5py
import matplotlib
import numpy as np

import figure_file  # tools/figure_file.py, beside this script

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KIND_STYLES = {"structural": "-", "mixed": "--", "sloshing": ":"}


strings = figure_file.strings


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file", help="HDF5 output of monotower eigen MODEL -o FILE.h5")
    ap.add_argument("-o", "--output", default=None, help="PNG (default: FILE without .h5 + _modes.png)")
    ap.add_argument("--modes", type=int, default=3, help="structural modes to draw (default 3)")
    ap.add_argument("--coupled", type=int, default=6, help="coupled modes to draw (default 6)")
    a = ap.parse_args()
    with h5py.File(a.file, "r") as f:
        z = f["/grid/z"][()]
        ts = f["/eigen/structural_periods"][()]
        ws = f["/eigen/structural_modes"][()]
        name = figure_file.toml_name(f.attrs.get("model", ""))
        coupled = None
        if "/coupled/mode_shapes" in f:
            coupled = dict(z=f["/coupled/z"][()], w=f["/coupled/mode_shapes"][()],
                           periods=f["/coupled/periods"][()], kinds=strings(f["/coupled/kinds"]),
                           scaling="wave elevation at the shaft wall = 1 m")
            if "/coupled/free_surface/elevation" in f:
                coupled["r"] = f["/coupled/free_surface/r"][()]
                coupled["eta"] = f["/coupled/free_surface/elevation"][()]
        elif "/eigen/coupled_modes" in f:
            coupled = dict(z=z, w=f["/eigen/coupled_modes"][()], periods=f["/eigen/coupled_periods"][()],
                           kinds=strings(f["/eigen/coupled_kinds"]), scaling="int W^2 dz = 1")
    panels = 1 + (coupled is not None) + (coupled is not None and "eta" in coupled)
    # At least 6.5 in wide: a one-panel figure (a dry, imported tower) keeps its title.
    fig, axes = plt.subplots(1, panels, figsize=(max(6.5, 3.8 * panels + 0.6), 5.4 + 1.0 * (coupled is not None)),
                             dpi=150, squeeze=False)
    axes = axes[0]
    ax = axes[0]
    for k in range(min(a.modes, len(ts))):
        ax.plot(ws[k], z, lw=1.3, label=f"mode {k + 1}: $T_{{{k + 1}}}$ = {ts[k]:.4f} s")
    ax.axvline(0, color="0.6", lw=0.5)
    ax.set_xlabel("W(z) [m$^{-1/2}$], $\\int W^2 dz = 1$")
    ax.set_ylabel("z above the seabed [m]")
    ax.set_title("structural modes (57), cf. fig. 6", fontsize=9)
    ax.legend(fontsize=7, loc="lower right")
    ax.grid(True, lw=0.3)
    if coupled is not None:
        n = min(a.coupled, len(coupled["periods"]))
        ax = axes[1]
        for k in range(n):
            kind = coupled["kinds"][k]
            w = coupled["w"][k]
            # Each mode to max |W_c| = 1, its sign kept so that the tip moves to +W (as the paper draws them).
            big = w[np.argmax(np.abs(w))]
            scale = 1.0 / big if big != 0 else 1.0
            ax.plot(w * scale, coupled["z"], KIND_STYLES.get(kind, "-"), color=f"C{k}", lw=1.2,
                    label=f"$T_{{c{k + 1}}}$ = {coupled['periods'][k]:.4f} s ({kind}), max |W_c| = {abs(big):.3g} m")
        ax.axvline(0, color="0.6", lw=0.5)
        ax.set_xlabel(f"W_c(z) / max |W_c|  (legend: max |W_c|, {coupled['scaling']})", fontsize=8)
        ax.set_title("coupled modes (58): tower, cf. fig. 7", fontsize=9)
        ax.legend(fontsize=6.5, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=1)  # below: no curve hidden
        ax.grid(True, lw=0.3)
        if "eta" in coupled:
            ax = axes[2]
            r = coupled["r"]
            for k in range(n):
                eta = coupled["eta"][k]
                kind = coupled["kinds"][k]
                # The profile across the shaft in the Oyz plane: zeta(-y) = -zeta(y) (sin theta).
                ax.plot(np.concatenate([-r[::-1], r]), np.concatenate([-eta[::-1], eta]),
                        KIND_STYLES.get(kind, "-"), color=f"C{k}", lw=1.2, label=f"$T_{{c{k + 1}}}$ ({kind})")
            ax.axhline(0, color="0.6", lw=0.5)
            ax.set_xlabel("y across the shaft [m]")
            ax.set_ylabel("free-surface elevation [m]")
            ax.set_title("coupled modes: inner free surface (theta = pi/2)", fontsize=9)
            ax.legend(fontsize=7, loc="upper left")
            ax.grid(True, lw=0.3)
    fig.suptitle("\n".join(textwrap.wrap(f"{name or a.file}: eigenmodes", int(14 * fig.get_figwidth()))),
                 fontsize=10)
    figure_file.save(fig, a.output, a.file, "_modes.png")


if __name__ == "__main__":
    main()
