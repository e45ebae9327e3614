"""What the plot_*.py scripts of tools/ share: where a PNG is written (`-o FILE` if given, else the input
file's name without `.h5` plus a suffix: `output/run.h5` -> `output/run_spectrum.png`), the names an
engineer reads (T1, Tc1, Tc0 instead of `structural_periods[0]`), the model's name from the TOML text a
file echoes, labels along an axis that do not print on top of each other, and period ticks on a log axis.
"""
import re

import matplotlib.ticker
import numpy as np


def save(fig, output, source, suffix, layout=True):
    """Lays the figure out (unless layout=False: labels placed on the final layout stay where they are),
    writes it and prints the path (the scripts' only stdout)."""
    if layout:
        fig.tight_layout()
    out = output or (source[:-3] if source.endswith(".h5") else source) + suffix
    fig.savefig(out)
    print(out)
    return out


def strings(ds):
    """An HDF5 string dataset as a list of str."""
    return [s.decode() if isinstance(s, bytes) else str(s) for s in ds[()]]


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def toml_name(source_text):
    """`name = "..."` of an echoed model or scenario file (the first one: the file's own, not a table's)."""
    for line in text(source_text).splitlines():
        m = re.match(r"\s*name\s*=\s*[\"'](.*)[\"']", line)
        if m:
            return m.group(1)
    return ""


# The campaign output names (`structural_periods[0]`, ...) as the paper writes them (T1, Ts1, Tc1, T0, Tc0).
_PERIOD_SYMBOLS = {"structural_periods": "T{}", "sloshing_periods": "Ts{}", "coupled_periods": "Tc{}"}


def period_name(name):
    """`structural_periods[0]` -> `T1`, `coupled_periods[2]` -> `Tc3`, `heave_period` -> `Tc0`,
    `heave_dry_period` -> `T0`; any other name unchanged."""
    m = re.fullmatch(r"(\w+)\[(\d+)\]", name)
    if m and m.group(1) in _PERIOD_SYMBOLS:
        return _PERIOD_SYMBOLS[m.group(1)].format(int(m.group(2)) + 1)
    return {"heave_period": "Tc0", "heave_dry_period": "T0"}.get(name, name)


def math_name(label):
    """`T1` -> `$T_{1}$`, `Tc3` -> `$T_{c3}$`, `Ts1` -> `$T_{s1}$`, `T0` -> `$T_{0}$` (the paper's
    subscripts); anything else unchanged."""
    m = re.fullmatch(r"T([cs]?\d+)", label)
    return f"$T_{{{m.group(1)}}}$" if m else label


def staggered_labels(ax, xs, labels, colours, y=1.01, fontsize=7, step=0.075):
    """Labels at data x along the top of `ax` (above the axes), each raised one level while it would
    overlap a label already placed on its level: close eigenperiods get readable marks."""
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    placed = []  # (level, bbox in display pixels)
    texts = []
    for x, label, colour in sorted(zip(xs, labels, colours), key=lambda t: t[0]):
        level = 0
        while True:
            t = ax.text(x, y + level * step, label, transform=ax.get_xaxis_transform(), fontsize=fontsize,
                        ha="center", va="bottom", color=colour, clip_on=False)
            box = t.get_window_extent(renderer).expanded(1.15, 1.0)
            if not any(lv == level and box.overlaps(b) for lv, b in placed):
                placed.append((level, box))
                texts.append(t)
                break
            t.remove()
            level += 1
    return max((lv for lv, _ in placed), default=-1) + 1


def period_axis(ax, lo, hi):
    """A logarithmic period axis from lo to hi (s) with plain-number ticks (1.5, 2, 3, ...) that fit."""
    ax.set_xscale("log")
    ax.set_xlim(lo, hi)
    decades = np.log10(hi / lo)
    steps = (1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 7, 8) if decades < 0.7 else (1, 1.5, 2, 3, 5, 7) if decades < 1.5 \
        else (1, 2, 5)
    ticks = [m * 10.0 ** e for e in range(int(np.floor(np.log10(lo))) - 1, int(np.ceil(np.log10(hi))) + 1)
             for m in steps]
    ticks = [t for t in ticks if lo <= t <= hi]
    ax.set_xticks(ticks)
    ax.set_xticklabels([f"{t:g}" for t in ticks])
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())


# Model keys as the paper writes them (display only; the keys themselves stay in the label).
KEY_SYMBOLS = {"soil.shear_modulus": "$G_s$", "top_body.mass": "$M_p$", "top_body.centre_of_gravity": "$z_{Cp}$",
                "top_body.radius_of_gyration": "$r_g$", "model.soil.shear_modulus": "$G_s$",
                "damping.structural_ratio": "$\\zeta$"}


def unit_text(units):
    """`N/m^2` -> `N/m²`, `kg m^2` -> `kg m²`, `m/s^2/m` -> `m/s²/m`: units as printed in a report."""
    return text(units).replace("^-1/2", "$^{-1/2}$").replace("^2", "²").replace("^3", "³")


def key_label(key, units=None):
    """`soil.shear_modulus` with units `N/m^2` -> `$G_s$ = soil.shear_modulus [N/m²]`."""
    symbol = KEY_SYMBOLS.get(key)
    label = f"{symbol} = {key}" if symbol else key
    return f"{label} [{unit_text(units)}]" if units else label


def end_labels(ax, items, fontsize=7):
    """Curve names at the right end of their curves, [(x, y, text, colour)], moved apart vertically so
    that none prints on another (a thin leader joins a moved label to its curve's end). Call it once the
    axis limits and the layout are final."""
    fig = ax.figure
    gap = 1.25 * fontsize * fig.dpi / 72.0
    to_px, to_data = ax.transData, ax.transData.inverted()
    pts = sorted(((to_px.transform((x, y)), x, y, t, c) for x, y, t, c in items if np.isfinite(y)),
                 key=lambda p: p[0][1])
    placed = []
    for (px, py), x, y, label, colour in pts:
        ly = max(py, placed[-1] + gap) if placed else py
        placed.append(ly)
    # Centre the moved block on the curves' ends where it was pushed up (keeps labels near their curves).
    for ((px, py), x, y, label, colour), ly in zip(pts, placed):
        lx = px + 4 * fig.dpi / 72.0
        xd, yd = to_data.transform((lx, ly))
        ax.annotate(label, (x, y), xytext=(xd, yd), textcoords="data", fontsize=fontsize, va="center",
                    ha="left", color=colour, annotation_clip=False,
                    arrowprops=dict(arrowstyle="-", lw=0.4, color=colour, shrinkA=0, shrinkB=0)
                    if abs(ly - py) > 2 else None)
