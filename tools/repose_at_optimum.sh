#!/usr/bin/env bash
# The study's funnel test (scenes/funnel_repose.yaml, Section 2.7) at its calibrated optimum, run
# to rest for several seeds; each finished pile is measured in 4 and 36 directions and its small
# record committed under docs/results/repose-at-optimum/, so a later session continues where this
# one stopped (a seed whose record exists is not run again).
#   tools/repose_at_optimum.sh [--reading steel0|plate014|steel014|lammps|rolllammps|gapoff|
#                               lammps-plate014|netstick]
#                              [--radius-scale S] [--point optimum|centre]
#                              [--threads N] SEED...
# steel0 (default): no cohesion on soil-steel (the study's JKR is between soil particles);
# plate014: gamma = 0.14 J/m^2 on the soil-plate pair; steel014: on the plate and the funnel;
# lammps: steel0 with the LAMMPS friction load on soil-soil; rolllammps: only the rolling torque
# on the LAMMPS load; gapoff: no friction or rolling resistance in the cohesive gap;
# lammps-plate014: the LAMMPS load and cohesion on the plate; netstick: EDEM's rolling torque
# on the net JKR normal force |F| (rolling_load: net), integrated as dry friction that can hold
# (rolling_stick on every soil pair), with the creep criterion of rest. --radius-scale S: particles S times larger, surface energy x S^2 (the
# Bond-number rule of clod calibrate's scale.cohesion: bond), the same 200 g.
# --point centre: the centre point of the study's response-surface design (Table 6, code 0:
# X2 = 0.4, X3 = 0.20, X5 = 0.4, X7 = 0.20 J/m^2) instead of its optimum; records are named
# READING-centre-seedN.
set -euo pipefail
cd "$(dirname "$0")/.."
reading=steel0 threads=2 seeds=() scale=1 point=optimum
while [ $# -gt 0 ]; do
  case "$1" in
    --reading) reading=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --radius-scale) scale=$2; shift 2 ;;
    --point) point=$2; shift 2 ;;
    *) seeds+=("$1"); shift ;;
  esac
done
[ ${#seeds[@]} -gt 0 ] || seeds=(7 8 9)
extra=()
case "$point" in
  optimum) x7=0.14 ;;
  centre) x7=0.20 ;;
  *) echo "unknown point $point (optimum or centre)"; exit 2 ;;
esac
gamma=$(/usr/bin/python3 -c "print($x7 * $scale ** 2)")
case "$reading" in
  steel0) ;;
  plate014) extra+=(--set interactions.1.surface_energy="$gamma") ;;
  steel014) extra+=(--set interactions.1.surface_energy="$gamma"
                    --set interactions.2.surface_energy="$gamma") ;;
  lammps) extra+=(--set interactions.0.friction_load=lammps) ;;
  rolllammps) extra+=(--set interactions.0.rolling_load=lammps) ;;
  gapoff) extra+=(--set interactions.0.gap_friction=false) ;;
  lammps-plate014) extra+=(--set interactions.0.friction_load=lammps
                           --set interactions.1.surface_energy="$gamma") ;;
  netstick) extra+=(--set interactions.0.rolling_load=net --set interactions.0.rolling_stick=true
                    --set interactions.1.rolling_stick=true --set interactions.2.rolling_stick=true
                    --set simulation.stop.creep_speed=1.0e-4) ;;
  *) echo "unknown reading $reading"; exit 2 ;;
esac
name=$reading
if [ "$point" = centre ]; then
  name=$reading-centre
  extra+=(--set interactions.0.static_friction=0.4 --set interactions.0.rolling_friction=0.20
          --set interactions.1.static_friction=0.4 --set interactions.2.static_friction=0.4
          --set interactions.0.surface_energy="$gamma")
fi
if [ "$scale" != 1 ]; then
  name=$name-r$scale
  extra+=(--set factories.0.radius.nominal="$(/usr/bin/python3 -c "print(1e-3 * $scale)")"
          --set interactions.0.surface_energy="$gamma")
fi
# Every run uses this copy of the binary, so that rebuilding during a long batch changes nothing.
clod=$(mktemp /tmp/clod-repose.XXXXXX)
cp build/clod "$clod"
chmod +x "$clod"
trap 'rm -f "$clod"' EXIT
records=docs/results/repose-at-optimum
mkdir -p "$records" runs/repose-at-optimum
for seed in "${seeds[@]}"; do
  record=$records/$name-seed$seed.json
  if [ -f "$record" ]; then echo "seed $seed ($reading): recorded in $record"; continue; fi
  out=runs/repose-at-optimum/$name-seed$seed
  rm -rf "$out"
  start=$(date +%s)
  "$clod" run scenes/funnel_repose.yaml --out "$out" --threads "$threads" \
    --set simulation.seed="$seed" --set output.vtk=false --set output.interval=0.5 "${extra[@]}" \
    > "$out.log" 2>&1 || { echo "seed $seed: run failed, see $out.log"; tail -3 "$out.log"; continue; }
  wall=$(( $(date +%s) - start ))
  # A direction the protractor refuses (a profile that is no flank) is measured again with the
  # four directions turned by 45 degrees; the record keeps why (directions4.note).
  if ! "$clod" repose "$out" --json > "$out/repose4.json" 2> "$out/repose4.err"; then
    "$clod" repose "$out" --json --first-azimuth 45 > "$out/repose4.json" ||
      { echo "seed $seed: no pile the protractor accepts, see $out/repose4.err"; continue; }
  fi
  # 36 directions find more odd profiles than 4; one that the protractor refuses is recorded as
  # that direction's error, and the pile keeps its 4-direction record.
  "$clod" repose "$out" --json --directions 36 > "$out/repose36.json" 2> "$out/repose36.err" ||
    /usr/bin/python3 -c "import json,sys; json.dump({'error': open(sys.argv[1]).read().strip()}, open(sys.argv[2], 'w'))" \
      "$out/repose36.err" "$out/repose36.json"
  "$clod" repose "$out" --plot "$out/repose.png" > /dev/null  # large: stays in runs/
  /usr/bin/python3 - "$out" "$record" "$seed" "$name" "$wall" "$threads" "$scale" <<'PY'
import json, sys
out, record, seed, reading, wall, threads, scale = sys.argv[1:]
run = json.load(open(f"{out}/run.json"))
r4 = json.load(open(f"{out}/repose4.json"))
r36 = json.load(open(f"{out}/repose36.json"))
import os
keep = lambda r: {k: r[k] for k in r if k in ("mean_angle", "angles", "spread", "min_angle", "max_angle", "azimuths", "pile_height", "pile_radius", "particles_used", "particles_ignored", "error")}
json.dump({
    "seed": int(seed), "reading": reading, "radius_scale": float(scale), "threads": int(threads),
    "wall_seconds": int(wall), "overrides": run.get("overrides"),
    "git_revision": run.get("git_revision"), "scene_digest": run.get("scene_digest"),
    "stop_reason": run.get("stop_reason"), "end_time": run["final"]["time"],
    "steps": run["final"]["steps"], "particles": run["final"]["particle_count"],
    "neighbor_builds": run["final"]["neighbor_builds"], "phase_seconds": run.get("phase_seconds"),
    "clog": run.get("clog"), "directions36": keep(r36),
    "directions4": dict(keep(r4), **({"first_azimuth": 45.0, "note": "at 0, 90, 180, 270 deg: " +
                                      open(f"{out}/repose4.err").read().strip()}
                                     if os.path.getsize(f"{out}/repose4.err") else {})),
}, open(record, "w"), indent=1)
in36 = f"{r36['mean_angle']:.2f} in 36" if "mean_angle" in r36 else "36 directions refused"
print(f"seed {seed} ({reading}): {r4['mean_angle']:.2f} deg in 4 directions, {in36}, {wall} s")
PY
done
