#!/bin/bash
# A/B of two Clod binaries on one thread each, at the same time, each pinned to a core of its own
# (taskset), on the 200k bed that LIGGGHTS settled (run `BED=lig bash bench/run_settle.sh init
# settle tile` first): 300 warm-up + 700 timed steps. Both see the same minutes of a host whose
# speed drifts by tens of per cent, which alternating runs (ab_settle.sh) cannot give. Each round
# runs twice, the binaries swapping cores, since two cores need not run at the same speed. Prints
# each run and, per round, B's speed over A's (the geometric mean of the two placements).
#   bash bench/ab_pinned.sh A B [ROUNDS]      (ROUNDS default 3; needs 2 cores and taskset)
# Two runs bound to one core (OMP_PROC_BIND without taskset binds every 1-thread process to the
# first core) would share it and each run at half speed.
set -u
BENCH="$(cd "$(dirname "$0")" && pwd)"
W="${WORK:-$BENCH/work}/settle-ligbed"
[ $# -ge 2 ] || { echo "usage: ab_pinned.sh A B [ROUNDS]" >&2; exit 1; }
A=$1 B=$2 ROUNDS=${3:-3}
command -v taskset > /dev/null || { echo "ab_pinned: no taskset (apt-get install util-linux)" >&2; exit 1; }
[ "$(nproc)" -ge 2 ] || { echo "ab_pinned: needs 2 cores, this machine has $(nproc)" >&2; exit 1; }
[ -f "$W/settled_clod_200000.csv" ] || { echo "ab_pinned: no $W/settled_clod_200000.csv" >&2; exit 1; }
read -r -a b < <(sed -n 's/^box: //p' "$W/settled_clod_200000.box")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# run CORE BINARY NAME: one 1-thread run on CORE, its run.json in $out/NAME.
run() {
  OMP_NUM_THREADS=1 taskset -c "$1" "$2" run "$BENCH/settle/bench.yaml" --out "$out/$3" \
    --threads 1 --quiet --warmup-steps 300 --set simulation.end_time=0.01 \
    --set output.interval=0.01 --set output.particles_csv=false \
    --set "particles.0.csv=$W/settled_clod_200000.csv" \
    --set "domain.min=[${b[0]},${b[2]},${b[4]}]" --set "domain.max=[${b[1]},${b[3]},${b[5]}]" \
    > "$out/$3.log" 2>&1 || echo "$2: failed, see $out/$3.log"
}
for r in $(seq 1 "$ROUNDS"); do
  rm -rf "$out"/a0 "$out"/b1 "$out"/a1 "$out"/b0
  run 0 "$A" a0 & run 1 "$B" b1 & wait
  run 1 "$A" a1 & run 0 "$B" b0 & wait
  /usr/bin/python3 - "$out" "$r" "$A" "$B" << 'PY'
import json, math, sys
out, r, a, b = sys.argv[1:]
speed = {}
for name, binary in (("a0", a), ("b1", b), ("a1", a), ("b0", b)):
    j = json.load(open(f"{out}/{name}/run.json"))
    p = j["phase_seconds"]
    speed[name] = j["timing"]["particle_steps_per_second"]
    print(f"round {r} core {name[1]}  {binary}  {speed[name]:.3e} particle-steps/s  "
          f"pair {p['pair_forces']:.2f} s  integrate {p['integrate']:.2f} s")
ratio = math.sqrt(speed["b1"] / speed["a0"] * speed["b0"] / speed["a1"])
print(f"round {r}: B / A = {ratio:.4f}")
PY
done
