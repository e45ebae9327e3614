#!/usr/bin/python3
"""Time history of a `monotower simulate` run: every channel that moves, one panel each, on one time axis
(the incident wave at the tower axis on top for a wave run), with the statistics of the whole record in
each panel (std, max, min and the time of the largest |x|).

Usage: /usr/bin/python3 tools/plot_time_history.py output/draugen-free-decay.h5 [-o time_history.png]
       [--from T0] [--to T1] [--channels tip/displacement heave/displacement ...]

Channels (those in the file): /wave/elevation, /tip/displacement, /heave/displacement,
/sloshing/wall_elevation, /loads/base_shear, /loads/overturning_moment; `--channels` picks others
(/tip/acceleration, /base/rotation, ...). A channel that does not move (max |x| below 1e-9 of the
largest max |x| among the channels of its unit, or exactly 0: the tip of a pure heave decay, the heave of
a rigid-soil run) is named in the title and not drawn.

Each channel is drawn in the SI prefix that puts its largest |x| between 1 and 1000 (mm, µm, kN m,
MN, ...). Free responses (no [waves]) show the decay envelope of
the motions (tip, heave, wall elevation, base): the maxima of |x - mean| over windows of one
dominant period (the largest peak of the record's spectrum). A record longer than 1800 s (a 3-hour sea
state) is drawn in a readable window of 20 peak periods of the sea (at least 200 s) centred on the
largest |x| of the first response channel, with the whole record's maxima and minima per block below
it (the drawn window shaded); `--from`/`--to` choose the window. The statistics are always those of the
whole record (after the ramp of a wave run, /wave/elevation@ramp).
"""
import argparse

import h5py
import matplotlib
import numpy as np

import figure_file  # tools/figure_file.py, beside this script

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEFAULT = ["tip/displacement", "heave/displacement", "sloshing/wall_elevation", "loads/base_shear",
           "loads/overturning_moment"]
LABELS = {"tip/displacement": "tip displacement W(L, t)", "heave/displacement": "heave displacement",
          "sloshing/wall_elevation": "wall elevation (theta = pi/2)", "loads/base_shear": "base shear",
          "loads/overturning_moment": "overturning moment", "tip/acceleration": "tip acceleration",
          "tip/rotation": "tip rotation", "base/displacement": "base displacement",
          "base/rotation": "base rotation", "wave/elevation": "incident wave at the tower axis"}
# The decay envelope on the motions only: the loads carry the higher modes, whose envelope is noise.
ENVELOPED = ("tip/displacement", "heave/displacement", "sloshing/wall_elevation", "tip/rotation",
             "base/displacement", "base/rotation")
LONG_RECORD = 1800.0  # s: above this the trace is drawn in a window


def dominant_period(t, x):
    """Period (s) of the largest peak of the Hann-windowed spectrum, or None for a flat record."""
    y = x - x.mean()
    if not np.any(y):
        return None
    n = len(y)
    spec = np.abs(np.fft.rfft(y * np.hanning(n), 4 * n))
    spec[0] = 0.0
    f = np.fft.rfftfreq(4 * n, t[1] - t[0])
    k = int(np.argmax(spec))
    return 1.0 / f[k] if f[k] > 0 else None


def envelope(t, x):
    """(times, values) of the maxima of |x - mean| over consecutive windows of one dominant period."""
    period = dominant_period(t, x)
    if period is None:
        return None, None
    y = np.abs(x - x.mean())
    w = max(3, int(round(period / (t[1] - t[0]))))
    idx = [i + int(np.argmax(y[i:i + w])) for i in range(0, len(y) - w + 1, w)]
    return t[idx], y[idx]


def statistics(t, x, units):
    """One line of whole-record statistics."""
    k = int(np.argmax(np.abs(x)))
    return (f"whole record {t[0]:g}-{t[-1]:g} s: std {np.std(x):.4g}, max {x.max():.4g}, min {x.min():.4g} "
            f"{units}; max |x| at t = {t[k]:.1f} s")


def scaled(x, units):
    """x in the SI prefix that puts max |x| within 1..1000 (mm, µm, kN, MN, mrad; never above the SI unit
    for lengths and angles): no "1e-5" offset above the axis."""
    peak = float(np.max(np.abs(x)))
    prefixes = {"m": ((1.0, ""), (1e-3, "m"), (1e-6, "µ")), "rad": ((1.0, ""), (1e-3, "m"), (1e-6, "µ")),
                "N": ((1e9, "G"), (1e6, "M"), (1e3, "k"), (1.0, "")),
                "N m": ((1e9, "G"), (1e6, "M"), (1e3, "k"), (1.0, ""))}
    for factor, prefix in prefixes.get(units, ()):
        if peak >= factor or factor == prefixes[units][-1][0]:
            return x / factor, prefix + units
    return x, units


def block_extremes(t, x, width):
    """(block centres, max, min) of x over consecutive blocks of `width` seconds (the overview)."""
    n = max(1, int(round(width / (t[1] - t[0]))))
    m = len(x) // n
    xb = x[:m * n].reshape(m, n)
    return t[:m * n].reshape(m, n).mean(axis=1), xb.max(axis=1), xb.min(axis=1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file", help="HDF5 output of monotower simulate")
    ap.add_argument("-o", "--output", default=None, help="PNG (default: FILE without .h5 + _time_history.png)")
    ap.add_argument("--from", dest="t0", type=float, default=None, help="start of the plotted span (s)")
    ap.add_argument("--to", dest="t1", type=float, default=None, help="end of the plotted span (s)")
    ap.add_argument("--channels", nargs="*", default=None, help="time histories to draw (default: see above)")
    a = ap.parse_args()
    with h5py.File(a.file, "r") as f:
        t = f["/time"][()]
        wanted = [c.strip("/") for c in a.channels] if a.channels else DEFAULT
        series = []
        for c in wanted:
            if "/" + c not in f:
                if a.channels:
                    raise SystemExit(f"{a.file}: no time history /{c}")
                continue
            series.append((c, f["/" + c][()], figure_file.text(f["/" + c].attrs.get("units", ""))))
        name = figure_file.toml_name(f.attrs.get("scenario", ""))
        radiation = figure_file.text(f.attrs.get("radiation", "?"))
        wave = None
        if "/wave/elevation" in f:
            d = f["/wave/elevation"]
            wave = dict(x=d[()], kind=figure_file.text(d.attrs.get("kind", "")),
                        ramp=float(d.attrs.get("ramp", 0.0)), tp=float(d.attrs.get("tp", d.attrs.get("period", 0))))
    # Channels that move: not exactly zero and not below 1e-9 of the largest channel of the same unit.
    peak = {}
    for c, x, u in series:
        peak[u] = max(peak.get(u, 0.0), float(np.max(np.abs(x))))
    moving = [(c, x, u) for c, x, u in series if np.max(np.abs(x)) > 1e-9 * peak[u] and np.any(x)]
    still = [c for c, _, _ in series if c not in [m[0] for m in moving]]
    if not moving and wave is None:
        raise SystemExit(f"{a.file}: no channel moves ({', '.join(still)} are all zero)")
    stats_from = wave["ramp"] if wave is not None else t[0]
    stat = t >= stats_from
    duration = t[-1] - t[0]
    long_record = duration > LONG_RECORD and a.t0 is None and a.t1 is None
    if long_record:
        main_x = moving[0][1] if moving else wave["x"]
        tp = wave["tp"] if wave is not None and wave["tp"] > 0 else (dominant_period(t, main_x) or 10.0)
        width = max(200.0, 20.0 * tp)
        tc = t[int(np.argmax(np.abs(np.where(stat, main_x, 0.0))))]
        t0 = min(max(t[0], tc - width / 2), t[-1] - width)
        t1 = t0 + width
    else:
        t0 = a.t0 if a.t0 is not None else t[0]
        t1 = a.t1 if a.t1 is not None else t[-1]
    span = (t >= t0) & (t <= t1)
    rows = [("wave/elevation", wave["x"], "m")] if wave is not None else []
    rows += moving
    heights = [2.3] * len(rows) + ([1.3] if long_record else [])
    fig, axes = plt.subplots(len(heights), 1, figsize=(10.0, sum(heights) + 1.0), dpi=130, squeeze=False,
                             gridspec_kw=dict(height_ratios=heights))
    axes = [ax[0] for ax in axes]
    if long_record:  # the overview under the window: the whole record's maxima and minima per block
        ov = axes.pop()
        c, x, u = rows[1] if wave is not None and len(rows) > 1 else rows[0]
        x, u = scaled(x, u)
        tb, hi, lo = block_extremes(t, x, width / 10)
        ov.fill_between(tb, lo, hi, color="0.55", lw=0)
        ov.axvspan(t0, t1, color="C1", alpha=0.3, label=f"window drawn above ({t0:.0f}-{t1:.0f} s)")
        ov.set_xlim(t[0], t[-1])
        ov.set_ylabel(f"[{u}]", fontsize=8)
        ov.set_title(f"whole record: max and min of {LABELS.get(c, c)} per {width / 10:.0f} s", fontsize=8)
        ov.set_xlabel("time t [s]")
        ov.legend(loc="upper right", fontsize=7)
        ov.grid(True, lw=0.3)
    for ax in axes[1:]:
        ax.sharex(axes[0])
    for k, (c, x, u) in enumerate(rows):
        ax = axes[k]
        colour = "C3" if c == "wave/elevation" else f"C{k % 10}"
        x, u = scaled(x, u)
        ax.plot(t[span], x[span], color=colour, lw=0.6, label=LABELS.get(c, c))
        if wave is None and c in ENVELOPED:
            te, ye = envelope(t[span], x[span])
            if te is not None:
                mean = x[span].mean()
                ax.plot(te, mean + ye, color="k", lw=0.9, label="decay envelope (max |x| per dominant period)")
                ax.plot(te, mean - ye, color="k", lw=0.9)
        ax.set_ylabel(f"{LABELS.get(c, c)}\n[{u}]", fontsize=8)
        ax.grid(True, lw=0.3)
        ax.legend(loc="upper right", fontsize=7)
        ax.set_title(statistics(t[stat], x[stat], u) + (" (after the ramp)" if wave is not None else ""),
                     fontsize=7, loc="left", color="0.2")
        ax.set_xlim(t0, t1)
        if k < len(rows) - 1:
            ax.tick_params(labelbottom=False)
    axes[len(rows) - 1].set_xlabel("time t [s]")
    what = f"response to {wave['kind']} waves" if wave is not None else "free response"
    title = f"{name or a.file}: {what} (radiation = {radiation})"
    if still:
        title += "\nnot drawn (does not move): " + ", ".join("/" + c for c in still)
    fig.suptitle(title, fontsize=9)
    # Room for the suptitle's lines above the first panel's statistics line.
    fig.tight_layout(rect=(0, 0, 1, 1 - (0.2 + 0.06 * title.count("\n")) / fig.get_figheight()))
    figure_file.save(fig, a.output, a.file, "_time_history.png", layout=False)


if __name__ == "__main__":
    main()
