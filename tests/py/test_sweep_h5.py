#!/usr/bin/python3
"""The sweep HDF5 file carries its provenance (issue 9, item 6): the model text (with --set applied, before
the swept key), the software version, the parameter, the hydrodynamic levels; and it holds the same periods
as the CSV written beside it.

Run by CTest as `/usr/bin/python3 tests/py/test_sweep_h5.py MONOTOWER_BINARY` from the repository root.
Uses only Debian's python3-h5py and -numpy; reads nothing of our code but the files.
"""
import csv
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def main():
    binary = sys.argv[1]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "sweep.csv")
        cmd = [binary, "sweep", "models/draugen.toml", "--param", "soil.shear_modulus", "--from", "2e8", "--to",
               "6e8", "--count", "2", "--external", "strip", "--internal", "strip", "--set",
               "top_body.mass=2.2e7", "-o", out]
        run = subprocess.run(cmd, capture_output=True, text=True)
        if run.returncode != 0:
            print("sweep failed:", run.returncode, run.stderr)
            return 1
        with open(out) as c:
            rows = list(csv.DictReader(c))
        with h5py.File(out[:-4] + ".h5", "r") as f:
            attrs = {k: text(v) for k, v in f.attrs.items()}
            for key in ("model", "software_version", "parameter", "hydro_external", "hydro_internal"):
                if not attrs.get(key):
                    failures.append(f"root attribute {key} missing or empty")
            model = attrs.get("model", "")
            if "[tower]" not in model and "tower" not in model:
                failures.append("root attribute model does not hold the model text")
            if "2.2e+07" not in model and "22000000" not in model:
                failures.append("the model text does not show the --set top_body.mass = 2.2e7")
            if attrs.get("parameter") != "soil.shear_modulus":
                failures.append(f"parameter {attrs.get('parameter')!r}")
            for name, dset in f.items():
                if isinstance(dset, h5py.Dataset) and "units" not in dset.attrs:
                    failures.append(f"{name} has no units attribute")
            t = f["/structural_periods"][...]
            csv_t1 = np.array([float(r["T1 [s]"]) for r in rows])
            if not np.allclose(t[:, 0], csv_t1, rtol=1e-9):
                failures.append(f"T1 in HDF5 {t[:, 0]} and CSV {csv_t1} differ")
            # Issue 24: every CSV header carries its unit, the parameter's from the model's key table, and the
            # HDF5 file holds what the CSV holds (T0, Tc0 and the kinds of the coupled modes included).
            head = list(rows[0].keys())
            if head[0] != "soil.shear_modulus [N/m^2]":
                failures.append(f"first CSV column {head[0]!r}, expected the key with its unit")
            for name in head[1:]:
                # periods in s, kinds, and the estimated relative errors of the periods (issue 18) in 1
                if not (name.endswith(" [s]") or name.endswith("_kind") or name.endswith("_error [1]")):
                    failures.append(f"CSV column {name!r} has no unit")
            if text(f["/parameter"].attrs.get("units", "")) != "N/m^2":
                failures.append(f"/parameter units {f['/parameter'].attrs.get('units')!r}, expected N/m^2")
            for dset, col in (("/heave_dry_period", "T0 [s]"), ("/heave_period", "Tc0 [s]")):
                if dset not in f:
                    failures.append(f"{dset} missing (CSV {col})")
                    continue
                h = f[dset][...]
                c = np.array([float(r[col]) for r in rows])
                if not np.allclose(h, c, rtol=1e-9):
                    failures.append(f"{dset} {h} and CSV {col} {c} differ")
            if "/coupled_kinds" not in f:
                failures.append("/coupled_kinds missing")
            else:
                kinds = f["/coupled_kinds"][...]
                for i, r in enumerate(rows):
                    for k in range(kinds.shape[1]):
                        if text(kinds[i, k]) != r[f"Tc{k + 1}_kind"]:
                            failures.append(f"/coupled_kinds[{i}, {k}] {text(kinds[i, k])!r} != CSV "
                                            f"{r[f'Tc{k + 1}_kind']!r}")
    for m in failures:
        print("FAIL:", m)
    print(f"sweep HDF5 checked, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
