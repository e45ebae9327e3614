#!/usr/bin/python3
"""Transfer functions (RAOs) per metre of wave amplitude: one row per channel group (motions, rotations,
accelerations, shear forces, moments, inner free surface: one unit per row), magnitude on a log axis (left)
and unwrapped phase (right) against the wave period on a log axis around the eigenperiods, which are marked
and labelled.

Usage: /usr/bin/python3 tools/plot_rao.py FILE.h5 [-o rao.png] [--channels tip heave ...]
       [--periods LO HI | --full] [--floor 1e-6]

Reads a `monotower rao -o FILE.h5` file (/rao/omega with /rao/tip, /rao/tip_acceleration,
/rao/wall_elevation, /rao/heave; /loads/base_shear, /loads/overturning_moment, the bending, section shear
and section moments at /loads/heights) or a `simulate` wave run (/wave/transfer_function: omega and one
N x 2 [Re, Im] dataset per channel). Units come from each dataset's `units` attribute; the time factor is
e^{-i omega t}. Eigenperiods: /eigen/coupled_periods (Tc1, Tc2, ...; /eigen/coupled_kinds colours them)
and /eigen/heave_period (Tc0).

Choices: the magnitude axis of a group spans `--floor` (default 1e-6) times its largest value up to that
value; a channel entirely below the floor (numerical noise, e.g. heave on rigid soil) is listed in the
panel, not drawn, and the phase is drawn only where the magnitude is above the floor. The default period
span is 0.8 x the shortest to 4 x the longest eigenperiod inside the file's grid, clipped to the grid
(`--full`: the whole grid). The `_equilibrium` twins of the base loads (the same loads by global
equilibrium, README) are not drawn.
"""
import argparse

import h5py
import matplotlib
import numpy as np

import figure_file  # tools/figure_file.py, beside this script

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KIND_COLOURS = {"structural": "C3", "sloshing": "C0", "mixed": "C4", "heave": "C2"}
# Groups by the unit of the channel (per metre of wave amplitude); the wall elevation has its own row.
GROUPS = [("motions", ("m/m",)), ("rotations", ("rad/m",)), ("accelerations", ("m/s^2/m",)),
          ("shear forces", ("N/m",)), ("moments", ("N m/m",)), ("inner free surface", ())]


def complex_rows(d):
    return d[:, 0] + 1j * d[:, 1]


def read_channels(f):
    """(omega, [(name, units, H)]) of a rao file or of a simulate file's /wave/transfer_function."""
    out = []
    if "/rao/omega" in f:
        omega = f["/rao/omega"][()]
        for name in ("tip", "heave", "tip_acceleration", "wall_elevation"):
            if "/rao/" + name in f:
                d = f["/rao/" + name]
                out.append((name, figure_file.text(d.attrs.get("units", "")), complex_rows(d[()])))
        for name in ("base_shear", "overturning_moment"):
            if "/loads/" + name in f:
                d = f["/loads/" + name]
                out.append((name, figure_file.text(d.attrs.get("units", "")), complex_rows(d[()])))
        heights = f["/loads/heights"][()] if "/loads/heights" in f else []
        for what in ("bending_moment", "section_shear", "section_moment"):
            if f"/loads/{what}_real" in f:
                re, im = f[f"/loads/{what}_real"], f[f"/loads/{what}_imag"][()]
                units = figure_file.text(re.attrs.get("units", ""))
                re = re[()]
                for h, z in enumerate(heights):
                    out.append((f"{what}_z{z:g}", units, re[:, h] + 1j * im[:, h]))
        return omega, out
    g = f["/wave/transfer_function"]
    omega = g["omega"][()]
    for name, d in g.items():
        if name != "omega" and isinstance(d, h5py.Dataset) and d.ndim == 2 and d.shape[1] == 2:
            out.append((name, figure_file.text(d.attrs.get("units", "")), complex_rows(d[()])))
    return omega, out


def eigen_marks(f):
    """[(label, period, kind)]: the coupled periods and the heave period the file holds."""
    marks = []
    if "/eigen/coupled_periods" in f:
        kinds = figure_file.strings(f["/eigen/coupled_kinds"]) if "/eigen/coupled_kinds" in f else []
        for i, p in enumerate(f["/eigen/coupled_periods"][()]):
            marks.append((f"Tc{i + 1}", float(p), kinds[i] if i < len(kinds) else ""))
    if "/eigen/heave_period" in f:
        p = float(np.atleast_1d(f["/eigen/heave_period"][()])[0])
        if np.isfinite(p) and p > 0:
            marks.append(("Tc0", p, "heave"))
    return marks


def group_of(name, units):
    if "wall_elevation" in name:
        return "inner free surface"
    for group, unit_list in GROUPS:
        if units in unit_list:
            return group
    return units or "other"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file", help="HDF5 file of monotower rao, or of a simulate wave run")
    ap.add_argument("-o", "--output", default=None, help="PNG (default: FILE without .h5 + _rao.png)")
    ap.add_argument("--channels", nargs="*", default=None, help="channels to plot (default: all)")
    ap.add_argument("--periods", nargs=2, type=float, default=None, metavar=("LO", "HI"),
                    help="period span in s (default: around the eigenperiods)")
    ap.add_argument("--full", action="store_true", help="the whole period span of the file's grid")
    ap.add_argument("--floor", type=float, default=1e-6, help="magnitude floor relative to a group's maximum")
    a = ap.parse_args()
    with h5py.File(a.file, "r") as f:
        if "/rao/omega" not in f and "/wave/transfer_function" not in f:
            raise SystemExit(f"{a.file}: neither /rao/omega (a rao file) nor /wave/transfer_function "
                             "(a simulate wave run): no transfer function to draw")
        omega, channels = read_channels(f)
        what = "rao" if "/rao/omega" in f else "simulate wave run, /wave/transfer_function"
        marks = eigen_marks(f)
        name = figure_file.toml_name(f.attrs.get("model", "")) or figure_file.toml_name(
            f.attrs.get("scenario", ""))
    if len(omega) < 2:
        raise SystemExit(f"{a.file}: {len(omega)} frequency; a RAO plot needs a frequency sweep")
    if a.channels:
        channels = [c for c in channels if c[0] in a.channels]
    order = np.argsort(omega)
    omega = omega[order]
    period = 2 * np.pi / omega
    tmin, tmax = period.min(), period.max()
    inside = [p for _, p, _ in marks if tmin <= p <= tmax]
    if a.periods:
        lo, hi = a.periods
    elif a.full or not inside:
        lo, hi = tmin, tmax
    else:
        lo, hi = max(tmin, 0.8 * min(inside)), min(tmax, 4.0 * max(inside))
    span = (period >= lo) & (period <= hi)
    groups = {}
    for cname, units, h in channels:
        groups.setdefault(group_of(cname, units), []).append((cname, units, h[order]))
    rows = [g for g, _ in GROUPS if g in groups] + [g for g in groups if g not in dict(GROUPS)]
    if not rows:
        raise SystemExit(f"{a.file}: no transfer-function channel to draw")
    fig, axes = plt.subplots(len(rows), 2, figsize=(11.0, 2.5 * len(rows) + 1.2), dpi=130, sharex=True,
                             squeeze=False)
    for r, group in enumerate(rows):
        axm, axp = axes[r]
        top = max(np.abs(h[span]).max() if span.any() else 0.0 for _, _, h in groups[group])
        floor = a.floor * top if top > 0 else 1e-30
        hidden = []
        for k, (cname, units, h) in enumerate(groups[group]):
            mag = np.abs(h)
            if not (mag[span] > floor).any():
                hidden.append(cname)
                continue
            colour = f"C{k % 10}"
            axm.plot(period[span], np.where(mag[span] > floor, mag[span], np.nan), lw=1.0, color=colour,
                     label=f"{cname} [{figure_file.unit_text(units)}]")
            phase = np.degrees(np.unwrap(np.angle(h)))
            phase[mag <= floor] = np.nan
            axp.plot(period[span], phase[span], lw=0.9, color=colour)
        axm.set_yscale("log")
        axm.set_ylim(floor, top * 2.0 if top > 0 else 1.0)
        axm.set_ylabel(f"|H|, {group}", fontsize=8)
        axp.set_ylabel("phase (unwrapped) [deg]", fontsize=8)
        if hidden:
            axm.text(0.01, 0.03, "below the floor, not drawn: " + ", ".join(hidden), transform=axm.transAxes,
                     fontsize=6.5, color="0.35")
        axm.legend(fontsize=6.5, loc="upper right")
        for ax in (axm, axp):
            ax.grid(True, which="major", lw=0.3)
            ax.grid(True, which="minor", axis="x", lw=0.2)
            for label, p, kind in marks:
                if lo <= p <= hi:
                    ax.axvline(p, color=KIND_COLOURS.get(kind, "0.5"), lw=0.7, ls="--", zorder=0)
    for ax in axes[-1]:
        figure_file.period_axis(ax, lo, hi)
        ax.set_xlabel("wave period T = 2 pi / omega [s]")
    shown = [(lab, p, kind) for lab, p, kind in marks if lo <= p <= hi]
    levels = 0
    for ax in axes[0]:
        levels = figure_file.staggered_labels(ax, [p for _, p, _ in shown],
                                              [figure_file.math_name(lab) for lab, _, _ in shown],
                                              [KIND_COLOURS.get(k, "0.3") for _, _, k in shown])
    fig.suptitle(f"{name or a.file}: transfer functions per m of wave amplitude ({what})\ndashed: eigenperiods "
                 f"(red structural, blue sloshing, purple mixed, green heave)", fontsize=9)
    fig.tight_layout()
    if levels > 1:  # room for the stacked eigenperiod labels above the top row
        fig.subplots_adjust(top=fig.subplotpars.top - 0.02 * (levels - 1))
    out = a.output or (a.file[:-3] if a.file.endswith(".h5") else a.file) + "_rao.png"
    fig.savefig(out)
    print(out)


if __name__ == "__main__":
    main()
