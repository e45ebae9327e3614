#!/usr/bin/python3
"""`rao` reading A, B, X from the hydrodynamic database through the command line (issue 11, item 1).

Run by CTest as /usr/bin/python3 tests/py/test_rao_database.py MONOTOWER_BINARY (working directory: the
repo). Every run uses a private MONOTOWER_CACHE in a temporary folder (never the user's cache). Checks:
- a warm `rao` (its exact samples read back from the cache entry the cold run wrote) prints the same CSV,
  byte for byte, as the cold run, and so does `--no-cache` (which solves afresh and writes no entry);
- the cache entry holds the excitation: /database/excitation_real|imag and /database/heave_excitation,
  with units, and X there equals the rao file's /excitation at the same frequencies (one owner);
- `hydro` on the same grid writes /excitation/... equal to rao's (both the database's exact samples);
- `rao --hydro FILE` with FILE a database of the old format ("monotower hydro database 2", no X): exit 2,
  one line naming the file and the format; the same file as the cache entry: recomputed with a one-line
  notice, the same CSV;
- `simulate` of a Trefftz-excited wave with `--external strip` (a database without X): exit 2, one line.
"""
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def main():
    binary = sys.argv[1]
    model = "models/monopile.toml"
    with tempfile.TemporaryDirectory() as tmp:
        cache = os.path.join(tmp, "cache")
        env = dict(os.environ, MONOTOWER_CACHE=cache)

        def run(*args):
            return subprocess.run([binary, *args], capture_output=True, text=True, env=env)

        def rao(out, *extra):
            return run("rao", model, "--omega-from", "0.3", "--omega-to", "2.5", "--count", "12", "-o", out,
                       *extra)

        def text(path):
            with open(path) as f:
                return f.read()

        cold = rao(os.path.join(tmp, "cold.csv"))
        check(cold.returncode == 0, "cold rao exits 0 (" + cold.stderr.strip()[-200:] + ")")
        entries = os.listdir(cache) if os.path.isdir(cache) else []
        check(len(entries) == 1, "the cold rao wrote one cache entry (%s)" % entries)
        if cold.returncode != 0 or len(entries) != 1:
            print("%d failure(s)" % len(failures))
            return 1
        entry = os.path.join(cache, entries[0])
        stamp = os.stat(entry).st_mtime_ns
        warm = rao(os.path.join(tmp, "warm.csv"))
        check(warm.returncode == 0 and warm.stdout.replace("warm.csv", "cold.csv") == cold.stdout,
              "warm rao prints the cold run's line")
        check(text(os.path.join(tmp, "warm.csv")) == text(os.path.join(tmp, "cold.csv")),
              "warm rao writes the cold run's CSV byte for byte")
        check(os.stat(entry).st_mtime_ns == stamp, "a warm rao solves nothing new (entry not rewritten)")
        nocache = rao(os.path.join(tmp, "nocache.csv"), "--no-cache")
        check(nocache.returncode == 0 and
              text(os.path.join(tmp, "nocache.csv")) == text(os.path.join(tmp, "cold.csv")),
              "rao --no-cache writes the same CSV")

        h5 = os.path.join(tmp, "rao.h5")
        check(rao(h5).returncode == 0, "rao -o .h5 (warm) exits 0")
        with h5py.File(entry, "r") as f, h5py.File(h5, "r") as r:
            d = f["/database"]
            names = ["excitation_real", "excitation_imag", "heave_excitation"]
            check(all(n in d and "units" in d[n].attrs for n in names) and d.attrs["excitation"] == "true",
                  "the cache entry holds X and X_3 with units")
            omega = d["omega"][:]
            w = r["/rao/omega"][:]
            rows = [int(np.argmin(np.abs(omega - x))) for x in w]
            found = all(omega[i] == x for i, x in zip(rows, w))
            check(found, "every rao frequency is an exact sample of the database")
            if found:
                xr = d["excitation_real"][:][rows]
                xi = d["excitation_imag"][:][rows]
                same = (np.array_equal(xr, r["/excitation/horizontal_real"][:]) and
                        np.array_equal(xi, r["/excitation/horizontal_imag"][:]) and
                        np.array_equal(d["heave_excitation"][:][rows], r["/excitation/heave"][:]))
                check(same, "the rao file's X is the database's X, bit for bit")

        hy = os.path.join(tmp, "hydro.h5")
        h = run("hydro", model, "--omega-from", "0.3", "--omega-to", "2.5", "--count", "12", "-o", hy)
        check(h.returncode == 0, "hydro on the rao grid exits 0")
        if h.returncode == 0:
            with h5py.File(hy, "r") as f, h5py.File(h5, "r") as r:
                names = ["/excitation/horizontal_real", "/excitation/horizontal_imag", "/excitation/heave"]
                check(all(n in f and f[n].attrs["units"] == "N/m" and np.array_equal(f[n][:], r[n][:])
                          for n in names), "hydro writes the same X as rao (the database's), with units")

        old = os.path.join(tmp, "old.h5")
        shutil.copy(entry, old)
        with h5py.File(old, "r+") as f:
            d = f["/database"]
            for n in ["excitation_real", "excitation_imag", "heave_excitation"]:
                del d[n]
            del d.attrs["excitation"]
            # a variable-length ASCII string, as the writer's (h5py's default str is UTF-8)
            d.attrs.create("format", "monotower hydro database 2", dtype=h5py.string_dtype("ascii"))
        bad = rao(os.path.join(tmp, "x.csv"), "--hydro", old)
        lines = bad.stderr.strip().splitlines()
        check(bad.returncode == 2 and len(lines) == 1 and old in lines[0] and "another format" in lines[0],
              "an old-format --hydro file: exit 2, one line (%s)" % bad.stderr.strip()[:300])
        shutil.copy(old, entry)
        rec = rao(os.path.join(tmp, "rec.csv"))
        check(rec.returncode == 0 and "recomputing" in rec.stderr and "another format" in rec.stderr and len(rec.stderr.strip().splitlines()) == 1
              and text(os.path.join(tmp, "rec.csv")) == text(os.path.join(tmp, "cold.csv")),
              "an old-format cache entry is recomputed with a one-line notice, same CSV (%s)"
              % rec.stderr.strip()[:200])

        sc = "scenarios/draugen-regular-wave.toml"
        bad = run("simulate", sc, "--external", "strip", "-o", os.path.join(tmp, "w.h5"))
        lines = bad.stderr.strip().splitlines()
        check(bad.returncode == 2 and len(lines) == 1 and sc in lines[0] and "trefftz" in lines[0],
              "trefftz-excited waves with --external strip: exit 2, one line (%s)" % bad.stderr.strip()[:300])
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
