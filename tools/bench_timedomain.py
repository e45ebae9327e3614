#!/usr/bin/python3
"""Time-domain benchmark (issue 4), run with Debian's /usr/bin/python3 (numpy, scipy, h5py):

  /usr/bin/python3 tools/bench_timedomain.py [build-dir/monotower] [--durations 100,1000,10000]
                                             [--scipy-duration 1000] [--skip-scipy]

1. `monotower simulate scenarios/draugen-free-decay.toml` sampled at 20 Hz with state-space radiation and
   with the direct convolution, for each duration: process wall time (model, hydrodynamics, kernel and
   fit included), the integrator's own wall time (/solver/statistics/wall_seconds) and steps.
2. The exported pure ODE x' = A x (/statespace/A, C, x0 of the state-space run, tip = C x) integrated by
   SciPy solve_ivp (Radau with jac = A, and DOP853) at rtol = 1e-8, atol = 1e-10 (as the scenario), and
   all of them measured against a matrix-exponential reference x(t_k) = expm(A t_k) x0 (scipy.linalg.expm,
   evaluated at every sample by repeated products with expm(A dt), checked against a direct expm at the
   end): error = max |tip - tip_ref| / max |tip_ref|; the exact propagator (simulation.integrator =
   "exact", issue 10) as a whole process against SciPy's integration time alone.
Prints a table (Markdown) to stdout.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np
import scipy.integrate
import scipy.linalg

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.join(ROOT, "scenarios", "draugen-free-decay.toml")


def simulate(binary, radiation, duration, out, extra=()):
    cmd = [binary, "simulate", SCENARIO, "--set", f'simulation.radiation="{radiation}"', "--set",
           f"simulation.duration={duration}", "--set", "simulation.sample_interval=0.05", "-o", out, *extra]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        sys.exit(f"failed ({p.returncode}): {' '.join(cmd)}\n{p.stdout}\n{p.stderr}")
    with h5py.File(out, "r") as f:
        st = f["/solver/statistics"]
        solver = float(st["wall_seconds"][0])
        steps = int(st["steps"][0])
        tip = f["/tip/displacement"][:]
        t = f["/time"][:]
    return wall, solver, steps, t, tip


def reference(A, x0, C, t):
    """Matrix-exponential reference at uniform samples t (t[0] = 0)."""
    dt = t[1] - t[0]
    E = scipy.linalg.expm(A * dt)
    x = x0.copy()
    out = np.empty(len(t))
    for k in range(len(t)):
        out[k] = C @ x
        x = E @ x
    direct = C @ (scipy.linalg.expm(A * t[-1]) @ x0)  # products vs one exponential at the end
    return out, abs(direct - out[-1]) / np.max(np.abs(out))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary", nargs="?", default=os.path.join(ROOT, "build", "monotower"))
    ap.add_argument("--durations", default="100,1000,10000")
    ap.add_argument("--scipy-duration", type=float, default=1000.0)
    ap.add_argument("--skip-scipy", action="store_true")
    ap.add_argument("--skip-convolution-above", type=float, default=1e9,
                    help="skip the direct convolution for durations above this (s)")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="monotower-bench-")
    durations = [float(x) for x in a.durations.split(",")]

    print("| run | simulated s | process wall s | integrator wall s | steps | max dtip/max tip |")
    print("|---|---|---|---|---|---|")
    ss_file = None
    for d in durations:
        for rad in ("state-space", "convolution"):
            if rad == "convolution" and d > a.skip_convolution_above:
                continue
            out = os.path.join(tmp, f"{rad}-{int(d)}.h5")
            wall, solver, steps, t, tip = simulate(a.binary, rad, d, out)
            err = ""
            if rad == "state-space":
                with h5py.File(out, "r") as f:
                    A = f["/statespace/A"][:]
                    C = f["/statespace/C"][:].ravel()
                    x0 = f["/statespace/x0"][:]
                if d <= 1000:
                    ref, _ = reference(A, x0, C, t)
                    err = f"{np.max(np.abs(tip - ref)) / np.max(np.abs(ref)):.2e}"
                if d == a.scipy_duration:
                    ss_file = out
            print(f"| monotower {rad} (cvode-bdf) | {d:g} | {wall:.2f} | {solver:.2f} | {steps} | {err} |",
                  flush=True)

    if a.skip_scipy:
        return
    if ss_file is None:
        out = os.path.join(tmp, "scipy-ref.h5")
        simulate(a.binary, "state-space", a.scipy_duration, out)
        ss_file = out
    with h5py.File(ss_file, "r") as f:
        A = f["/statespace/A"][:]
        C = f["/statespace/C"][:].ravel()
        x0 = f["/statespace/x0"][:]
        t = f["/time"][:]
        tip_m = f["/tip/displacement"][:]
        solver_m = float(f["/solver/statistics/wall_seconds"][0])
    t0 = time.perf_counter()
    ref, expm_consistency = reference(A, x0, C, t)
    t_ref = time.perf_counter() - t0
    scale = np.max(np.abs(ref))
    print()
    print(f"Pure ODE of the state-space run: {A.shape[0]} states, {a.scipy_duration:g} s, "
          f"expm reference {t_ref:.2f} s (products vs one expm at the end: {expm_consistency:.1e})")
    print()
    print("| solver | rtol | wall s | max dtip/max tip | monotower speed-up at equal or better accuracy |")
    print("|---|---|---|---|---|")
    print(f"| monotower cvode-bdf, atol 1e-10 (scenario) | 1e-8 | {solver_m:.2f} | "
          f"{np.max(np.abs(tip_m - ref)) / scale:.2e} | |")
    fastest_matched = {}
    for integ, rtol, atol in (("cvode-bdf", 1e-8, 1e-14), ("cvode-adams", 1e-8, 1e-14), ("cvode-adams", 1e-10, 1e-14),
                              ("cvode-adams", 1e-12, 1e-16)):
        out = os.path.join(tmp, "matched.h5")
        _, solver, _, t2, tip2 = simulate(a.binary, "state-space", a.scipy_duration, out,
                                          ("--set", f'simulation.integrator="{integ}"', "--set",
                                           f"simulation.rtol={rtol}", "--set", f"simulation.atol={atol}"))
        err = np.max(np.abs(tip2 - ref)) / scale
        fastest_matched[(integ, rtol)] = (solver, err)
        print(f"| monotower {integ}, atol {atol:g} | {rtol:g} | {solver:.2f} | {err:.2e} | |", flush=True)
    # The exact propagator (issue 10): its whole process (eigen, kernel and fit from the warm hydro
    # database, e^{A dt}, output) against SciPy's integration alone.
    out = os.path.join(tmp, "exact.h5")
    wall_exact, _, _, t3, tip3 = simulate(a.binary, "state-space", a.scipy_duration, out,
                                          ("--set", 'simulation.integrator="exact"'))
    err_exact = np.max(np.abs(tip3 - ref)) / scale
    print(f"| monotower exact (whole process) | - | {wall_exact:.2f} | {err_exact:.2e} | |", flush=True)
    for method, rtol, atol in (("Radau", 1e-8, 1e-10), ("DOP853", 1e-8, 1e-10), ("DOP853", 1e-12, 1e-14)):
        kw = {"jac": A} if method == "Radau" else {}
        t0 = time.perf_counter()
        sol = scipy.integrate.solve_ivp(lambda _t, x: A @ x, (0.0, t[-1]), x0, method=method, t_eval=t,
                                        rtol=rtol, atol=atol, **kw)
        wall = time.perf_counter() - t0
        tip = C @ sol.y
        err = np.max(np.abs(tip - ref)) / scale if sol.success and tip.shape == ref.shape else float("nan")
        # speed-up against the fastest monotower run at equal or better accuracy
        best = min((w for w, e in fastest_matched.values() if e <= err), default=None)
        ratio = f"{wall / best:.1f}x" if best else "no monotower run as accurate"
        if err_exact <= err:
            ratio += f"; exact (whole process) {wall / wall_exact:.1f}x"
        print(f"| SciPy {method}, atol {atol:g} | {rtol:g} | {wall:.2f} | {err:.2e} | {ratio} |", flush=True)


if __name__ == "__main__":
    main()
