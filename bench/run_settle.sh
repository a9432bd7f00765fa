#!/bin/bash
# Case `settle`: Clod beside LIGGGHTS 3.8 and LAMMPS on the same settled soil bed, in one go.
#   bash bench/run_settle.sh [stage ...]      (from anywhere; see bench/README.md)
#   stages (default: all, in order): init settle tile bench table
#   env: CODES="clod lig lmp"  NS="10000 50000 200000"  NPS="1 2"  NBENCH=2000  NWARM=1000
#        CLOD=(built here)  PEERS=../shared/peers  WORK=bench/work  SETTLE_THREADS=$(nproc)
#        BED=own (each code settles its own bed) | lig (every code runs the bed LIGGGHTS settled)
#        REPEAT=1 (bench: each run this many times, the codes taking turns; the fastest is kept)
# Clod is timed as built for this CPU: unless CLOD names a binary, the script builds one with
# -march=native (-DCLOD_NATIVE=ON, which a plain build leaves off) in build-native/.
# Everything is written under $WORK/settle (git-ignored); the table also goes to
# $WORK/settle/results_settle.md. Installs nothing: a missing peer is reported and skipped.
set -u
BENCH="$(cd "$(dirname "$0")" && pwd)"
ROOT="$(dirname "$BENCH")"
PEERS="${PEERS:-$ROOT/../shared/peers}"
WORK="${WORK:-$BENCH/work}"
CLOD="${CLOD:-}"
# The script works in its own folder: a relative CLOD or WORK is taken from where it was called.
[ -n "$CLOD" ] && [ "${CLOD#/}" = "$CLOD" ] && [ -e "$CLOD" ] && CLOD="$PWD/$CLOD"
[ "${WORK#/}" = "$WORK" ] && WORK="$PWD/$WORK"
STAGES="${*:-init settle tile bench table}"
CODES="${CODES:-clod lig lmp}"
NS="${NS:-10000 50000 200000}"
NPS="${NPS:-1 2}"
NBENCH="${NBENCH:-2000}"; NWARM="${NWARM:-1000}"
SETTLE_THREADS="${SETTLE_THREADS:-$(nproc)}"
BED="${BED:-own}"
REPEAT="${REPEAT:-1}"
PY=/usr/bin/python3
MPI="mpirun --allow-run-as-root --bind-to core"
declare -A EXE=([lig]=liggghts [lmp]=lmp) EXT=([lig]=liggghts [lmp]=lammps)
# Tilings of the 10k bed (120 x 30 mm): 1M is 1.2 x 0.3 m, for the scaling table (NS="... 1000000").
declare -A RX=([10000]=1 [50000]=5 [200000]=5 [500000]=10 [1000000]=10)
declare -A RY=([10000]=1 [50000]=1 [200000]=4 [500000]=5 [1000000]=10)
# Each code's own bed differs in contacts per particle (each contact law packs its own bed), so
# the speeds compare codes doing different work; BED=lig gives all three the same particles, in
# a folder of its own.
case $BED in
own) W="$WORK/settle" ;;
lig) W="$WORK/settle-ligbed" ;;
*) echo "run_settle: BED=$BED: use own or lig" >&2; exit 1 ;;
esac

die() { echo "run_settle: $*" >&2; exit 1; }
for N in $NS; do [ -n "${RX[$N]:-}" ] || die "N=$N: the 10k bed tiles only to 10000 (1x1), 50000 (5x1), 200000 (5x4), 500000 (10x5), 1000000 (10x10)"; done

# --- Clod for this CPU: -march=native is opt-in (CLOD_NATIVE), and a benchmark opts in ------
. "$BENCH/native_clod.sh"
[ -z "$CLOD" ] && [[ " $CODES " == *" clod "* ]] && CLOD=$(native_clod run_settle)

# --- which codes can run here ------------------------------------------------------------
codes=""; need_peers=0
for c in $CODES; do
  case $c in
  lig|lmp)
    if ! command -v "${EXE[$c]}" >/dev/null || ! command -v mpirun >/dev/null; then
      echo "run_settle: skipping $c: '${EXE[$c]}' or 'mpirun' not found"
      need_peers=1
      continue
    fi ;;
  clod)
    if [ -z "$CLOD" ] || ! "$CLOD" run --help >/dev/null 2>&1; then
      echo "run_settle: skipping clod: '$CLOD' missing or not working; build it with: scripts/setup"
      continue
    fi ;;
  *) die "unknown code '$c' (use clod, lig, lmp)" ;;
  esac
  codes="$codes $c"
done
[ $need_peers = 1 ] && echo "run_settle: install the peers with: apt-get install liggghts lammps openmpi-bin"
$PY -c "import numpy" 2>/dev/null || die "/usr/bin/python3 lacks numpy: apt-get install python3-numpy"
case " $STAGES " in *" bench "*)
  [ -x /usr/bin/time ] || die "/usr/bin/time missing (peak memory): apt-get install time" ;;
esac

mkdir -p "$W" "$WORK/common"
cd "$W"
box() { sed -n 's/^box: //p' "$1"; }          # xlo xhi ylo yhi zlo zhi of a converter log
ok() { grep -q "^\s*Loop time of" "$1" 2>/dev/null; }
# Timed wall seconds of a bench run (empty if it has none): Clod's run.json, a peer's Loop time.
timed() {
  if [ -f "clod_bench_$1/run.json" ]; then
    $PY -c "import json,sys; print(json.load(open(sys.argv[1]))['timing']['timed_seconds'])" \
      "clod_bench_$1/run.json" 2>/dev/null
  else
    sed -n 's/^\s*Loop time of \([0-9.eE+-]*\).*/\1/p' "log.bench.$1" 2>/dev/null | tail -1
  fi
}
# After round $2 of bench run $1: keep its files if it is the fastest so far, else put back the best.
keep_fastest() {
  local tag=$1 rep=$2 now best
  now=$(timed "$tag"); best=$(cat "best/$tag/timed" 2>/dev/null || true)
  if [ "$rep" = 1 ] || [ -z "$best" ] || { [ -n "$now" ] && $PY -c "import sys; sys.exit(not float(sys.argv[1]) < float(sys.argv[2]))" "$now" "$best"; }; then
    rm -rf "best/$tag" && mkdir -p "best/$tag"
    cp -r mem.$tag.r*.txt log.bench.$tag "best/$tag/" 2>/dev/null
    [ -d clod_bench_$tag ] && cp -r clod_bench_$tag "best/$tag/"
    echo "${now:-}" > "best/$tag/timed"
  else
    rm -rf mem.$tag.r*.txt log.bench.$tag clod_bench_$tag
    cp -r best/$tag/mem.$tag.r*.txt best/$tag/log.bench.$tag . 2>/dev/null
    [ -d best/$tag/clod_bench_$tag ] && cp -r best/$tag/clod_bench_$tag .
  fi
  echo "  $tag round $rep: ${now:-?} s (fastest so far: $(cat best/$tag/timed))"
}

for st in $STAGES; do
  case $st in
  init)    # copies of the peers' inputs; the 10k lattice; its Clod CSV
    cp -f "$PEERS"/settle/* . && cp -f "$PEERS"/common/* ../common/ && chmod -R u+w . ../common
    [ -f init_10000.data ] || $PY ../common/gen_lattice.py 10000
    if [[ " $codes " == *" clod "* ]]; then
      $PY "$BENCH/tools/lammps_data_to_clod_csv.py" init_10000.data init_10000.csv | tee init_10000.box
    fi ;;
  settle)  # settle the 10k lattice for 0.8 s, once per code (untimed); BED=lig: LIGGGHTS only
    settlers=$codes
    if [ "$BED" = lig ]; then
      command -v liggghts >/dev/null || die "BED=lig needs liggghts: apt-get install liggghts"
      settlers=lig
    fi
    for c in $settlers; do
      echo "settle $c 10000"
      if [ "$c" = clod ]; then
        b=($(box init_10000.box))
        rm -rf clod_settle_10000
        "$CLOD" run "$BENCH/settle/settle.yaml" --out clod_settle_10000 --threads "$SETTLE_THREADS" --quiet \
            --set "particles.0.csv=$W/init_10000.csv" \
            --set "domain.min=[${b[0]},${b[2]},${b[4]}]" --set "domain.max=[${b[1]},${b[3]},${b[5]}]" \
            > log.settle.clod.10000 2>&1 || echo "settle clod FAILED: see $W/log.settle.clod.10000"
      else
        ${EXE[$c]} -var N 10000 -in in.settle.${EXT[$c]} -log log.settle.$c.10000 -screen none \
            || echo "settle $c FAILED: see $W/log.settle.$c.10000"
      fi
    done ;;
  tile)    # tile the settled 10k bed laterally to each N (periodic in x, y: seamless)
    tilers=$codes
    [ "$BED" = lig ] && tilers="lig $(echo $codes | sed 's/\blig\b//')"
    for c in $tilers; do for N in $NS; do
      if [ "$BED" = lig ] && [ "$c" = lmp ]; then
        ln -sf settled_lig_$N.data settled_lmp_$N.data     # the same file, read as atom_style sphere
      elif [ "$BED" = lig ] && [ "$c" = clod ]; then
        $PY "$BENCH/tools/lammps_data_to_clod_csv.py" settled_lig_$N.data settled_clod_$N.csv \
            | tee settled_clod_$N.box
      elif [ "$c" = clod ]; then
        b=($(box init_10000.box))
        Lx=$($PY -c "print(${b[1]}-${b[0]})"); Ly=$($PY -c "print(${b[3]}-${b[2]})")
        $PY "$BENCH/tools/tile_clod_csv.py" clod_settle_10000/particles.csv "$Lx" "$Ly" ${RX[$N]} ${RY[$N]} \
            settled_clod_$N.csv --origin "${b[0]}" "${b[2]}" --zmax "${b[5]}" | tee settled_clod_$N.box
      else
        $PY ../common/tile.py settled_${c}_10000.dump ${RX[$N]} ${RY[$N]} settled_${c}_$N.data
      fi
    done; done ;;
  bench)   # NWARM untimed + NBENCH timed steps at each N and core count; peak RSS by /usr/bin/time
    # REPEAT > 1: rounds in which every (N, cores) runs each code in turn, so that the codes see
    # the same minutes of a machine whose speed drifts; each keeps its fastest round (its files
    # are set aside in best/ and put back if a later round is slower).
    for rep in $(seq 1 "$REPEAT"); do
    for N in $NS; do for np in $NPS; do for c in $codes; do
      tag=$c.$N.np$np
      echo "bench $tag${REPEAT:+ (round $rep of $REPEAT)}"
      rm -rf mem.$tag.r*.txt log.bench.$tag clod_bench_$tag
      if [ "$c" = clod ]; then
        b=($(box init_10000.box))
        end=$($PY -c "print(($NWARM + $NBENCH) * 1e-5)")
        max=$($PY -c "print('[%.9g,%.9g,%.9g]' % (${b[0]}+${RX[$N]}*(${b[1]}-${b[0]}), ${b[2]}+${RY[$N]}*(${b[3]}-${b[2]}), ${b[5]}))")
        if [ "$BED" = lig ]; then         # the tiled LIGGGHTS bed's own box
          b=($(box settled_clod_$N.box))
          max="[${b[1]},${b[3]},${b[5]}]"
        fi
        OMP_NUM_THREADS=$np OMP_PLACES=cores OMP_PROC_BIND=close \
          /usr/bin/time -v -o mem.$tag.r0.txt "$CLOD" run "$BENCH/settle/bench.yaml" --out clod_bench_$tag \
            --threads $np --quiet --warmup-steps $NWARM \
            --set simulation.end_time=$end --set output.interval=$end --set output.particles_csv=false \
            --set "particles.0.csv=$W/settled_clod_$N.csv" \
            --set "domain.min=[${b[0]},${b[2]},${b[4]}]" --set "domain.max=$max" \
            > log.bench.$tag 2>&1 || echo "bench $tag FAILED: see $W/log.bench.$tag"
      else
        $MPI -np $np sh -c "/usr/bin/time -v -o mem.$tag.r\$OMPI_COMM_WORLD_RANK.txt ${EXE[$c]} -var N $N \
            -var nwarm $NWARM -var nbench $NBENCH -in in.bench.${EXT[$c]} -log log.bench.$tag -screen none" \
            || echo "bench $tag FAILED: see $W/log.bench.$tag"
        ok log.bench.$tag || echo "bench $tag: no timing in $W/log.bench.$tag"
      fi
      [ "$REPEAT" -gt 1 ] && keep_fastest "$tag" "$rep"
    done; done; done; done ;;
  table)   $PY "$BENCH/tools/settle_table.py" "$W" | tee results_settle.md ;;
  *) die "unknown stage '$st' (use init settle tile bench table)" ;;
  esac
done
