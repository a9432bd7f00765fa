#!/bin/bash
# The X3 scan of docs/results/calibration-netstick.md: one funnel run at the netstick
# confirmation's settings with soil-soil rolling friction X3 = $1
# (seed $2, default the confirmation's 2008), then its angle over 36 directions:
#   tools/netstick_x3_scan.sh 0.130
# The published angles came from a -DCLOD_NATIVE=ON build: CLOD=build-native/clod gives the same
# binary's arithmetic; build/clod (the default) may differ in the last bits, and so in the pile.
x3=$1; seed=${2:-2008}
mkdir -p runs/x3scan
out=runs/x3scan/X3-$x3-s$seed
${CLOD:-build/clod} run scenes/funnel_repose.yaml --out $out --overwrite --threads 1 \
  --set output.vtk=false --set output.interval=0 --set output.forces_csv=false \
  --set interactions.0.rolling_load=net --set interactions.0.rolling_stick=true \
  --set interactions.1.rolling_stick=true --set interactions.2.rolling_stick=true \
  --set simulation.stop.creep_speed=1.0e-4 --set interactions.0.restitution=0.4 \
  --set interactions.0.static_friction=0.40000000027022076 --set interactions.0.rolling_friction=$x3 \
  --set interactions.1.restitution=0.5 --set interactions.2.restitution=0.5 \
  --set interactions.1.static_friction=0.3675949978759603 --set interactions.2.static_friction=0.3675949978759603 \
  --set interactions.1.rolling_friction=0.15 --set interactions.2.rolling_friction=0.15 \
  --set interactions.0.surface_energy=0.1937845523594244 --set simulation.seed=$seed > $out.log 2>&1
${CLOD:-build/clod} repose $out --directions 36 --json > $out.json 2>> $out.log
echo "X3=$x3 seed=$seed: $(/usr/bin/python3 -c "import json;d=json.load(open('$out.json'));print(round(d['mean_angle'],2), round(d['spread'],2))" 2>/dev/null || tail -1 $out.log)"
