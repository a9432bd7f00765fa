#!/bin/bash
# Every figure of issue 11 in one run, one after the other, on this machine (bench/RESULTS.md):
#   1. the 200k bed LIGGGHTS settled, Clod and LIGGGHTS on 1 and 2 cores, fastest of REPEAT rounds;
#   2. the study's full-scale funnel to rest, and its cohesionless 1e-5 s variant (run_study.sh);
#      then LIGGGHTS on the peers' funnel, cohesionless (`peers`: run_study.sh lig, 10–20 min);
#   3. the scaling table, 10k to 1M particles, Clod on 1 and 2 threads;
#   4. one pass of the full-size bin (scenes/holeform/study.yaml), after its bed: the bed is built
#      in BIN_OUT unless one is there already (then only the pass is timed; the bed's own figure
#      is that of the run that built it).
#   0. on a fresh clone, first: the 10k bed settled by LIGGGHTS (untimed) and tiled for 1 and 3;
#   bash bench/run_harness.sh            (nothing else should run meanwhile: about an hour with
#                                         a bed in BIN_OUT, about two without, on 2 cores)
#   env: CLOD=(built here, native)  REPEAT=3  BIN_OUT=bench/work/study/bin  STAGES="bed funnel
#        peers scaling bin"  LOG=bench/work/harness.log (each stage's start and end, UTC)
# Each stage's own table is where its script writes it; the log says when each one ran, so that a
# ratio is known to come from this run.
set -u
BENCH="$(cd "$(dirname "$0")" && pwd)"
# shellcheck disable=SC2034  # ROOT: native_clod.sh builds there
ROOT="$(dirname "$BENCH")"
CLOD="${CLOD:-}"
[ -n "$CLOD" ] && [ "${CLOD#/}" = "$CLOD" ] && CLOD="$PWD/$CLOD"
REPEAT="${REPEAT:-3}"
STAGES="${STAGES:-bed funnel peers scaling bin}"
LOG="${LOG:-$BENCH/work/harness.log}"
mkdir -p "$(dirname "$LOG")"
# `clod holeform` keeps a finished pass, and the bin stage would then report an old pass as this
# run's: say so before the first stage rather than after the others.
BIN_OUT="${BIN_OUT:-$BENCH/work/study/bin}"
BIN_DEVICE="${BIN_DEVICE:-square}"
export BIN_OUT BIN_DEVICE
case " $STAGES " in *" bin "*)
  for pass in blank "$BIN_DEVICE"; do
    if [ -e "$BIN_OUT/$pass/run.json" ]; then
      echo "run_harness: $BIN_OUT/$pass holds a finished pass, which the bin stage would not time" \
           "again: move it away (the bed in $BIN_OUT/bed may stay), or give another BIN_OUT" >&2
      exit 1
    fi
  done ;;
esac
# shellcheck source=bench/native_clod.sh
. "$BENCH/native_clod.sh"
[ -z "$CLOD" ] && CLOD=$(native_clod run_harness)
[ -x "$CLOD" ] || { echo "run_harness: no Clod binary at '$CLOD'" >&2; exit 1; }
export CLOD
stamp() { echo "$(date -u +%FT%TZ) $*" | tee -a "$LOG"; }
# The bed and scaling stages time the 10k bed LIGGGHTS settled, tiled. A fresh clone has none:
# settle it once (LIGGGHTS, 1 rank, 0.8 s: untimed, about 5 minutes) and tile it for both stages'
# folders, the scaling stage's from the same settled bed.
SETTLED="$BENCH/work/settle-ligbed/settled_lig_10000.dump"
SCALING_NS="10000 50000 200000 1000000"
prepare_beds() {
  if [ ! -f "$SETTLED" ]; then
    stamp "prepare: settling the 10k bed with LIGGGHTS (untimed)"
    BED=lig NS=200000 CODES="clod lig" bash "$BENCH/run_settle.sh" init settle tile || return 1
  fi
  [ -f "$SETTLED" ] || { stamp "prepare: LIGGGHTS left no $SETTLED"; return 1; }
  local scaling="$BENCH/work-scaling/settle-ligbed" n
  for n in $SCALING_NS; do
    [ -f "$scaling/settled_clod_$n.csv" ] && continue
    stamp "prepare: tiling the settled bed for the scaling stage"
    mkdir -p "$scaling" && ln -sf "$SETTLED" "$scaling/settled_lig_10000.dump" &&
      BED=lig NS="$SCALING_NS" CODES=clod WORK="$BENCH/work-scaling" bash "$BENCH/run_settle.sh" init &&
      BED=lig NS="$SCALING_NS" CODES="lig clod" WORK="$BENCH/work-scaling" bash "$BENCH/run_settle.sh" tile ||
      return 1
    break
  done
}
stamp "harness start: $CLOD ($("$CLOD" --version 2>/dev/null | head -1)), $(nproc) cores"
case " $STAGES " in *" bed "*|*" scaling "*)
  prepare_beds || { stamp "prepare: failed"; exit 1; } ;;
esac
for stage in $STAGES; do
  stamp "$stage: start"
  case $stage in
  bed)
    BED=lig NS=200000 CODES="clod lig" NPS="1 2" REPEAT=$REPEAT bash "$BENCH/run_settle.sh" bench table ;;
  funnel)
    bash "$BENCH/run_study.sh" funnel ;;
  peers)
    bash "$BENCH/run_study.sh" lig ;;
  scaling)
    BED=lig NS="10000 50000 200000 1000000" CODES=clod NPS="1 2" NWARM=300 NBENCH=700 REPEAT=$REPEAT \
      WORK="$BENCH/work-scaling" bash "$BENCH/run_settle.sh" bench table ;;
  bin)
    bash "$BENCH/run_study.sh" bin ;;
  *)
    stamp "unknown stage $stage (bed funnel peers scaling bin)"; exit 1 ;;
  esac || { stamp "$stage: failed"; exit 1; }
  stamp "$stage: done"
done
bash "$BENCH/run_study.sh" table
stamp "harness done"
