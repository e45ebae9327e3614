#!/usr/bin/python3
"""The pictures of `rao` and `eigen -o` files (issues 18 and 24), opened as PNG (tests/py/png_check.py) and
as SVG text.

Run by CTest as /usr/bin/python3 tests/py/test_plot_rao_modes.py MONOTOWER_BINARY (working directory: the
repo). Checks:
- `tools/plot_rao.py` reads a rao file (issue 18: a KeyError before, `omega` is under /rao): Draugen, 0.2-6
  rad/s with a section at z = 100 m, one row of magnitude and phase per unit group (motions, accelerations,
  shear forces, moments, inner free surface): 10 panels; the rao file carries /eigen/coupled_periods equal
  to `eigen --json`'s to 1e-10 (its 12 printed digits: the same report), and every coupled period inside the
  plotted span is
  labelled; `--full` spans the whole grid, whose longest period 2 pi / 0.2 = 31.4 s is on the axis;
- the eigenperiod labels do not overlap: figure_file.staggered_labels on three periods 1 % apart gives
  three boxes of which no two intersect (measured in the renderer);
- `tools/plot_modes.py` on Draugen: three panels; in the coupled-mode panel every one of the six modes
  spans at least a quarter of the panel's width (before: sloshing modes were flat lines next to the
  structural one scaled to 1 m of wall elevation); on a dry tower imported from a BModes file: one panel,
  its title not cut off at the picture's edges.
"""
import json
import os
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import png_check  # noqa: E402

check = png_check.Checks()
run = check.run


def tool(name, args, panels, svg=None):
    return check.picture(name, args, panels, svg)


def labels_do_not_overlap():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import figure_file
    fig, ax = plt.subplots(figsize=(6, 3), dpi=100)
    figure_file.period_axis(ax, 1.0, 5.0)
    fig.tight_layout()
    before = len(ax.texts)
    figure_file.staggered_labels(ax, [1.55, 1.5655, 1.58], ["$T_{c6}$", "$T_{c5}$", "$T_{c7}$"], ["k"] * 3)
    r = fig.canvas.get_renderer()
    boxes = [t.get_window_extent(r) for t in ax.texts[before:]]
    overlaps = [(i, j) for i in range(len(boxes)) for j in range(i) if boxes[i].overlaps(boxes[j])]
    check(len(boxes) == 3 and not overlaps, f"three labels 1 % apart: {len(boxes)} placed, overlaps {overlaps}")
    plt.close(fig)


def main():
    binary = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        rao = os.path.join(tmp, "rao.h5")
        run([binary, "rao", "models/draugen.toml", "--omega-from", "0.2", "--omega-to", "6", "--count", "40",
             "--height", "100", "-o", rao])
        js = json.loads(run([binary, "eigen", "models/draugen.toml", "--json"]).stdout)
        with h5py.File(rao, "r") as f:
            tc = f["/eigen/coupled_periods"][()]
        n = min(len(tc), len(js["coupled_periods"]))
        # --json prints 12 significant digits: equal to 1e-10 relative means the same numbers.
        check(n >= 4 and np.allclose(tc[:n], js["coupled_periods"][:n], rtol=1e-10, atol=0),
              f"rao file: /eigen/coupled_periods = eigen's ({n} compared)")
        png, text = tool("plot_rao.py", [rao], 10, os.path.join(tmp, "rao.svg"))
        lo, hi = 2 * np.pi / 6, 4 * max(p for p in tc if p <= 2 * np.pi / 0.2)
        want = sum(1 for p in tc if lo <= p <= hi)
        got = sum(1 for i, t in enumerate(text) if t == "T" and i + 1 < len(text) and text[i + 1].startswith("c"))
        check(got >= 2 * want, f"rao: {got // 2} of the {want} coupled periods in the span labelled (two rows)")
        full = os.path.join(tmp, "full.svg")  # the SVG only: its panels are those of the PNG above
        check(png_check.run_tool("plot_rao.py", [rao, "--full", "-o", full], svg_dir=tmp).returncode == 0,
              "plot_rao.py --full exits 0")
        text = png_check.svg_text(full) if os.path.exists(full) else []
        check("30" in text, "rao --full: the axis reaches 30 s (the grid's 31.4 s)")
        labels_do_not_overlap()

        eig = os.path.join(tmp, "draugen-eigen.h5")
        run([binary, "eigen", "models/draugen.toml", "-o", eig])
        png, _ = tool("plot_modes.py", [eig], 3)
        if png:
            box = sorted(png_check.frames(png))[1]  # the middle panel: coupled modes on the tower
            import matplotlib.colors
            for k in range(6):
                width = png_check.colour_extent(png, box, matplotlib.colors.to_rgb(f"C{k}"))
                check(width >= 0.25 * (box[1] - box[0]), f"coupled mode {k + 1} spans {width} of "
                      f"{box[1] - box[0]} px of its panel")
        model = os.path.join(tmp, "imported.toml")
        run([binary, "import", "bmodes", "models/import-examples/tower-bmodes.dat", "--length", "80", "--top-mass",
             "3e5", "--top-cg", "2", "--top-inertia", "1e7", "-o", model])
        dry = os.path.join(tmp, "imported-eigen.h5")
        run([binary, "eigen", model, "-o", dry])
        tool("plot_modes.py", [dry], 1)
    return check.exit_code()


if __name__ == "__main__":
    sys.exit(main())
