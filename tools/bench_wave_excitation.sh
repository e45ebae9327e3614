#!/usr/bin/env bash
# Cost of the two X(omega) producers of a time-domain wave run (waves.excitation = "strip" | "trefftz",
# README "Waves (issue 11, time domain)"): every shipped wave scenario, whole process, median wall and CPU
# (user + sys) seconds of REPEAT runs each, with the machine load (uptime) before and after. A benchmark,
# not a timed test; on this shared 2-core machine the wall clock of a busy moment says little: quote the
# CPU medians with the load.
# Usage: bash tools/bench_wave_excitation.sh [MONOTOWER_BINARY] [REPEAT]   (default build/monotower, 3)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:-build/monotower}
REPEAT=${2:-3}
[ -x "$BIN" ] || { echo "bench_wave_excitation: no executable $BIN (build it first)" >&2; exit 2; }
TIMEFORMAT='%R %U %S'
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
median() { printf '%s\n' "$@" | sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
echo "load before: $(uptime)"
for scenario in scenarios/draugen-regular-wave.toml scenarios/draugen-jonswap.toml scenarios/monopile-jonswap.toml; do
  for producer in strip trefftz; do
    walls=()
    cpus=()
    for i in $(seq "$REPEAT"); do
      t=$( { time "$BIN" simulate "$scenario" --set "waves.excitation=\"$producer\"" -o "$OUT/run.h5" \
               > /dev/null 2>&1; } 2>&1 )
      walls+=("$(awk -v t="$t" 'BEGIN { split(t, a, " "); printf "%.2f", a[1] }')")
      cpus+=("$(awk -v t="$t" 'BEGIN { split(t, a, " "); printf "%.2f", a[2] + a[3] }')")
    done
    echo "$scenario $producer: median of $REPEAT: wall $(median "${walls[@]}") s, cpu $(median "${cpus[@]}") s" \
         "(runs: wall ${walls[*]}; cpu ${cpus[*]})"
  done
done
echo "load after: $(uptime)"
