#!/bin/bash
# A/B of Clod binaries on the 200k bed that LIGGGHTS settled (run `BED=lig bash
# bench/run_settle.sh init settle tile` first), as the harness runs Clod but with a shorter
# window: 300 warm-up + 700 timed steps, THREADS threads (default 2). One line per binary, in the
# order given, with its peak resident memory (run.json); repeat a binary to see the run-to-run
# noise.
#   bash bench/ab_settle.sh build-native/clod bench/work/clod.frozen build-native/clod
set -u
BENCH="$(cd "$(dirname "$0")" && pwd)"
W="${WORK:-$BENCH/work}/settle-ligbed"
THREADS="${THREADS:-2}"
[ -f "$W/settled_clod_200000.csv" ] || { echo "ab_settle: no $W/settled_clod_200000.csv" >&2; exit 1; }
read -r -a b < <(sed -n 's/^box: //p' "$W/settled_clod_200000.box")
out=$(mktemp -d)
for bin in "$@"; do
  rm -rf "$out/run"
  OMP_NUM_THREADS=$THREADS OMP_PLACES=cores OMP_PROC_BIND=close "$bin" run "$BENCH/settle/bench.yaml" \
    --out "$out/run" --threads "$THREADS" --quiet --warmup-steps 300 \
    --set simulation.end_time=0.01 --set output.interval=0.01 --set output.particles_csv=false \
    --set "particles.0.csv=$W/settled_clod_200000.csv" \
    --set "domain.min=[${b[0]},${b[2]},${b[4]}]" --set "domain.max=[${b[1]},${b[3]},${b[5]}]" \
    > "$out/log" 2>&1 || { echo "$bin: failed, see $out/log"; continue; }
  /usr/bin/python3 -c "
import json, sys
r = json.load(open('$out/run/run.json')); p = r['phase_seconds']
print('%s  %.3e particle-steps/s  pair %.2f s  reduce %.2f s  peak %.1f MiB' % (sys.argv[1],
      r['timing']['particle_steps_per_second'], p['pair_forces'], p['reduce'],
      r['memory']['peak_rss_bytes'] / 2**20))" "$bin"
done
rm -rf "$out"
