#!/usr/bin/env bash
# Speed benchmark of a 3-hour irregular-sea run (issue 11, "Targets"; a benchmark, not a timed test):
# `simulate scenarios/draugen-jonswap.toml` (10 800 s, 20 Hz output, JONSWAP by inverse FFT), whole process,
# with the scenario's state-space radiation and CVODE BDF (target <= 10 s) and with the exact propagator
# (simulation.integrator = "exact", target <= 2 s). Warm: each binary gets a private hydro cache, filled by
# one unmeasured run first. With OLD (another build's monotower) both programs run in the same session,
# alternately. Prints the machine load (uptime) and the median wall-clock and CPU (user + sys) seconds of
# REPEAT runs: on this shared 2-core machine a busy moment inflates the wall clock; say so with the numbers.
# Usage: bash tools/bench_waves.sh [MONOTOWER_BINARY] [REPEAT] [OLD_BINARY] [SCENARIO]
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/monotower}
REPEAT=${2:-3}
OLD=${3:-}
SCENARIO=${4:-scenarios/draugen-jonswap.toml}
[ -x "$BIN" ] || { echo "bench_waves: no executable $BIN (build it first)" >&2; exit 2; }
[ -z "$OLD" ] || [ -x "$OLD" ] || { echo "bench_waves: no executable $OLD" >&2; exit 2; }
TIMEFORMAT='%R %U %S'
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
median() { printf '%s\n' "$@" | sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
echo "load before: $(uptime)"
for variant in state-space exact; do
  extra=()
  [ "$variant" = exact ] && extra=(--set 'simulation.integrator="exact"')
  for label in new old; do
    bin=$BIN
    [ "$label" = old ] && bin=$OLD
    [ -n "$bin" ] || continue
    export MONOTOWER_CACHE="$OUT/cache-$label"
    "$bin" simulate "$SCENARIO" -o "$OUT/run.h5" "${extra[@]}" > /dev/null 2>&1  # fills the cache
    walls=()
    cpus=()
    for i in $(seq "$REPEAT"); do
      t=$( { time "$bin" simulate "$SCENARIO" -o "$OUT/run.h5" "${extra[@]}" > /dev/null 2>&1; } 2>&1 )
      walls+=("$(awk -v t="$t" 'BEGIN { split(t, a, " "); printf "%.2f", a[1] }')")
      cpus+=("$(awk -v t="$t" 'BEGIN { split(t, a, " "); printf "%.2f", a[2] + a[3] }')")
    done
    echo "$variant, $label ($bin): warm, median of $REPEAT: wall $(median "${walls[@]}") s, cpu $(median "${cpus[@]}") s (runs: ${walls[*]})"
  done
done
echo "load after: $(uptime)"
