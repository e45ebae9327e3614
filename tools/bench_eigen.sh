#!/usr/bin/env bash
# Speed benchmark of the eigen-analysis (issue 3, "Speed"; a benchmark, not a timed test):
#   1. the complete Draugen analysis (structural (57), sloshing (63), coupled (58), heave (40); 8 structural
#      and 8 coupled modes, `monotower eigen models/draugen.toml --json`) at the discretisation that gives
#      five stable significant figures (README "Convergence": beam_functions [40, 10, 8], heave_trefftz 60)
#      and at the shipped one (four); best of REPEAT runs; target < 1 s;
#   2. a 60-point sweep of soil.shear_modulus (1e7 .. 1e9, log), the command of README; target < 30 s.
# Prints wall-clock and CPU (user + sys) seconds: on this shared 2-core machine the wall clock of a busy
# moment overstates the cost, the CPU time does not.
# Usage: bash tools/bench_eigen.sh [MONOTOWER_BINARY] [REPEAT]   (default build/monotower, 5)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/monotower}
REPEAT=${2:-5}
MODEL=models/draugen.toml
[ -x "$BIN" ] || { echo "bench_eigen: no executable $BIN (build it first)" >&2; exit 2; }
mkdir -p output
TIMEFORMAT='%R %U %S'

# run ARGS...: prints "wall cpu" of one run of the binary
run() {
  local t
  t=$( { time "$BIN" "$@" > /dev/null 2>&1; } 2>&1 )
  awk -v t="$t" 'BEGIN { split(t, a, " "); printf "%.3f %.3f\n", a[1], a[2] + a[3] }'
}
# best LABEL ARGS...: the best wall and best CPU time of REPEAT runs
best() {
  local label=$1
  shift
  local out=""
  for _ in $(seq "$REPEAT"); do out+="$(run "$@")"$'\n'; done
  echo -n "$out" | awk -v label="$label" -v n="$REPEAT" '
    NF == 2 { if (w == "" || $1 < w) w = $1; if (c == "" || $2 < c) c = $2 }
    END { printf "%s (best of %d): %.3f s wall, %.3f s CPU\n", label, n, w, c }'
}

FIVE=(--set "discretisation.beam_functions=[40, 10, 8]" --set discretisation.heave_trefftz=60)
best "eigen $MODEL, five-figure discretisation (target < 1 s)" eigen "$MODEL" --json "${FIVE[@]}"
best "eigen $MODEL, shipped discretisation" eigen "$MODEL" --json
REPEAT=1 best "sweep $MODEL soil.shear_modulus 1e7..1e9, 60 points (target < 30 s)" \
  sweep "$MODEL" --param soil.shear_modulus --from 1e7 --to 1e9 --count 60 --log -o output/bench-sweep.csv
