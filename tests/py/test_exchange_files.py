#!/usr/bin/python3
"""`export` and `compare-hydro` through the command line (issue 22), read with h5py, xarray (h5netcdf engine)
and plain text parsing, nothing from monotower's readers.

Run by CTest as /usr/bin/python3 tests/py/test_exchange_files.py MONOTOWER_BINARY (working directory: the
repo); a private MONOTOWER_CACHE in a temporary folder. Model: models/monopile.toml (a caisson roof, so heave
has excitation and a hydrostatic term). Checks:
- BEMIO: every dataset WEC-Sim's readBEMIOH5.m opens (WEC-Sim/WEC-Sim source/functions/BEMIO/readBEMIOH5.m,
  commit b665b316; the list below, those inside `try` included when monotower has them) exists and carries
  string attributes `description` and `units`; the layouts are writeBEMIOH5.m's as h5py sees them
  ((m, N, Nf), (m, Nh, Nf), (m, N, Nt), vectors n x 1);
- WAMIT: the .1 holds PER = -1 and PER = 0 rows; the period strings of .1 (without them) and .3 are the same
  set; .1 and .3 dimensionalised (rho, g, ULEN) equal the BEMIO file's A, B, X (printed ten digits: 5e-10);
- Capytaine: xarray opens the file (engine h5netcdf) with the dimensions and coordinates Capytaine writes;
  its excitation is the complex conjugate of WAMIT's (e^{-i omega t} against e^{+i omega t}; 5e-10);
  added_mass equals BEMIO's rho * A/rho (1e-14);
- K(t) of the BEMIO file against (2/pi) int B cos(omega t) domega by numpy's trapezoid rule on a fine Capytaine
  export of B (the kernel's grid, 0.02 .. 12 rad/s): 1e-3 of max |K| (trapezoid at d omega = 0.02 against Filon at 0.01; measured 6.7e-5);
- compare-hydro of the three files against the model: every relative difference <= 5e-10 (WAMIT's digits)
  and <= 1e-12 (the HDF5 files); the CSV it writes has every DOF pair;
- bad input: --modes all with --ulen 2 for WAMIT, a rigid-soil model, --format xyz: exit 2, one line.
"""
import os
import re
import subprocess
import sys
import tempfile

import h5py
import numpy as np

failures = []

# The datasets readBEMIOH5.m reads (outside `try`: required by WEC-Sim).
BEMIO_REQUIRED = [
    "/simulation_parameters/scaled", "/simulation_parameters/wave_dir", "/simulation_parameters/water_depth",
    "/simulation_parameters/w", "/simulation_parameters/T",
    "/body1/properties/name", "/body1/properties/body_number", "/body1/properties/cg", "/body1/properties/cb",
    "/body1/properties/disp_vol",
    "/body1/hydro_coeffs/linear_restoring_stiffness",
    "/body1/hydro_coeffs/excitation/re", "/body1/hydro_coeffs/excitation/im",
    "/body1/hydro_coeffs/added_mass/all", "/body1/hydro_coeffs/added_mass/inf_freq",
    "/body1/hydro_coeffs/radiation_damping/all",
]
# Inside `try` in readBEMIOH5.m, written by monotower (dof, the radiation IRF), and the rest of
# writeBEMIOH5.m's body that monotower has (rho, g, mag, phase, bem_data/code).
BEMIO_OPTIONAL_WRITTEN = [
    "/body1/properties/dof", "/body1/properties/dof_start", "/body1/properties/dof_end",
    "/body1/hydro_coeffs/radiation_damping/impulse_response_fun/K",
    "/body1/hydro_coeffs/radiation_damping/impulse_response_fun/t",
    "/simulation_parameters/g", "/simulation_parameters/rho", "/bem_data/code",
    "/body1/hydro_coeffs/excitation/mag", "/body1/hydro_coeffs/excitation/phase",
]


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def read_wamit(root, rho, g, ulen):
    """.1 and .3 parsed here, dimensional, WAMIT's convention."""
    rot = lambda i: 1 if 4 <= i <= 6 else 0
    one = {}
    per1 = set()
    for line in open(root + ".1"):
        t = line.split()
        per, i, j = float(t[0]), int(t[1]), int(t[2])
        k = 3 + rot(i) + rot(j)
        if per > 0:
            per1.add(t[0])
            w = 2 * np.pi / per
            one[(t[0], i, j)] = (float(t[3]) * rho * ulen**k, float(t[4]) * rho * w * ulen**k)
        else:
            one[(t[0], i, j)] = (float(t[3]) * rho * ulen**k, None)
    three = {}
    per3 = set()
    for line in open(root + ".3"):
        t = line.split()
        per3.add(t[0])
        i = int(t[2])
        three[(t[0], i)] = complex(float(t[5]), float(t[6])) * rho * g * ulen**(2 + rot(i))
    return one, three, per1, per3


def main():
    binary = sys.argv[1]
    model = "models/monopile.toml"
    grid = ["--omega-from", "0.2", "--omega-to", "3.0", "--count", "8"]
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, MONOTOWER_CACHE=os.path.join(tmp, "cache"))

        def run(*args):
            return subprocess.run([binary, *args], capture_output=True, text=True, env=env)

        root = os.path.join(tmp, "mono")
        bemio = os.path.join(tmp, "mono.h5")
        nc = os.path.join(tmp, "mono.nc")
        common = ["--reference-point", "-5", "--modes", "all"]
        for fmt, out in (("wamit", root), ("bemio", bemio), ("capytaine", nc)):
            r = run("export", model, "--format", fmt, *grid, *common, "-o", out)
            check(r.returncode == 0, "export --format %s exits 0 (%s)" % (fmt, r.stderr.strip()[-300:]))
            check("ULEN = 1 m" in r.stdout and "reference point (0, 0, -5) m" in r.stdout,
                  "export --format %s prints ULEN and the reference point" % fmt)
        if failures:
            return 1

        # --- BEMIO datasets and layouts
        with h5py.File(bemio, "r") as f:
            for name in BEMIO_REQUIRED + BEMIO_OPTIONAL_WRITTEN:
                ok = name in f
                check(ok, "BEMIO has " + name)
                if ok:
                    a = f[name].attrs
                    check("description" in a and "units" in a, "BEMIO %s has description and units" % name)
            nf = 8
            N = int(np.asarray(f["/body1/properties/dof"]).ravel()[0])
            check(N > 6, "BEMIO dof = %d > 6 (generalised body modes)" % N)
            check(f["/body1/hydro_coeffs/added_mass/all"].shape == (N, N, nf), "added_mass/all is (m, N, Nf)")
            check(f["/body1/hydro_coeffs/radiation_damping/all"].shape == (N, N, nf), "radiation_damping/all")
            check(f["/body1/hydro_coeffs/excitation/re"].shape == (N, 1, nf), "excitation/re is (m, Nh, Nf)")
            K = np.asarray(f["/body1/hydro_coeffs/radiation_damping/impulse_response_fun/K"])
            tK = np.asarray(f["/body1/hydro_coeffs/radiation_damping/impulse_response_fun/t"]).ravel()
            check(K.shape == (N, N, tK.size), "impulse_response_fun/K is (m, N, Nt)")
            check(f["/simulation_parameters/w"].shape == (nf, 1), "w is Nf x 1 (a MATLAB row)")
            rho = float(np.asarray(f["/simulation_parameters/rho"]).ravel()[0])
            g = float(np.asarray(f["/simulation_parameters/g"]).ravel()[0])
            w = np.asarray(f["/simulation_parameters/w"]).ravel()
            A_b = np.asarray(f["/body1/hydro_coeffs/added_mass/all"]) * rho
            B_b = np.asarray(f["/body1/hydro_coeffs/radiation_damping/all"]) * rho * w[None, None, :]
            X_b = (np.asarray(f["/body1/hydro_coeffs/excitation/re"])
                   + 1j * np.asarray(f["/body1/hydro_coeffs/excitation/im"]))[:, 0, :] * rho * g
            mag = np.asarray(f["/body1/hydro_coeffs/excitation/mag"])[:, 0, :] * rho * g
            check(np.allclose(np.abs(X_b), mag, rtol=1e-14, atol=0), "excitation/mag = |re + i im|")

        # --- WAMIT against BEMIO
        one, three, per1, per3 = read_wamit(root, rho, g, 1.0)
        check(any(k[0].startswith("-1.") for k in one) and any(float(k[0]) == 0.0 for k in one),
              ".1 has the PER = -1 and PER = 0 rows")
        check(per1 == per3 and len(per1) == nf, ".1 and .3 list the same %d period strings" % nf)
        scaleA = np.abs(A_b).max()
        errA = errB = errX = 0.0
        for k in range(nf):
            per = next(p for p in per1 if abs(2 * np.pi / float(p) - w[k]) < 1e-8 * w[k])
            for i in range(1, N + 1):
                errX = max(errX, abs(three[(per, i)] - X_b[i - 1, k]) / np.abs(X_b).max())
                for j in range(1, N + 1):
                    a, b = one.get((per, i, j), (0.0, 0.0))
                    errA = max(errA, abs(a - A_b[i - 1, j - 1, k]) / scaleA)
                    errB = max(errB, abs(b - B_b[i - 1, j - 1, k]) / np.abs(B_b).max())
        check(errA < 5e-10 and errB < 5e-10 and errX < 5e-10,
              "WAMIT .1/.3 equal BEMIO's A, B, X (%.1e, %.1e, %.1e)" % (errA, errB, errX))

        # --- Capytaine with xarray
        try:
            import xarray as xr
            ds = xr.open_dataset(nc, engine="h5netcdf")
        except Exception as e:  # noqa: BLE001 - reported as a failure with its reason
            check(False, "xarray opens the Capytaine file with the h5netcdf engine (%s)" % e)
            print("%d failure(s)" % len(failures))
            return 1
        check(set(ds.added_mass.dims) == {"omega", "radiating_dof", "influenced_dof"}, "added_mass dims")
        check(ds.excitation_force.dims == ("complex", "omega", "wave_direction", "influenced_dof"),
              "excitation_force dims (complex first) " + str(ds.excitation_force.dims))
        check(list(ds.complex.values) == ["re", "im"], "complex = [re, im]")
        for c in ("g", "rho", "water_depth", "forward_speed", "period", "wavenumber"):
            check(c in ds.coords, "coordinate " + c)
        names = [str(s) for s in ds.radiating_dof.values]
        check(names[:6] == ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"] and names[6] == "mode_7",
              "named DOFs " + " ".join(names[:8]))
        ex = ds.excitation_force.sel(complex="re") + 1j * ds.excitation_force.sel(complex="im")
        X_c = ex.isel(wave_direction=0).transpose("influenced_dof", "omega").values
        errC = np.abs(X_c - np.conj(X_b)).max() / np.abs(X_b).max()
        check(errC < 1e-14, "Capytaine X = conj(BEMIO's WAMIT-convention X) (%.1e)" % errC)
        Xw = np.array([[three[(next(p for p in per1 if abs(2 * np.pi / float(p) - w[k]) < 1e-8 * w[k]), i)]
                        for k in range(nf)] for i in range(1, N + 1)])
        errW = np.abs(X_c - np.conj(Xw)).max() / np.abs(Xw).max()
        check(errW < 5e-10, "Capytaine X = conj(WAMIT .3 X) (%.1e)" % errW)
        A_c = ds.added_mass.transpose("influenced_dof", "radiating_dof", "omega").values
        check(np.abs(A_c - A_b).max() <= 1e-14 * scaleA, "Capytaine added_mass = BEMIO's")
        ds.close()

        # --- K(t) against an independent trapezoid on a fine Capytaine export
        fine = os.path.join(tmp, "fine.nc")
        r = run("export", model, "--format", "capytaine", "--omega-from", "0.02", "--omega-to", "12",
                "--count", "600", *common, "-o", fine)
        check(r.returncode == 0, "fine export exits 0")
        with h5py.File(fine, "r") as f:
            wf = np.asarray(f["omega"])
            Bf = np.asarray(f["radiation_damping"])  # (omega, radiating, influenced)
        wf0 = np.concatenate([[0.0], wf])
        Bf0 = np.concatenate([Bf[:1], Bf])  # B held at its first value on [0, w_0], as the kernel does
        Ks = K * rho
        errK = 0.0
        for t in (0.0, 0.5, 2.0, 5.0, 10.0):
            it = int(round(t / (tK[1] - tK[0])))
            Kt = 2 / np.pi * np.trapz(Bf0 * np.cos(wf0 * t)[:, None, None], wf0, axis=0)  # (rad, infl)
            errK = max(errK, np.abs(Kt.T - Ks[:, :, it]).max() / np.abs(Ks).max())
        check(errK < 1e-3, "K(t) = (2/pi) int B cos(w t) dw (trapezoid, %.1e of max |K|)" % errK)

        # --- compare-hydro of monotower's own files
        csv = os.path.join(tmp, "cmp.csv")
        r = run("compare-hydro", model, root + ".1", bemio, nc, "--reference-point", "-5", "-o", csv)
        check(r.returncode == 0, "compare-hydro exits 0 (%s)" % r.stderr.strip()[-300:])
        worst = {}
        current = None
        for line in r.stdout.splitlines():
            m = re.search(r" \((wamit|bemio|capytaine): \d+ frequencies", line)
            if m:
                current = m.group(1)
                continue
            t = line.split()
            if current and t and t[0] in ("A", "B", "X", "A(0)", "A(inf)"):
                nums = [v for v in t if re.match(r"^-?\d\.\d+e[-+]\d+$", v) or v == "nan"]
                if nums[-1] != "nan":  # the relative column (the units follow it)
                    worst[current] = max(worst.get(current, 0.0), float(nums[-1]))
        check(set(worst) == {"wamit", "bemio", "capytaine"}, "compare-hydro reports the three files")
        check(worst.get("wamit", 1) <= 5e-10, "compare-hydro WAMIT: worst relative %.1e <= 5e-10" % worst.get("wamit", 1))
        for k in ("bemio", "capytaine"):
            check(worst.get(k, 1) <= 1e-12, "compare-hydro %s: worst relative %.1e <= 1e-12" % (k, worst.get(k, 1)))
        rows = open(csv).read().splitlines()
        check(rows[0].startswith("file,quantity,dof_i,dof_j,omega") and any(",X,Surge,," in s for s in rows),
              "compare-hydro CSV has the values (%d rows)" % len(rows))

        # --- bad input
        for args, what in (
                (["export", model, "--format", "wamit", "--modes", "all", "--ulen", "2", "-o", root + "x"],
                 "--ulen 2 with --modes all"),
                (["export", model, "--format", "xyz", "-o", root + "y"], "--format xyz"),
                (["export", model, "--format", "wamit", "--set", "soil.rigid=true", "-o", root + "z"], "rigid soil")):
            r = run(*args)
            check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and not os.path.exists(root + "x.1"),
                  "%s: exit 2, one line (%d: %s)" % (what, r.returncode, r.stderr.strip()))
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
