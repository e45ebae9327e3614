#!/usr/bin/python3
"""The pictures of `campaign` and `sweep` files (issue 24), opened as PNG (tests/py/png_check.py: size,
ink, panels counted as the axes frames in the image) and as SVG text.

Run by CTest as /usr/bin/python3 tests/py/test_plot_campaign_sweep.py MONOTOWER_BINARY (working directory:
the repo). Checks:
- a Monte Carlo campaign of Draugen (24 samples of G_s and M_p; outputs T1, Ts1, Tc1, Tc2): four histogram
  panels, 4 x 2 scatter panels and a grid of four tornado panels (before: a one-row strip); Ts1 does not
  depend on G_s or M_p (the natural sloshing periods (63) hold only the shaft's liquid), so it is the same
  in every sample (checked in the file) and its panels say "constant" and "no rank correlation"; no
  period band is drawn unless asked, and `--band 3.9 4.3 --band-name observed` names it with the share of
  the samples inside, equal to the share counted here from /outputs/values;
- a grid campaign named like the paper's figure 8 (5 values of G_s, spacing = "log"): one PNG of curves,
  no histograms; its axis is logarithmic (tick labels 10^7, 10^8, ...) and the paper's caption is printed;
  `--sheet` of it and a second grid gives two curve panels;
- a `sweep --log` (4 values): one panel, the x label carries the unit the HDF5 file gives for the key
  (/parameter@units; "SI" only when the file has none) and says logarithmic spacing, and every period
  column of the CSV is named at its curve's end.
"""
import csv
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
png_ok = check.png


def pictures(args, tmp):
    """Runs plot_campaign.py (or the tool named first), returns the PNG paths it prints."""
    r = png_check.run_tool("plot_campaign.py", args)
    check(r.returncode == 0, f"plot_campaign.py {' '.join(os.path.basename(a) for a in args)} exits 0 "
          f"{r.stderr.strip()[-300:]}")
    return r.stdout.split()


def svg(tool, args, path):
    r = png_check.run_tool(tool, args + ["-o", path], svg_dir=os.path.dirname(path))
    check(r.returncode == 0, f"{tool} as SVG exits 0 {r.stderr.strip()[-200:]}")
    return png_check.svg_text(path) if os.path.exists(path) else []


def campaign(binary, tmp, name, body):
    path = os.path.join(tmp, name + ".toml")
    with open(path, "w") as f:
        f.write(f'name = "{name}"\nmodel = "{os.path.abspath("models/draugen.toml")}"\n' + body)
    out = os.path.join(tmp, name + ".h5")
    run([binary, "campaign", path, "-o", out, "-q", "-j", "1"])
    return out


def main():
    binary = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        mc = campaign(binary, tmp, "mc", """
[sampling]
method = "monte-carlo"
samples = 24
seed = 7

[[parameter]]
key = "soil.shear_modulus"
distribution = "lognormal"
mean = 5.0e8
std = 1.5e8

[[parameter]]
key = "top_body.mass"
distribution = "normal"
mean = 2.3e7
std = 2.0e6

[outputs]
keep = ["structural_periods[0]", "sloshing_periods[0]", "coupled_periods[0:2]"]
""")
        with h5py.File(mc, "r") as f:
            y = f["/outputs/values"][()]
        check(np.ptp(y[:, 1]) == 0 and np.ptp(y[:, 0]) > 0, f"Ts1 is the same in all samples ({y[0, 1]:.6f} s)")
        pngs = pictures([mc], tmp)
        check([os.path.basename(p) for p in pngs] == ["mc_histograms.png", "mc_scatter.png", "mc_tornado.png"],
              f"a random campaign: histograms, scatter, tornado ({[os.path.basename(p) for p in pngs]})")
        for png, panels in zip(pngs, (4, 8, 4)):
            png_ok(png, panels)
        if len(pngs) == 3:
            frames = png_check.frames(pngs[2])
            rows = len({y0 for _, _, y0, _ in frames})
            check(rows == 2, f"tornado: a grid of {len(frames)} panels in {rows} rows")
        text = campaign_svg([mc], tmp)
        check(any(t.startswith("constant:") for t in text["histograms"]), "histogram of Ts1 says constant")
        check(any("no rank correlation" in t for t in text["tornado"]), "tornado of Ts1 says no rank correlation")
        check(not any("inside" in t or "in band" in t for t in text["histograms"]), "no band drawn unless asked")
        text = campaign_svg([mc, "--band", "3.9", "4.3", "--band-name", "observed"], tmp)
        share = 100 * np.mean((y[:, 0] >= 3.9) & (y[:, 0] <= 4.3))
        check(any(t == f"observed: {share:.1f} % inside" for t in text["histograms"]),
              f"the band is named, T1: {share:.1f} % inside")

        grid = campaign(binary, tmp, "fig08-small", """
[sampling]
method = "grid"

[[parameter]]
key = "soil.shear_modulus"
from = 1.0e7
to = 1.0e9
count = 5
spacing = "log"

[outputs]
keep = ["structural_periods[0:2]", "sloshing_periods[0]"]
""")
        pngs = pictures([grid], tmp)
        check([os.path.basename(p) for p in pngs] == ["fig08-small_curves.png"], f"a grid campaign: curves only {pngs}")
        for png in pngs:
            png_ok(png, 1)
        text = campaign_svg([grid], tmp)["curves"]
        ticks = [text[i + 1] for i, t in enumerate(text[:-1]) if t == "10"]
        check({"7", "8", "9"} <= set(ticks), f"log axis: tick labels 10^7, 10^8, 10^9 ({sorted(set(ticks))})")
        check(any(t.startswith("Paper, Fig. 8:") for t in text), "the paper's caption of figure 8 is printed")
        grid2 = campaign(binary, tmp, "grid-linear", """
[sampling]
method = "grid"

[[parameter]]
key = "top_body.centre_of_gravity"
from = 5.0
to = 20.0
count = 4

[outputs]
keep = ["structural_periods[0]"]
""")
        sheet = os.path.join(tmp, "sheet.png")
        r = png_check.run_tool("plot_campaign.py", [grid, grid2, "--sheet", sheet])
        check(r.returncode == 0, f"--sheet exits 0 {r.stderr.strip()[-200:]}")
        if os.path.exists(sheet):
            png_ok(sheet, 2)

        out = os.path.join(tmp, "sweep.csv")
        run([binary, "sweep", "models/draugen.toml", "--param", "soil.shear_modulus", "--from", "1e7", "--to", "1e9",
             "--count", "4", "--log", "-o", out])
        r = png_check.run_tool("plot_sweep.py", [out])
        check(r.returncode == 0, f"plot_sweep.py exits 0 {r.stderr.strip()[-200:]}")
        png_ok(out[:-4] + ".png", 1)
        text = svg("plot_sweep.py", [out], os.path.join(tmp, "sweep.svg"))
        with h5py.File(out[:-4] + ".h5", "r") as f:
            units = f["/parameter"].attrs["units"]
            units = units.decode() if isinstance(units, bytes) else str(units)
        import figure_file
        want = "SI" if units.startswith("SI units") else figure_file.unit_text(units)
        check(any(t.endswith(f"soil.shear_modulus [{want}]") for t in text), f"sweep x label in [{want}]")
        check(any("logarithmic spacing" in t for t in text), "sweep: spacing read from the file")
        with open(out) as f:
            head = next(csv.reader(f))
        periods = [h for h in head[1:] if not h.split(" [")[0].endswith(("_kind", "_error")) and
                   h.split(" [")[0] not in ("T0", "Tc0")]
        names = sum(1 for t in text if t == "T")
        check(names >= len(periods) + 3, f"sweep: {names - 3} curve names for {len(periods)} period columns")
    return check.exit_code()


def campaign_svg(args, tmp):
    """{kind: text pieces} of the SVG pictures plot_campaign.py writes with --format svg."""
    prefix = os.path.join(tmp, "svg")
    r = png_check.run_tool("plot_campaign.py", args + ["-o", prefix, "--format", "svg"], svg_dir=tmp)
    check(r.returncode == 0, f"plot_campaign.py --format svg exits 0 {r.stderr.strip()[-200:]}")
    return {kind: png_check.svg_text(f"{prefix}_{kind}.svg") if os.path.exists(f"{prefix}_{kind}.svg") else []
            for kind in ("histograms", "scatter", "tornado", "curves")}


if __name__ == "__main__":
    sys.exit(main())
