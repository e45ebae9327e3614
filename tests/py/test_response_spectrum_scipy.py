#!/usr/bin/python3
"""monotower response-spectrum against an independent solver (issue 20): scipy.signal.lsim, whose default
first-order hold integrates the same piecewise-linear input exactly (matrix exponential of the augmented
system), on the real record tests/data/records/NIS090.AT2 (Kobe 1995, Nishi-Akashi 090; README there).

Run by CTest as /usr/bin/python3 tests/py/test_response_spectrum_scipy.py MONOTOWER_BINARY (working
directory: the repo). Checks, for 40 periods from 0.1 to 10 s and dampings 0, 0.05 and 0.2:
- PSA of the CSV = omega^2 max|u| of lsim's response to -a_g, to 1e-9 relative (both exact for the input;
  measured 3e-15 on 2026-12-23);
- the HDF5 output holds the same numbers with its units attributes (s, 1, m/s^2, m/s, m).
"""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np
import scipy.signal as ss

binary = sys.argv[1]
record = "tests/data/records/NIS090.AT2"
with open(record) as f:
    lines = f.read().split("\n")[4:]
a = np.array([float(t) for line in lines for t in line.split()]) * 9.80665  # units of g (line 3)
dt = 0.01  # line 4: "4096    0.0100    NPTS, DT"
t = np.arange(a.size) * dt
periods = np.geomspace(0.1, 10.0, 40)
failures = []
with tempfile.TemporaryDirectory() as tmp:
    csv, h5 = os.path.join(tmp, "s.csv"), os.path.join(tmp, "s.h5")
    for out in (csv, h5):
        args = [binary, "response-spectrum", record, "--damping", "0,0.05,0.2", "-o", out]
        args += ["--periods", ",".join(repr(float(p)) for p in periods)]
        run = subprocess.run(args, capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"response-spectrum failed ({run.returncode}): {run.stderr}")
    d = np.genfromtxt(csv, delimiter=",", names=True, comments="#")
    worst = 0.0
    for T, z, psa in zip(d["period"], d["damping"], d["psa"]):
        w = 2 * np.pi / T
        _, y, _ = ss.lsim(ss.lti([-1.0], [1.0, 2 * z * w, w * w]), a, t)
        worst = max(worst, abs(psa / (w * w * np.abs(y).max()) - 1))
    print(f"{d.size} rows: max relative difference of PSA from scipy.signal.lsim {worst:.3g}")
    if not worst <= 1e-9:
        failures.append(f"PSA differs from lsim by {worst:.3g} (allowed 1e-9)")
    with h5py.File(h5, "r") as f:
        for name, units in (("period", "s"), ("damping", "1"), ("psa", "m/s^2"), ("psv", "m/s"), ("sd", "m")):
            got = f[name].attrs["units"]
            got = got.decode() if isinstance(got, bytes) else str(got)
            if got != units:
                failures.append(f"/{name} units {got!r}, expected {units!r}")
            if not np.allclose(f[name][()], d[name], rtol=1e-15, atol=0):
                failures.append(f"/{name} differs from the CSV column")
for msg in failures:
    print("FAIL:", msg)
sys.exit(1 if failures else 0)
