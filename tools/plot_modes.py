#!/usr/bin/python3
"""Mode shapes of a `monotower eigen MODEL -o FILE.h5` file, in the manner of figures 6 and 7 of Faltinsen &
Timokha (2016): the structural modes W(z) along the tower (figure 6) and the coupled modes, their tower
deflection W_c(z) and the free-surface profile of the contained liquid (figure 7).

Usage: /usr/bin/python3 tools/plot_modes.py output/draugen-eigen.h5 [-o modes.png] [--modes 2] [--coupled 5]

Datasets (h5py only): /grid/z, /eigen/structural_periods, /eigen/structural_modes (rows: W(z), int W^2 dz = 1);
the coupled modes from /coupled/mode_shapes on /coupled/z (scaled to a 1-m wall elevation) with
/coupled/free_surface/r and /coupled/free_surface/elevation, when the file has them, else
/eigen/coupled_modes on /grid/z (int W^2 dz = 1) and no free-surface panel.
"""
import argparse

import h5py
import matplotlib
import numpy as np

import figure_file  # tools/figure_file.py, beside this script

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KIND_STYLES = {"structural": "-", "mixed": "--", "sloshing": ":"}


def strings(ds):
    return [s.decode() if isinstance(s, bytes) else str(s) for s in ds[()]]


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
        name = ""
        for line in str(f.attrs.get("model", "")).splitlines():
            if line.strip().startswith("name"):
                name = line.split("=", 1)[1].strip().strip("'\"")
                break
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
    fig, axes = plt.subplots(1, panels, figsize=(3.6 * panels + 0.6, 5.2), dpi=150, squeeze=False)
    axes = axes[0]
    ax = axes[0]
    for k in range(min(a.modes, len(ts))):
        ax.plot(ws[k], z, lw=1.3, label=f"mode {k + 1}: T_{k + 1} = {ts[k]:.4f} s")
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
            ax.plot(coupled["w"][k], coupled["z"], KIND_STYLES.get(kind, "-"), color=f"C{k}", lw=1.2,
                    label=f"T_c{k + 1} = {coupled['periods'][k]:.4f} s ({kind})")
        ax.axvline(0, color="0.6", lw=0.5)
        ax.set_xlabel(f"W_c(z) [m], {coupled['scaling']}")
        ax.set_title("coupled modes (58): tower, cf. fig. 7", fontsize=9)
        ax.legend(fontsize=7, loc="lower right")
        ax.grid(True, lw=0.3)
        if "eta" in coupled:
            ax = axes[2]
            r = coupled["r"]
            for k in range(n):
                eta = coupled["eta"][k]
                kind = coupled["kinds"][k]
                # The profile across the shaft in the Oyz plane: zeta(-y) = -zeta(y) (sin theta).
                ax.plot(np.concatenate([-r[::-1], r]), np.concatenate([-eta[::-1], eta]),
                        KIND_STYLES.get(kind, "-"), color=f"C{k}", lw=1.2, label=f"T_c{k + 1} ({kind})")
            ax.axhline(0, color="0.6", lw=0.5)
            ax.set_xlabel("y across the shaft [m]")
            ax.set_ylabel("free-surface elevation [m]")
            ax.set_title("coupled modes: inner free surface (theta = pi/2)", fontsize=9)
            ax.legend(fontsize=7, loc="upper left")
            ax.grid(True, lw=0.3)
    fig.suptitle(f"{name or a.file}: eigenmodes", fontsize=10)
    figure_file.save(fig, a.output, a.file, "_modes.png")


if __name__ == "__main__":
    main()
