#!/usr/bin/python3
"""compare-hydro on real peer files (issue 22): a Capytaine 2.3.1 dataset (tests/data/capytaine-sphere) and
a WAMIT run with NUMHDR headers (tests/data/wamit-cylinder), both from WEC-Sim's BEMIO examples, Apache 2.0.

Run by CTest as /usr/bin/python3 tests/py/test_peer_files.py MONOTOWER_BINARY (working directory: the
repo). Checks:
- the file as stored (NetCDF-3, Capytaine without netCDF4): exit 2, one line naming the file and the
  conversion;
- converted by xarray to NetCDF-4 (engine h5netcdf, every 20th frequency to keep the solves few): compare-hydro
  exits 0 and its CSV's peer columns are the file's own added_mass, radiation_damping (A_ij, B_ij by
  influenced/radiating dof name) and excitation_force (re + i im, heading 0): 1e-9 relative (the CSV's
  11 digits);
- the WAMIT excerpt (text header line, PER = -1, 0 and three periods): compare-hydro exits 0 and its CSV's
  peer columns are the .1/.3 numbers dimensionalised with the model's rho, g and ULEN = 1 (A = Abar rho L^k,
  B = Bbar rho omega L^k, X = conj(Re + i Im) rho g L^m; 1e-9);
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
        check_wamit(run, model, tmp)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


def check_wamit(run, model, tmp):
    root = "tests/data/wamit-cylinder/cyl"
    out = os.path.join(tmp, "wamit.csv")
    r = run("compare-hydro", model, root, "-o", out)
    check(r.returncode == 0 and "(wamit: 3 frequencies" in r.stdout,
          "compare-hydro reads the WAMIT excerpt (%s)" % (r.stderr.strip() or r.stdout.splitlines()[0]))
    if r.returncode != 0:
        return
    rho, g = 1025.0, 9.81  # the model's
    names = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
    one, three = {}, {}
    for line in open(root + ".1").read().splitlines()[1:]:  # line 1: WAMIT's header
        t = line.split()
        if float(t[0]) > 0:
            w = 2 * np.pi / float(t[0])
            # ULEN = 1: L^k = 1 whatever k
            one[(round(w, 9), names[int(t[1]) - 1], names[int(t[2]) - 1])] = (
                float(t[3]) * rho, float(t[4]) * rho * w)
    for line in open(root + ".3").read().splitlines()[1:]:
        t = line.split()
        w = 2 * np.pi / float(t[0])
        i = int(t[2])
        three[(round(w, 9), names[i - 1])] = np.conj(complex(float(t[5]), float(t[6]))) * rho * g
    err = 0.0
    seen = 0
    with open(out) as f:
        for row in csv.DictReader(f):
            w = round(float(row["omega"]), 9)
            if row["quantity"] in ("A", "B"):
                ref = one.get((w, row["dof_i"], row["dof_j"]))
                if ref is None:
                    continue
                v = ref[0] if row["quantity"] == "A" else ref[1]
                err = max(err, abs(float(row["peer_re"]) - v) / max(abs(v), 1e-30) if abs(v) > 1e-6 else 0.0)
            else:
                v = three[(w, row["dof_i"])]
                err = max(err, abs(complex(float(row["peer_re"]), float(row["peer_im"])) - v) / max(abs(v), 1e-30)
                          if abs(v) > 1e-6 else 0.0)
            seen += 1
    check(seen > 100 and err < 1e-9, "the WAMIT reader gives the file's numbers (%d values, %.1e)" % (seen, err))


if __name__ == "__main__":
    sys.exit(main())
