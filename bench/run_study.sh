#!/bin/bash
# The study's experiments as benchmark cases: the full-scale funnel (angle of repose, Section 2.7)
# beside the peers' `repose` case, and the full-size soil bin (Section 2.9: its bed, then one
# pass of the seeder). Wall times on this machine, in one run.
#   bash bench/run_study.sh [stage ...]     (from anywhere; see bench/README.md)
#   stages (default: funnel lig lmp table): funnel lig lmp bin table
#   env: THREADS=$(nproc) (Clod's threads and the peers' ranks)  CLOD=(built here)
#        PEERS=../shared/peers  WORK=bench/work  BIN_DEVICE=square
#        BIN_OUT=WORK/study/bin (an existing holeform folder of study.yaml continues there)
#        FUNNEL_SETS="--set ..." (appended to both funnel runs)  PEER_ARGS="-var ..." (to the peers)
#        e.g. a smoke test: FUNNEL_SETS="--set factories.0.mass=0.005 --set simulation.end_time=0.05"
#             PEER_ARGS="-var nfill 500 -var nchunk 1 -var chunk 500"
# funnel: `clod run scenes/funnel_repose.yaml` (the study's optimum, 200 g of 1 mm soil, JKR,
#   automatic time step), run to rest; and the same scene as the peers pose it for timing:
#   cohesionless at their fixed 1e-5 s step (`funnel-peerdt`, same work per particle-step).
# lig:  ../shared/peers/repose with LIGGGHTS, cohesionless (`off`: it has no classic JKR, and its
#   simplified JKR clogs the funnel); lmp: with LAMMPS' hysteretic JKR (about half an hour).
# bin:  `clod holeform scenes/holeform/study.yaml --device BIN_DEVICE` (about 460,000 particles):
#   the bed, then one pass. Hours on 2 cores; it resumes an interrupted bed (docs/holeform.md).
# Each stage writes WORK/study/STAGE.json; `table` prints them and writes WORK/study/results.md.
set -u
BENCH="$(cd "$(dirname "$0")" && pwd)"
ROOT="$(dirname "$BENCH")"
PEERS="${PEERS:-$ROOT/../shared/peers}"
WORK="${WORK:-$BENCH/work}"
CLOD="${CLOD:-}"
# The script works in its own folder: a relative CLOD is taken from where it was called.
[ -n "$CLOD" ] && [ "${CLOD#/}" = "$CLOD" ] && [ -e "$CLOD" ] && CLOD="$PWD/$CLOD"
THREADS="${THREADS:-$(nproc)}"
BIN_DEVICE="${BIN_DEVICE:-square}"
BIN_OUT="${BIN_OUT:-$WORK/study/bin}"
FUNNEL_SETS="${FUNNEL_SETS:-}"
PEER_ARGS="${PEER_ARGS:-}"
STAGES="${*:-funnel lig lmp table}"
PY=/usr/bin/python3
W="$WORK/study"
mkdir -p "$W"
die() { echo "run_study: $*" >&2; exit 1; }
# shellcheck source=bench/native_clod.sh
. "$BENCH/native_clod.sh"
case " $STAGES " in *" funnel "*|*" bin "*) [ -z "$CLOD" ] && CLOD=$(native_clod run_study) ;; esac

# One Clod run, timed by the run itself (run.json) and by /usr/bin/time for the peak memory.
clod_run() {  # NAME LABEL SCENE [--set ...]
  local name=$1 label=$2 scene=$3; shift 3
  echo "run_study: $name: clod run $scene -j $THREADS $*"
  /usr/bin/time -v -o "$W/$name.time" "$CLOD" run "$ROOT/$scene" --out "$W/$name" --overwrite -q \
      -j "$THREADS" "$@" > "$W/$name.log" 2>&1 || die "$name failed; see $W/$name.log"
  $PY - "$W" "$name" "$THREADS" "$label" <<'PY'
import json, re, sys
w, name, threads, label = sys.argv[1:]
r = json.load(open(f"{w}/{name}/run.json"))
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(f"{w}/{name}.time").read()).group(1))
f = r["final"]
share = {k: v / r["wall_seconds"] for k, v in r["phase_seconds"].items()}
out = {"code": "Clod " + r["git_revision"], "case": name, "variant": label,
       "ranks": int(threads), "particles": f["particle_count"], "steps": f["steps"],
       "time_step": r["time_step"], "simulated": f["time"], "wall": r["wall_seconds"],
       "particle_steps_per_second": r["timing"]["particle_steps_per_second"],
       "peak_rss_mib": rss / 1024, "stop": r["stop_reason"], "neighbor_builds": f["neighbor_builds"],
       "neighbor_share": share.get("neighbor", 0.0), "phase_share": share}
json.dump(out, open(f"{w}/{name}.json", "w"), indent=1)
print(f"run_study: {name}: {out['wall']:.0f} s wall, {out['steps']} steps, {out['particle_steps_per_second']:.3g} "
      f"particle-steps/s, neighbour rebuilds {out['neighbor_share']:.0%} of the wall time")
PY
}

# A peer on ../shared/peers/repose, in a copy (the peers' folder is read-only).
peer_run() {  # CODE COHESION
  local code=$1 coh=$2 exe
  exe=$([ "$code" = lig ] && echo liggghts || echo lmp)
  if ! command -v "$exe" >/dev/null || ! command -v mpirun >/dev/null; then
    echo "run_study: skipping $code: '$exe' or 'mpirun' not found (apt-get install liggghts lammps openmpi-bin)"
    return 0
  fi
  local dir="$W/peers"
  [ -d "$dir/repose" ] || { mkdir -p "$dir" && cp -r "$PEERS/repose" "$PEERS/common" "$dir/"; }
  # shellcheck disable=SC2086  # PEER_ARGS is a list of arguments
  (cd "$dir/repose" && { [ -f fill.data ] || $PY make_fill.py > /dev/null; } &&
     /usr/bin/time -v -o "$W/$code.wall" bash run_repose.sh "$code" "$THREADS" "$coh" $PEER_ARGS > "$W/$code.log" 2>&1) ||
    die "$code failed; see $W/$code.log"
  $PY - "$W" "$code" "$coh" "$THREADS" "$dir/repose" <<'PY'
import glob, json, re, sys
w, code, coh, ranks, dir = sys.argv[1:]
tag = f"{code}.{coh}.np{ranks}"
txt = open(f"{dir}/log.repose.{tag}").read()
loops = re.findall(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", txt)
loop = sum(float(l[0]) for l in loops)
steps = sum(int(l[2]) for l in loops)
ps = sum(float(l[2]) * float(l[3]) for l in loops)
rss = sum(int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(f).read()).group(1))
          for f in glob.glob(f"{dir}/mem.repose.{tag}.r*.txt")) / 1024
wall = open(f"{w}/{code}.wall").read()
m = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)", wall)
elapsed = (int(m.group(1) or 0) * 60 + int(m.group(2))) * 60 + float(m.group(3))
name = {"lig": "LIGGGHTS 3.8.0", "lmp": "LAMMPS 29Sep2021"}[code]
variant = {"off": "cohesionless", "jkr": "hysteretic JKR", "sjkr": "simplified JKR"}[coh]
out = {"code": name, "case": "peers/repose", "variant": variant, "ranks": int(ranks),
       "particles": int(loops[-1][3]) if loops else 0, "steps": steps, "time_step": 1e-5,
       "simulated": steps * 1e-5, "wall": elapsed, "loop_wall": loop,
       "particle_steps_per_second": ps / loop if loop else 0.0, "peak_rss_mib": rss}
json.dump(out, open(f"{w}/{code}.json", "w"), indent=1)
print(f"run_study: {code} ({variant}): {elapsed:.0f} s wall, {steps} steps, {out['particle_steps_per_second']:.3g} particle-steps/s")
PY
}

bin_run() {
  local out="$BIN_OUT"
  echo "run_study: bin: clod holeform scenes/holeform/study.yaml --device $BIN_DEVICE -j $THREADS"
  /usr/bin/time -v -o "$W/bin.time" "$CLOD" holeform "$ROOT/scenes/holeform/study.yaml" --out "$out" \
      --device "$BIN_DEVICE" -j "$THREADS" --no-report > "$W/bin.log" 2>&1 || die "bin failed; see $W/bin.log"
  $PY - "$W" "$BIN_DEVICE" "$THREADS" "$out" <<'PY'
import json, sys
w, device, threads, out = sys.argv[1:]
rows = []
for name, run in (("bin bed", f"{out}/bed/run.json"), (f"bin pass ({device})", f"{out}/{device}/run.json")):
    r = json.load(open(run))
    f = r["final"]
    rows.append({"code": "Clod " + r["git_revision"], "case": name, "variant": "the study's scene",
                 "ranks": int(threads), "particles": f["particle_count"], "steps": f["steps"],
                 "time_step": r["time_step"], "simulated": f["time"], "wall": r["wall_seconds"],
                 "particle_steps_per_second": r["timing"]["particle_steps_per_second"],
                 "peak_rss_mib": r.get("memory", {}).get("peak_rss_bytes", 0) / 2**20,
                 "restarted_from": r.get("restarted_from", ""), "stop": r["stop_reason"]})
json.dump(rows, open(f"{w}/bin.json", "w"), indent=1)
for row in rows:
    print(f"run_study: {row['case']}: {row['wall']:.0f} s wall, {row['particles']} particles, "
          f"{row['particle_steps_per_second']:.3g} particle-steps/s")
PY
}

table() {
  $PY - "$W" <<'PY'
import json, os, sys
w = sys.argv[1]
rows = []
for name in ("funnel", "funnel-peerdt", "lig", "lmp", "bin"):
    path = f"{w}/{name}.json"
    if os.path.exists(path):
        got = json.load(open(path))
        rows += got if isinstance(got, list) else [got]
head = ("| case | code | variant | ranks | particles | time step (s) | steps | simulated (s) | wall (s) | "
        "wall per simulated s | particle-steps/s | peak MiB |")
lines = [head, "|" + "---|" * 12]
for r in rows:
    per = r["wall"] / r["simulated"] if r["simulated"] else 0
    lines.append(f"| {r['case']} | {r['code']} | {r['variant']} | {r['ranks']} | {r['particles']:,} | "
                 f"{r['time_step']:.3g} | {r['steps']:,} | {r['simulated']:.2f} | {r['wall']:.0f} | {per:.0f} | "
                 f"{r['particle_steps_per_second']:.3g} | {r['peak_rss_mib']:.0f} |")
# The peers' rows share their case (peers/repose): LIGGGHTS is found by its code.
ref = {r["case"]: r for r in rows if not r["code"].startswith(("LIGGGHTS", "LAMMPS"))}
ref.update({"lig": r for r in rows if r["code"].startswith("LIGGGHTS")})
if "funnel-peerdt" in ref and "lig" in ref:
    a, b = ref["funnel-peerdt"], ref["lig"]
    lines += ["", f"Same work per particle-step (cohesionless, 1e-5 s): Clod / LIGGGHTS = "
              f"{a['particle_steps_per_second'] / b['particle_steps_per_second']:.2f} in particle-steps/s."]
if "funnel" in ref:
    f = ref["funnel"]
    lines += [f"The study's funnel to rest: {f['wall']:.0f} s on {f['ranks']} thread(s) (goal: under 240 s on 2); "
              f"neighbour rebuilds {100 * f.get('neighbor_share', 0):.0f} % of it."]
text = "\n".join(lines) + "\n"
open(f"{w}/results.md", "w").write(text)
print(text)
PY
}

for stage in $STAGES; do
  case $stage in
  funnel)
    # shellcheck disable=SC2086  # FUNNEL_SETS is a list of arguments
    clod_run funnel "the study's optimum: JKR, automatic step" scenes/funnel_repose.yaml \
        --set output.vtk=false $FUNNEL_SETS
    # shellcheck disable=SC2086
    clod_run funnel-peerdt "cohesionless, 1e-5 s step (the peers' variant)" scenes/funnel_repose.yaml \
        --set output.vtk=false \
        --set interactions.0.surface_energy=0 --set simulation.time_step=1.0e-5 $FUNNEL_SETS ;;
  lig) peer_run lig off ;;
  lmp) peer_run lmp jkr ;;
  bin) bin_run ;;
  table) table ;;
  *) die "unknown stage $stage (funnel lig lmp bin table)" ;;
  esac
done
