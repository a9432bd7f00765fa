# Case `settle`, phase 2 (timed): the settled 10k bed of settle.yaml, tiled laterally
# (bench/tools/tile_clod_csv.py) to N = 10k, 50k, 200k, run for NWARM + NBENCH steps.
# bench/run_settle.sh runs it with
#   --threads T --warmup-steps NWARM
#   --set simulation.end_time=(NWARM+NBENCH)*1e-5
#   --set particles.0.csv=<bench/work/settle/settled_clod_N.csv>
#   --set domain.max=[rx*0.12, ry*0.03, 0.0557]
# and reads DIR/run.json (timing excludes the warm-up steps, in which the contact
# history is rebuilt, as the peers' untimed 1,000 steps).
simulation:
  time_step: 1.0e-5
  end_time: 0.03             # 1,000 warm-up + 2,000 timed steps
  gravity: [0, 0, -9.81]
  seed: 1
  skin: 2.0e-4
domain:
  min: [0, 0, 0]
  max: [0.12, 0.03, 0.0557]  # N = 10k; the script sets it for the tiled beds
  periodic: [true, true, false]
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}
interactions:
  - {materials: [soil, soil], restitution: 0.4, static_friction: 0.4, rolling_friction: 0.2,
     surface_energy: 0.14, rolling_model: edem, cohesion: jkr}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: soil}
particles:
  - {csv: ../work/settle/settled_clod_10000.csv}
output:
  interval: 0.03             # no frames during the timed steps
  particles_csv: false
  vtk: false
