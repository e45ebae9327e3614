#!/usr/bin/python3
"""The hydrodynamic database, its cache and the exact propagator through the command line (issue 10).

Run by CTest as /usr/bin/python3 tests/py/test_hydro_database.py MONOTOWER_BINARY (working directory: the
repo). Every run uses a private MONOTOWER_CACHE in a temporary folder (never the user's cache). Checks:
- `eigen` with a cold cache, a warm cache, `--no-cache` and `--hydro FILE` (from `monotower hydro`) print
  the same periods (issue 10: with/without database equal to 1e-8 relative);
- `--hydro` of another model is refused: exit 2, one line naming the first differing input;
- an unreadable `--hydro` file: exit 2; a corrupted cache entry is recomputed with a one-line notice;
- two processes filling the same cache entry at once both succeed and leave a readable entry;
- `simulate` with integrator = "exact" and radiation = "convolution": exit 2;
- a damped state-space run with `exact`: the tip history equals SciPy's expm of the exported
  /statespace (A, B, C, x0) at sample times, 1e-11 of the peak (independent of the code: scipy.linalg).
"""
import os
import re
import subprocess
import sys
import tempfile

import h5py
import numpy as np
from scipy import linalg

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def periods(text):
    return [float(x) for x in re.findall(r"^\s+\d+\s+([0-9.]+)\s", text, re.M)]


def main():
    binary = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, MONOTOWER_CACHE=os.path.join(tmp, "cache"))

        def run(*args):
            return subprocess.run([binary, *args], capture_output=True, text=True, env=env)

        model = "models/monopile.toml" if os.path.exists("models/monopile.toml") else "models/draugen.toml"
        other = "models/draugen.toml" if model != "models/draugen.toml" else "models/monopile.toml"
        cold = run("eigen", model)
        warm = run("eigen", model)
        nocache = run("eigen", model, "--no-cache")
        check(cold.returncode == 0 and warm.returncode == 0 and nocache.returncode == 0,
              "eigen cold / warm / --no-cache exit 0 (" + cold.stderr.strip()[-200:] + ")")
        entries = os.listdir(env["MONOTOWER_CACHE"])
        # two entries: the model's, and that of its richer discretisation behind the error estimates
        # (eigen/DiscretisationError.hpp)
        check(len(entries) == 2 and all(e.endswith(".h5") for e in entries),
              "one cache entry per database, named by its key: %s" % entries)
        pc, pw, pn = periods(cold.stdout), periods(warm.stdout), periods(nocache.stdout)
        check(len(pc) > 4 and pc == pw, "warm cache prints the cold run's periods")
        rel = max(abs(a - b) / b for a, b in zip(pc, pn))
        check(len(pc) == len(pn) and rel < 1e-8, "cached vs --no-cache periods within 1e-8 (%.2e)" % rel)

        db = os.path.join(tmp, "hydro.h5")
        h = run("hydro", model, "--omega-from", "0.5", "--omega-to", "2", "--count", "4", "-o", db)
        check(h.returncode == 0, "hydro writes the database (" + h.stderr.strip()[-200:] + ")")
        with h5py.File(db, "r") as f:
            check("content_key" in f["/database"].attrs and "inputs" in f["/database"].attrs,
                  "the database file carries its content key and inputs")
            missing = []
            f.visititems(lambda n, o: missing.append(n)
                         if isinstance(o, h5py.Dataset) and "units" not in o.attrs else None)
            check(not missing, "every dataset has units (%s)" % missing[:3])
        withfile = run("eigen", model, "--hydro", db)
        check(withfile.returncode == 0 and periods(withfile.stdout) == pc, "eigen --hydro FILE: same periods")

        bad = run("eigen", other, "--hydro", db)
        lines = bad.stderr.strip().splitlines()
        check(bad.returncode == 2 and len(lines) == 1 and "expected" in lines[0],
              "--hydro of another model: exit 2, one line naming the input (%s)" % bad.stderr.strip()[:300])

        junk = os.path.join(tmp, "junk.h5")
        with open(junk, "w") as f:
            f.write("not an HDF5 file\n")
        bad = run("eigen", model, "--hydro", junk)
        check(bad.returncode == 2, "unreadable --hydro file: exit 2 (%s)" % bad.stderr.strip()[:200])

        entry = os.path.join(env["MONOTOWER_CACHE"], entries[0])
        with open(entry, "wb") as f:
            f.write(b"\0garbage")
        rec = run("eigen", model)
        check(rec.returncode == 0 and "recomputing" in rec.stderr and periods(rec.stdout) == pc,
              "corrupted cache entry recomputed with a notice (" + rec.stderr.strip()[:200] + ")")

        os.remove(entry)
        procs = [subprocess.Popen([binary, "eigen", model], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  text=True, env=env) for _ in range(2)]
        outs = [p.communicate() for p in procs]
        check(all(p.returncode == 0 for p in procs) and all(periods(o[0]) == pc for o in outs),
              "two concurrent processes filling one entry both succeed")
        left = sorted(os.listdir(env["MONOTOWER_CACHE"]))
        check(left == entries, "one complete entry, no temporary left (%s)" % left)
        check(run("eigen", model).returncode == 0, "the concurrently written entry is readable")

        sc = "scenarios/draugen-free-decay.toml"
        bad = run("simulate", sc, "--set", "simulation.integrator=exact", "-o", os.path.join(tmp, "x.h5"))
        check(bad.returncode == 2 and "convolution" in bad.stderr, "exact + convolution: exit 2")

        out = os.path.join(tmp, "ss.h5")
        r = run("simulate", sc, "--set", "simulation.integrator=exact", "--set", "simulation.radiation=state-space",
                "--set", "damping.soil_dashpots=true", "--set", "simulation.duration=60", "-o", out)
        check(r.returncode == 0, "exact state-space run exits 0 (" + r.stderr.strip()[-200:] + ")")
        if r.returncode == 0:
            with h5py.File(out, "r") as f:
                A, C, x0 = f["/statespace/A"][:], f["/statespace/C"][:], f["/statespace/x0"][:]
                t, tip = f["/time"][:], f["/tip/displacement"][:]
            err = 0.0
            for k in range(0, len(t), len(t) // 12):
                err = max(err, abs((C @ linalg.expm(A * t[k]) @ x0)[0] - tip[k]))
            rel = err / np.abs(tip).max()
            check(rel < 1e-11, "exact vs SciPy expm of /statespace: %.2e of the peak (< 1e-11)" % rel)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
