#!/usr/bin/python3
"""The pictures of `simulate` files (issue 24): time histories, spectra and the transfer functions a wave run
stores, each opened as a PNG (tests/py/png_check.py: size, ink, number of panels counted as the axes frames
in the image) and, where a label matters, as an SVG whose text stays text.

Run by CTest as /usr/bin/python3 tests/py/test_plot_time_history.py MONOTOWER_BINARY (working directory: the
repo). Runs, shortened where the picture does not need the length:
- draugen-heave-decay (60 s): the heave equation (32) is decoupled from the tip, so the tip, the wall
  elevation and the base loads are exactly 0 (checked in the file): the picture has one panel, heave, and
  names the channels it leaves out (before issue 24: two flat zero panels and no heave);
- draugen-free-decay (300 s) with verify: four panels (tip, wall elevation, base shear, overturning moment;
  heave is 0 with no heave in the initial state); the spectrum stars exactly the modes verify passed with a
  peak (/verification/passed = 1, fft_period > 0), and after `verify --tolerance 1e-12` (every mode fails)
  none, the title naming the failed ones;
- draugen-regular-wave (300 s): the spectrum's span holds every direct period among the first six and the
  10-s wave period (before: a 7-13 s window that hid them);
- draugen-jonswap (2400 s > the 1800-s threshold): six channel panels (wave, tip, heave, wall, shear,
  moment) in a window plus the whole-record overview, seven frames; every panel states the statistics of
  the whole record after the ramp, std to 4 significant figures equal to numpy's of the file; the
  transfer-function picture of the same file has one row of two panels per unit group: 12.
"""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import png_check  # noqa: E402

check = png_check.Checks()


def simulate(binary, scenario, out, *sets):
    check.run([binary, "simulate", scenario, "-o", out] + [x for s in sets for x in ("--set", s)])


def picture(tool, args, expected_panels, svg=None):
    """The tool's PNG checked; with svg the text pieces of the same picture as SVG."""
    return check.picture(tool, args, expected_panels, svg)[1]


def main():
    binary = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        heave = os.path.join(tmp, "heave.h5")
        simulate(binary, "scenarios/draugen-heave-decay.toml", heave)
        with h5py.File(heave, "r") as f:
            still = [c for c in ("tip/displacement", "sloshing/wall_elevation", "loads/base_shear")
                     if not np.any(f[c][()])]
            moves = float(np.abs(f["heave/displacement"][()]).max())
        check(len(still) == 3 and moves > 0, f"heave decay: tip, wall and shear are 0, heave moves ({moves:g} m)")
        text = picture("plot_time_history.py", [heave], 1, os.path.join(tmp, "heave.svg"))
        check(any("heave displacement" in t for t in text), "heave decay: the heave panel is drawn")
        check(any("not drawn (does not move)" in t and "/tip/displacement" in t for t in text),
              "heave decay: the title names the channels left out")
        picture("plot_spectrum.py", [heave], 1)

        free = os.path.join(tmp, "free.h5")
        simulate(binary, "scenarios/draugen-free-decay.toml", free, "simulation.duration=300")
        v = subprocess.run([binary, "verify", free], capture_output=True, text=True)
        check(v.returncode in (0, 1), f"verify on the 300-s free decay runs (exit {v.returncode})")
        picture("plot_time_history.py", [free], 4)
        text = picture("plot_spectrum.py", [free], 1, os.path.join(tmp, "free.svg"))
        with h5py.File(free, "r") as f:
            labels = [x.decode() if isinstance(x, bytes) else x for x in f["/verification/label"][()]]
            passed = f["/verification/passed"][()]
            tfft = f["/verification/fft_period"][()]
            direct = f["/eigen/coupled_periods"][()]
        starred = {lab for lab, p, t in zip(labels, passed, tfft) if p == 1 and t > 0}
        stars = sum(1 for t in text if t.startswith("*"))
        check(stars == len(starred) and stars > 0, f"free decay: {stars} starred labels, verify passed "
              f"{len(starred)} modes with a peak ({sorted(starred)})")
        subprocess.run([binary, "verify", free, "--tolerance", "1e-12"], capture_output=True, text=True)
        text = picture("plot_spectrum.py", [free], 1, os.path.join(tmp, "failed.svg"))
        check(not any(t.startswith("*") for t in text), "every mode failed: no label is starred")
        check(any("verify FAILED" in t for t in text), "every mode failed: the title says which")

        wave = os.path.join(tmp, "regular.h5")
        simulate(binary, "scenarios/draugen-regular-wave.toml", wave, "simulation.duration=300")
        picture("plot_time_history.py", [wave], 6)
        text = picture("plot_spectrum.py", [wave], 1, os.path.join(tmp, "regular.svg"))
        shown = sum(1 for t in text if t.endswith(" s") and t[:-2].replace(".", "").isdigit())
        check(shown >= min(6, len(direct)), f"regular wave: {shown} direct periods labelled (the first six "
              f"of {len(direct)} and more)")
        check(any("wave period 10 s" in t for t in text), "regular wave: the wave period is marked")

        sea = os.path.join(tmp, "jonswap.h5")
        simulate(binary, "scenarios/draugen-jonswap.toml", sea, "simulation.duration=2400")
        text = picture("plot_time_history.py", [sea], 7, os.path.join(tmp, "jonswap.svg"))
        check(any(t.startswith("window drawn above") for t in text), "3-h style run: a window and the overview")
        with h5py.File(sea, "r") as f:
            t = f["/time"][()]
            ramp = float(f["/wave/elevation"].attrs["ramp"])
            tip = f["/tip/displacement"][()][t >= ramp] * 1e3  # drawn in mm
        want = f"std {np.std(tip):.4g}"
        check(any(want in x and "whole record" in x for x in text),
              f"the tip panel states the whole record's {want} mm")
        picture("plot_rao.py", [sea], 12)
    return check.exit_code()


if __name__ == "__main__":
    sys.exit(main())
