#!/usr/bin/python3
"""`monotower eigen -o`: the coupled mode shapes and free-surface profiles of figures 6-7 (issue 3).

Run by CTest as /usr/bin/python3 tests/py/test_eigen_modes.py MONOTOWER_BINARY (working directory: the repo).
Checks, each with its source:
- every dataset carries a `units` attribute (project rule);
- the figure-7 scaling: the free-surface elevation at the shaft wall r = r0 is 1 m for every coupled mode, and
  0 on the axis (f_n(0) = J1(0) = 0, eq. (63)); the wall elevations of the natural modes sum to 1 m;
- /coupled/mode_shapes is the same W_c(z) as /eigen/coupled_modes up to the normalisation (correlation 1);
- the sloshing-type modes (T_c3..T_c5 of Draugen, section 5.2: "surface profile close to that defined by
  Phi_m(r, h + h1)") have a free surface close to the natural mode J1(alpha_n r / r0) / J1(alpha_n),
  alpha_n the n-th root of J1' (scipy, independent of the code): normalised correlation > 0.99 with the
  dominant natural mode (measured: printed).
"""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np
from scipy import special


def main():
    binary = sys.argv[1]
    failures = []

    def check(ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "eigen.h5")
        r = subprocess.run([binary, "eigen", "models/draugen.toml", "-o", path], capture_output=True, text=True)
        check(r.returncode == 0, "eigen -o exits 0 (" + r.stderr.strip() + ")")
        with h5py.File(path, "r") as f:
            missing = []
            f.visititems(lambda name, obj: missing.append(name)
                         if isinstance(obj, h5py.Dataset) and "units" not in obj.attrs else None)
            check(not missing, "every dataset has units " + str(missing))
            eta = f["/coupled/free_surface/elevation"][()]
            rr = f["/coupled/free_surface/r"][()]
            w = f["/coupled/mode_shapes"][()]
            z = f["/coupled/z"][()]
            amp = f["/coupled/sloshing_amplitudes"][()]
            kinds = [k.decode() if isinstance(k, bytes) else str(k) for k in f["/coupled/kinds"][()]]
            w_unit = f["/eigen/coupled_modes"][()]
            check(f["/coupled/mode_shapes"].attrs["units"] in (b"m", "m"), "mode shapes in m")
            check(eta.shape == (len(kinds), rr.size) and w.shape == (len(kinds), z.size), "shapes")
            check(np.allclose(eta[:, -1], 1.0, atol=1e-12), "wall elevation 1 m: " + str(eta[:, -1]))
            check(np.allclose(eta[:, 0], 0.0, atol=1e-12), "no elevation on the axis")
            check(np.allclose(amp.sum(axis=1), 1.0, atol=1e-12), "natural-mode wall elevations sum to 1 m")
            for k in range(len(kinds)):
                c = np.dot(w[k], w_unit[k]) / (np.linalg.norm(w[k]) * np.linalg.norm(w_unit[k]))
                check(abs(abs(c) - 1.0) < 1e-10, "mode %d: same W_c(z) as /eigen/coupled_modes" % (k + 1))
            r0 = rr[-1]
            alphas = special.jnp_zeros(1, amp.shape[1])
            for k, kind in enumerate(kinds):
                if kind != "sloshing":
                    continue
                n = int(np.argmax(np.abs(amp[k])))
                natural = special.j1(alphas[n] * rr / r0) / special.j1(alphas[n])
                corr = np.dot(eta[k], natural) / (np.linalg.norm(eta[k]) * np.linalg.norm(natural))
                check(corr > 0.99, "T_c%d (sloshing): free surface vs natural mode %d, correlation %.6f"
                      % (k + 1, n + 1, corr))
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)


if __name__ == "__main__":
    main()
