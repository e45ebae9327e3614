#!/usr/bin/env bash
# Cost of wet [section_loads] heights in a time-domain run (statespace/WetSectionHistory; a benchmark, not
# a timed test): `simulate SCENARIO` (default the 3-hour JONSWAP run, scenarios/draugen-jonswap.toml) without
# section heights and with HEIGHTS (default three wet ones), whole process, warm hydro cache (one unmeasured
# run first; the SectionHydro solves are not cached, so they are in every measured run). Prints the machine
# load (uptime) and the median wall-clock and CPU seconds of REPEAT runs of each; on this shared 2-core
# machine a busy moment inflates the wall clock: say so with the numbers.
# Usage: bash tools/bench_wet_sections.sh [MONOTOWER_BINARY] [REPEAT] [SCENARIO] [HEIGHTS]
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/monotower}
REPEAT=${2:-3}
SCENARIO=${3:-scenarios/draugen-jonswap.toml}
HEIGHTS=${4:-"[50.0, 100.0, 200.0]"}
[ -x "$BIN" ] || { echo "bench_wet_sections: no executable $BIN (build it first)" >&2; exit 2; }
TIMEFORMAT='%R %U %S'
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
median() { printf '%s\n' "$@" | sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
dir=$(cd "$(dirname "$SCENARIO")" && pwd)
sed -e "s#^model = \"\\.\\./#model = \"$dir/../#" "$SCENARIO" > "$OUT/plain.toml"
cp "$OUT/plain.toml" "$OUT/wet.toml"
printf '\n[section_loads]\nheights = %s\n' "$HEIGHTS" >> "$OUT/wet.toml"
export MONOTOWER_CACHE="$OUT/cache"
echo "load before: $(uptime)"
"$BIN" simulate "$OUT/plain.toml" -o "$OUT/run.h5" > /dev/null 2>&1  # fills the cache
for variant in plain wet; do
  walls=()
  cpus=()
  for i in $(seq "$REPEAT"); do
    t=$( { time "$BIN" simulate "$OUT/$variant.toml" -o "$OUT/run.h5" > /dev/null 2>&1; } 2>&1 )
    walls+=("$(awk -v t="$t" 'BEGIN { split(t, a, " "); printf "%.2f", a[1] }')")
    cpus+=("$(awk -v t="$t" 'BEGIN { split(t, a, " "); printf "%.2f", a[2] + a[3] }')")
  done
  label=$SCENARIO
  [ "$variant" = wet ] && label="$SCENARIO, heights $HEIGHTS"
  echo "$variant ($label): median of $REPEAT: wall $(median "${walls[@]}") s, cpu $(median "${cpus[@]}") s (runs: ${walls[*]})"
done
echo "load after: $(uptime)"
