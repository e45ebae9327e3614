#!/usr/bin/env bash
# Speed benchmark of `monotower rao` (issue 11, target: 200 frequencies for Draugen <= 2 s cold; a
# benchmark, not a timed test): whole-process wall and CPU (user + sys) seconds of REPEAT runs, their
# medians, and the machine load (uptime) before and after: the machine is shared, its wall clock under load
# overstates the cost, the CPU time does not.
# Usage: bash tools/bench_rao.sh [MONOTOWER_BINARY] [REPEAT] [RAO_ARGS...]   (default build/monotower, 3)
#   RAO_ARGS are appended to the rao command, e.g. `--height 100 --height 200` (wet section loads: one
#   extra radiation solve per frequency).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/monotower}
REPEAT=${2:-3}
shift $(( $# < 2 ? $# : 2 ))
EXTRA=("$@")
MODEL=models/draugen.toml
[ -x "$BIN" ] || { echo "bench_rao: no executable $BIN (build it first)" >&2; exit 2; }
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
TIMEFORMAT='%R %U %S'
echo "load before: $(uptime)"
out=""
for _ in $(seq "$REPEAT"); do
  t=$( { time "$BIN" rao "$MODEL" --omega-from 0.2 --omega-to 3.0 --count 200 -o "$OUT/rao.h5" "${EXTRA[@]}" > /dev/null 2>&1; } 2>&1 )
  out+="$(awk -v t="$t" 'BEGIN { split(t, a, " "); printf "%.3f %.3f", a[1], a[2] + a[3] }')"$'\n'
done
echo -n "$out" | sort -n -k1 | awk -v n="$REPEAT" '{ w[NR] = $1 } END { printf "rao %s '"${EXTRA[*]}"', 200 frequencies: median wall %.3f s of %d runs\n", "'"$MODEL"'", w[int((n + 1) / 2)], n }'
echo -n "$out" | sort -n -k2 | awk -v n="$REPEAT" '{ c[NR] = $2 } END { printf "median CPU %.3f s (target <= 2 s cold)\n", c[int((n + 1) / 2)] }'
echo "load after: $(uptime)"
