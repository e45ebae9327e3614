#!/bin/sh
# Issue 10 targets, whole-process wall time, median of RUNS runs (default 3), with the machine load:
#   eigen draugen cold (empty cache) and warm; 60-point G_s sweep cold and warm; 1000-s Draugen decay with
#   state-space radiation, exact and cvode-bdf (cold and warm); the main job (1200 s convolution, cold and
#   warm); the cache size. With a second binary (e.g. a build of the previous release) the same commands
#   run with it too, in the same run, so that the speed claim compares two programs under the same load.
# Usage: tools/bench_hydro_database.sh [build/monotower] [OLD_BINARY]   (quote `uptime`: the machine
#        may be shared). The old binary gets no --hydro/--no-cache options (it has no database).
set -eu
BIN=${1:-build/monotower}
OLD=${2:-}
RUNS=${RUNS:-3}
CACHE=$(mktemp -d)
OUT=$(mktemp -d)
trap 'rm -rf "$CACHE" "$OUT"' EXIT
export MONOTOWER_CACHE="$CACHE"
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
timed() {  # prints the wall seconds of one run of "$@"
  s=$(date +%s.%N); "$@" >/dev/null 2>&1 || echo "FAILED: $*" >&2; e=$(date +%s.%N); echo "$e - $s" | bc -l
}
bench() {  # name, cold (1: empty the cache before each run), command...
  name=$1; cold=$2; shift 2
  for i in $(seq "$RUNS"); do
    [ "$cold" = 1 ] && rm -rf "${CACHE:?}"/*
    timed "$@"
  done | median | xargs printf "%-52s %8.3f s (median of $RUNS)\n" "$name"
}
SC=scenarios/draugen-free-decay.toml
SS="--set simulation.radiation=state-space --set simulation.duration=1000"
SWEEP="sweep models/draugen.toml --param soil.shear_modulus --from 1e8 --to 1e9 --count 60"
uptime
for B in "$BIN" $OLD; do
  echo "== $B"
  bench "eigen draugen cold" 1 "$B" eigen models/draugen.toml
  bench "eigen draugen warm" 0 "$B" eigen models/draugen.toml
  bench "sweep G_s 60 cold" 1 "$B" $SWEEP -o "$OUT/sweep.csv"
  bench "sweep G_s 60 warm" 0 "$B" $SWEEP -o "$OUT/sweep.csv"
  for m in exact cvode-bdf; do
    [ "$B" = "$OLD" ] && [ "$m" = exact ] && continue  # the old binary has no exact propagator
    bench "decay 1000 s state-space $m cold" 1 "$B" simulate $SC $SS --set simulation.integrator=$m -o "$OUT/d.h5"
    bench "decay 1000 s state-space $m warm" 0 "$B" simulate $SC $SS --set simulation.integrator=$m -o "$OUT/d.h5"
  done
  bench "main job (1200 s convolution) cold" 1 "$B" simulate $SC -o "$OUT/m.h5"
  bench "main job (1200 s convolution) warm" 0 "$B" simulate $SC -o "$OUT/m.h5"
  [ "$B" = "$BIN" ] && du -sh "$CACHE" | awk '{print "cache size after these runs: " $1}'
done
uptime
