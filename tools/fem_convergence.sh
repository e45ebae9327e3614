#!/bin/sh
# The convergence study of the spectral-element reference for the external radiation (tests/reference/
# AxisymmetricFem): p-refinement (p = 3..8 against p = 9, geometric layers = p) for the Draugen-like stepped
# cylinder and models/draugen.toml (all 25 basis functions) at omega = 0.2, 3 rad/s and infinity, and the
# matched Trefftz solution of src/hydro at q2 = 20..160 (heave: q3 = 30..120) against it. It asserts that
# the FEM converges down to its floor (each p closer than the last until 2e-5, p = 8 within 2e-5 of p = 9);
# the matched solution is printed, not asserted (test_fem_radiation holds it). ~10 minutes on an idle core.
# Usage: sh tools/fem_convergence.sh [build-dir]
build=${1:-build}
exec nice -n 10 "$build/tests/test_fem_radiation" "[.fem-study]"
