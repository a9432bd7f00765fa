#!/bin/bash
# Counts, not times: each Clod binary under cachegrind (instructions, cache misses, branch
# mispredictions per function) on the bed that LIGGGHTS settled, tiled to N particles (default
# 10000; after `BED=lig bash bench/run_settle.sh init settle`, `BED=lig NS=10000 bash
# bench/run_settle.sh tile` writes it), STEPS steps (default 50), 1 thread. For changes smaller than the host's drift in wall time: the same binary
# gives the same counts. Cachegrind runs no AVX-512, so give portable builds (build/clod, not
# build-native/clod); it also does not model the hardware's prefetcher or its branch predictor,
# so read a change in counts as the direction of a change in time, and confirm it with
# ab_settle.sh. Needs valgrind (apt-get install valgrind). CG_ARGS goes to cachegrind, e.g. a
# last level of one core's 32 MB for the lines each function takes from memory (DLmr, DLmw):
#   bash bench/cg_settle.sh build/clod /tmp/clod-before
#   N=200000 STEPS=10 CG_ARGS="--LL=33554432,16,64 --D1=49152,12,64" bash bench/cg_settle.sh build/clod
set -u
BENCH="$(cd "$(dirname "$0")" && pwd)"
W="${WORK:-$BENCH/work}/settle-ligbed"
# Absolute, for the scene: its file names are taken from the scene file's folder.
W="$(cd "$W" 2> /dev/null && pwd)" || { echo "cg_settle: no ${WORK:-$BENCH/work}/settle-ligbed" >&2; exit 1; }
N="${N:-10000}"
STEPS="${STEPS:-50}"
CG_ARGS="${CG_ARGS:-}"
command -v valgrind > /dev/null || { echo "cg_settle: no valgrind (apt-get install valgrind)" >&2; exit 1; }
csv="$W/settled_clod_$N.csv"
[ -f "$csv" ] || { echo "cg_settle: no $csv" >&2; exit 1; }
read -r -a b < <(sed -n 's/^box: //p' "$W/settled_clod_$N.box")
end=$(/usr/bin/python3 -c "print($STEPS * 1e-5)")
out=$(mktemp -d)
for bin in "$@"; do
  rm -rf "$out/run" "$out/cg.out"
  # shellcheck disable=SC2086 # CG_ARGS is a list of options
  OMP_NUM_THREADS=1 valgrind --tool=cachegrind --branch-sim=yes --cache-sim=yes $CG_ARGS \
    --cachegrind-out-file="$out/cg.out" "$bin" run "$BENCH/settle/bench.yaml" --out "$out/run" \
    --threads 1 --quiet --set simulation.end_time="$end" --set output.interval=1 \
    --set output.particles_csv=false --set "particles.0.csv=$csv" \
    --set "domain.min=[${b[0]},${b[2]},${b[4]}]" --set "domain.max=[${b[1]},${b[3]},${b[5]}]" \
    > "$out/log" 2>&1 || { echo "$bin: failed:"; tail -5 "$out/log"; continue; }
  echo "== $bin ($N particles, $STEPS steps)"
  /usr/bin/python3 "$BENCH/tools/cachegrind_sum.py" "$out/cg.out" 6
done
rm -rf "$out"
