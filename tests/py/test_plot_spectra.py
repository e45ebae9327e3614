#!/usr/bin/python3
"""tools/plot_spectra.py (issue 20): the record and floor response spectra of an earthquake run with the
structure's periods marked, and the spectra of a `response-spectrum` file, each opened as a PNG
(tests/py/png_check.py: size, ink, number of panels counted as the axes frames in the image).

Run by CTest as /usr/bin/python3 tests/py/test_plot_spectra.py MONOTOWER_BINARY (working directory: the repo).
- scenarios/monopile-earthquake.toml shortened to 20 s: the file holds /floor_spectrum and
  /ground/record_spectrum (200 rows: 100 periods x 2 dampings, units m/s^2) and the picture has two panels
  (PSA, SD) whose SVG text names Tc1;
- `response-spectrum tests/data/records/NIS090.AT2 -o FILE.h5` and `-o FILE.csv`: two panels each.
"""
import os
import sys
import tempfile

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import png_check  # noqa: E402

check = png_check.Checks()


def main():
    binary = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        run = os.path.join(tmp, "quake.h5")
        check.run([binary, "simulate", "scenarios/monopile-earthquake.toml", "-o", run, "--set",
                   "simulation.duration=20"])
        with h5py.File(run, "r") as f:
            for group in ("/floor_spectrum", "/ground/record_spectrum"):
                n = f[group + "/psa"].shape[0]
                units = f[group + "/psa"].attrs["units"]
                units = units.decode() if isinstance(units, bytes) else str(units)
                check(n == 200 and units == "m/s^2", f"{group}: {n} rows, psa in {units}")
        _, text = check.picture("plot_spectra.py", [run], 2, os.path.join(tmp, "quake.svg"))
        check(any("Tc1" in t for t in text), "the structure's first period is marked (Tc1)")
        for ext in ("h5", "csv"):
            out = os.path.join(tmp, "nis." + ext)
            check.run([binary, "response-spectrum", "tests/data/records/NIS090.AT2", "--damping", "0.02,0.05",
                       "-o", out])
            check.picture("plot_spectra.py", [out], 2)
    return check.exit_code()


if __name__ == "__main__":
    sys.exit(main())
