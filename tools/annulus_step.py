#!/usr/bin/python3
"""What the hydrodynamic constraints neglect at a step of R_e under water (issue 13, README "Steps anywhere").

The Trefftz and strip constraints see the wall r = R_e(z) on both sides of a step of R_e below the waterline,
not its horizontal annulus (no no-flux condition on it, no pressure work of its vertical velocity r W'(z_s)).
This compares the monopile with a 0.3 m step of R_e at z = 30 m (4.3 -> 4.0 m, d = 45 m) against the same tower
with the step as a 0.2 m taper, whose sloped wall carries the annulus' normal: the difference bounds what the
annulus adds. Same cases as tests/test_stepped_towers.cpp "a step of R_e below the waterline".

Usage: /usr/bin/python3 tools/annulus_step.py [MONOTOWER]   (default build/monotower)
"""
import json
import subprocess
import sys

EXE = sys.argv[1] if len(sys.argv) > 1 else "build/monotower"
BASE = [[0.0, 5.0, 0.0], [1.0, 5.0, 0.0], [1.0, 5.0, 4.34], [10.0, 5.0, 4.34], [10.0, 4.4, 4.34]]
TOP = [[41.0, 4.0, 3.94], [51.0, 4.0, 3.94], [90.5, 4.1, 4.04], [130.0, 3.8, 3.74]]
VARIANTS = {
    "step": BASE + [[30.0, 4.3, 4.24], [30.0, 4.0, 3.94]] + TOP,
    "taper": BASE + [[29.9, 4.3, 4.24], [30.1, 4.0, 3.94]] + TOP,
}
# R_i steps with R_e, so the shaft is dry (R_i may not step inside the liquid column); the elements basis
# splits at the step.
COMMON = ["--set", "tower.inner_liquid_level=1.0", "--set", 'discretisation.basis="elements"',
          "--set", "discretisation.element_degree=7"]


def periods(profile, external):
    cmd = [EXE, "eigen", "models/monopile.toml", "--json", "--external", external, "--set",
           "tower.profile=" + json.dumps(profile)] + COMMON
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)["structural_periods"][:4]


for external in ("strip", "trefftz"):
    t = {name: periods(p, external) for name, p in VARIANTS.items()}
    rel = [abs(a - b) / b for a, b in zip(t["step"], t["taper"])]
    print(f"{external:8s} step  " + " ".join(f"{x:.6f}" for x in t["step"]) + " s")
    print(f"{external:8s} taper " + " ".join(f"{x:.6f}" for x in t["taper"]) + " s")
    print(f"{external:8s} |step - taper| / taper: " + " ".join(f"{x:.1e}" for x in rel)
          + f"  (worst {max(rel):.1e})")
