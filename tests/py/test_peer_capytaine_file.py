#!/usr/bin/python3
"""compare-hydro on a real Capytaine file (issue 22; tests/data/capytaine-sphere, Capytaine 2.3.1, from
WEC-Sim's BEMIO example, Apache 2.0).

Run by CTest as /usr/bin/python3 tests/py/test_peer_capytaine_file.py MONOTOWER_BINARY (working directory:
the repo). Checks:
- the file as stored (NetCDF-3, Capytaine without netCDF4): exit 2, one line naming the file and the
  conversion;
- converted by xarray to NetCDF-4 (engine h5netcdf, every 20th frequency to keep the solves few): compare-hydro
  exits 0 and its CSV's peer columns are the file's own added_mass, radiation_damping (A_ij, B_ij by
  influenced/radiating dof name) and excitation_force (re + i im, heading 0): 1e-9 relative (the CSV's
  11 digits);
- the model is the uniform bottom-mounted cylinder written here (small, quick); the printed differences are
  not a validation (a floating sphere is another body).
"""
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np
import xarray as xr

failures = []
SOURCE = "tests/data/capytaine-sphere/sphere_hydrodynamics.nc"
MODEL = """name = "cylinder"
[environment]
gravity = 9.81
sea_depth = 45.0
water_density = 1025.0
[tower]
length = 95.0
caisson_height = 18.0
shaft_bottom = 9.0
inner_liquid_level = 9.0
profile = [[0.0, 4.25, 1.0], [18.0, 4.25, 1.0], [95.0, 4.25, 1.0]]
[[tower.segment]]
z_from = 0.0
z_to = 95.0
density = 2450.0
youngs_modulus = 3.0e10
[soil]
shear_modulus = 5.0e8
poisson_ratio = 0.3333333333333333
foundation_radius = 20.0
[top_body]
mass = 0.0
[discretisation]
beam_functions = [3, 0, 0]
"""


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def main():
    binary = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, MONOTOWER_CACHE=os.path.join(tmp, "cache"))
        model = os.path.join(tmp, "cylinder.toml")
        with open(model, "w") as f:
            f.write(MODEL)

        def run(*args):
            return subprocess.run([binary, *args], capture_output=True, text=True, env=env)

        r = run("compare-hydro", model, SOURCE)
        err = r.stderr.strip()
        check(r.returncode == 2 and len(err.splitlines()) == 1 and SOURCE in err and "nccopy" in err,
              "the NetCDF-3 file: exit 2, one line with the conversion (%d: %s)" % (r.returncode, err))

        ds = xr.open_dataset(SOURCE, engine="scipy").isel(omega=slice(0, None, 20))
        nc4 = os.path.join(tmp, "sphere4.nc")
        ds.to_netcdf(nc4, engine="h5netcdf")
        out = os.path.join(tmp, "cmp.csv")
        r = run("compare-hydro", model, nc4, "-o", out)
        check(r.returncode == 0, "compare-hydro of the NetCDF-4 conversion exits 0 (%s)" % r.stderr.strip()[-300:])
        check("(capytaine: %d frequencies" % ds.omega.size in r.stdout and "6 DOFs" in r.stdout,
              "compare-hydro names the file's layout (%s)" % r.stdout.splitlines()[0] if r.stdout else "")
        if r.returncode != 0:
            print("%d failure(s)" % len(failures))
            return 1
        A = ds.added_mass
        B = ds.radiation_damping
        X = (ds.excitation_force.sel(complex="re") + 1j * ds.excitation_force.sel(complex="im")).sel(wave_direction=0.0)
        errA = errB = errX = 0.0
        n = 0
        with open(out) as f:
            for row in csv.DictReader(f):
                w = float(row["omega"])
                k = int(np.argmin(np.abs(ds.omega.values - w)))
                i, j = row["dof_i"], row["dof_j"]
                if row["quantity"] in ("A", "B"):
                    ref = float((A if row["quantity"] == "A" else B).isel(omega=k).sel(influenced_dof=i, radiating_dof=j))
                    scale = float(np.abs(A if row["quantity"] == "A" else B).max())
                    e = abs(float(row["peer_re"]) - ref) / scale
                    if row["quantity"] == "A":
                        errA = max(errA, e)
                    else:
                        errB = max(errB, e)
                else:
                    ref = complex(X.isel(omega=k).sel(influenced_dof=i))
                    errX = max(errX, abs(complex(float(row["peer_re"]), float(row["peer_im"])) - ref) / float(np.abs(X).max()))
                n += 1
        check(n > 0, "the CSV has %d rows" % n)
        check(errA < 1e-9 and errB < 1e-9 and errX < 1e-9,
              "the reader gives the file's A, B, X (%.1e, %.1e, %.1e)" % (errA, errB, errX))
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
