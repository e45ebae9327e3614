#!/usr/bin/env bash
# Speed benchmark of `monotower rao` (issue 11, targets: 200 frequencies for Draugen <= 2 s cold, <= 0.2 s
# warm; a benchmark, not a timed test): whole-process wall and CPU (user + sys) seconds of REPEAT runs and
# their medians, for
#   cold  a private, emptied $MONOTOWER_CACHE before every run (A, B, X solved: 200 exact samples);
#   warm  the entry the cold runs left (the exact samples read back, no solve);
#   OLD   (optional) another build in the same run, e.g. the previous main, with its own emptied cache;
# and the machine load (uptime) before and after: the machine is shared, its wall clock under load
# overstates the cost, the CPU time less so.
# Usage: bash tools/bench_rao.sh [MONOTOWER_BINARY] [REPEAT] [OLD_BINARY]   (default build/monotower, 3)
#   RAO_ARGS="--height 100 --height 200" (environment) appends arguments to every rao command (wet section
#   loads: one extra radiation solve per frequency).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/monotower}
REPEAT=${2:-3}
OLD=${3:-}
read -r -a EXTRA <<< "${RAO_ARGS:-}"
MODEL=models/draugen.toml
[ -x "$BIN" ] || { echo "bench_rao: no executable $BIN (build it first)" >&2; exit 2; }
[ -z "$OLD" ] || [ -x "$OLD" ] || { echo "bench_rao: no executable $OLD" >&2; exit 2; }
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
TIMEFORMAT='%R %U %S'

# bench LABEL BINARY COLD(1|0): REPEAT runs, prints the medians
bench() {
  local label=$1 bin=$2 cold=$3 out="" t
  for _ in $(seq "$REPEAT"); do
    if [ "$cold" = 1 ]; then rm -rf "$OUT/cache-$label"; fi
    t=$( { time MONOTOWER_CACHE="$OUT/cache-$label" "$bin" rao "$MODEL" --omega-from 0.2 --omega-to 3.0 \
            --count 200 -o "$OUT/rao-$label.h5" "${EXTRA[@]}" > /dev/null 2>&1; } 2>&1 )
    out+="$(awk -v t="$t" 'BEGIN { split(t, a, " "); printf "%.3f %.3f", a[1], a[2] + a[3] }')"$'\n'
  done
  local wall cpu
  wall=$(echo -n "$out" | sort -n -k1 | awk -v n="$REPEAT" '{ w[NR] = $1 } END { print w[int((n + 1) / 2)] }')
  cpu=$(echo -n "$out" | sort -n -k2 | awk -v n="$REPEAT" '{ c[NR] = $2 } END { print c[int((n + 1) / 2)] }')
  printf "%-10s %-40s median wall %6.3f s, CPU %6.3f s (%d runs)\n" "$label" "$bin" "$wall" "$cpu" "$REPEAT"
}

echo "rao $MODEL ${EXTRA[*]}, 200 frequencies 0.2..3 rad/s (targets: cold <= 2 s, warm <= 0.2 s)"
echo "load before: $(uptime)"
[ -z "$OLD" ] || bench old "$OLD" 1
bench cold "$BIN" 1
bench warm "$BIN" 0
echo "cache entry: $(du -h "$OUT"/cache-cold/*.h5 | cut -f1)"
echo "load after: $(uptime)"
