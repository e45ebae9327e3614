#!/usr/bin/python3
"""Tolerances that mean what they say (issue 10, item 5), with Debian's /usr/bin/python3 (numpy, h5py):

  /usr/bin/python3 tools/tolerance_table.py [build/monotower] [--duration 1000]

1. Global error of the tip of a frozen Draugen free decay (scenarios/draugen-free-decay.toml without its
   `atol` line, so that atol is derived from rtol; radiation "frozen") for cvode-bdf, cvode-adams and ida
   at rtol 1e-6 ... 1e-12, against the exact propagator: the run's own /solver/global_error
   (attribute max_relative_to_peak: max |tip - exact| / max |tip| at its sample times).
2. Energy drift of an undamped monopile decay (scenarios/monopile-free-decay.toml without `atol`,
   radiation "frozen", no dashpots): max_t |E(t) - E(0)| / E(0), E = kinetic + potential (/energy/...),
   for the same integrators and exact.
Prints Markdown tables. Uses a private MONOTOWER_CACHE unless one is set.
"""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def without_atol(path, tmp):
    out = os.path.join(tmp, os.path.basename(path))
    base = os.path.dirname(os.path.abspath(path))
    with open(path) as f, open(out, "w") as g:
        for l in f:
            if l.strip().startswith("atol"):
                continue
            if l.strip().startswith("model") and '"' in l:  # relative to the scenario: make it absolute
                rel = l.split('"')[1]
                l = 'model = "%s"\n' % os.path.normpath(os.path.join(base, rel))
            g.write(l)
    return out


def run(binary, scenario, out, sets):
    cmd = [binary, "simulate", scenario, "-o", out]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"failed ({p.returncode}): {' '.join(cmd)}\n{p.stderr}")


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith("--") else os.path.join(
        ROOT, "build", "monotower")
    duration = float(sys.argv[sys.argv.index("--duration") + 1]) if "--duration" in sys.argv else 1000.0
    tmp = tempfile.mkdtemp(prefix="monotower-tol-")
    os.environ.setdefault("MONOTOWER_CACHE", os.path.join(tmp, "cache"))
    rtols = ["1e-6", "1e-8", "1e-10", "1e-12"]
    methods = ["cvode-bdf", "cvode-adams", "ida"]
    draugen = without_atol(os.path.join(ROOT, "scenarios", "draugen-free-decay.toml"), tmp)
    print(f"Global error of the tip against `exact`, frozen Draugen decay, {duration:g} s, derived atol:\n")
    print("| rtol | " + " | ".join(methods) + " |")
    print("|---|" + "---|" * len(methods))
    for rtol in rtols:
        row = []
        for m in methods:
            out = os.path.join(tmp, "g.h5")
            run(binary, draugen, out, ["simulation.radiation=frozen", f"simulation.duration={duration}",
                                       f"simulation.rtol={rtol}", f"simulation.integrator={m}"])
            with h5py.File(out, "r") as f:
                row.append(f"{f['/solver/global_error'].attrs['max_relative_to_peak']:.1e}")
        print(f"| {rtol} | " + " | ".join(row) + " |", flush=True)
    mono = without_atol(os.path.join(ROOT, "scenarios", "monopile-free-decay.toml"), tmp)
    print(f"\nEnergy drift max |E(t) - E(0)| / E(0), undamped monopile decay (frozen), {duration:g} s:\n")
    print("| rtol | " + " | ".join(methods) + " | exact |")
    print("|---|" + "---|" * (len(methods) + 1))
    for rtol in rtols:
        row = []
        for m in methods + ["exact"]:
            if m == "exact" and rtol != rtols[0]:
                row.append("same")  # rtol does not enter the exact propagator
                continue
            out = os.path.join(tmp, "e.h5")
            run(binary, mono, out, ["simulation.radiation=frozen", f"simulation.duration={duration}",
                                    f"simulation.rtol={rtol}", f"simulation.integrator={m}",
                                    "damping.soil_dashpots=false"])
            with h5py.File(out, "r") as f:
                e = f["/energy/kinetic"][:] + f["/energy/potential"][:]
            row.append(f"{np.max(np.abs(e - e[0])) / e[0]:.1e}")
        print(f"| {rtol} | " + " | ".join(row) + " |", flush=True)


if __name__ == "__main__":
    main()
