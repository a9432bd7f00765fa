# Case `settle`, phase 1 (untimed): settle the loose 10,000-sphere lattice of
# ../shared/peers/common/gen_lattice.py under gravity for 0.8 s, as the peers'
# in.settle.liggghts / in.settle.lammps do. Same particles, materials, floor and box.
# bench/run_settle.sh runs it with
#   --set particles.0.csv=<bench/work/settle/init_10000.csv> --set domain.max=[...]
# (the CSV comes from bench/tools/lammps_data_to_clod_csv.py init_10000.data).
simulation:
  time_step: 1.0e-5          # as the peers (6.5 % of the Rayleigh time at R = 0.9 mm)
  end_time: 0.8              # 80,000 steps
  gravity: [0, 0, -9.81]
  seed: 1
  skin: 2.0e-4               # neighbour skin 0.2 mm, as the peers
domain:                      # the data file's box: 120 x 30 mm periodic in x, y
  min: [0, 0, 0]
  max: [0.12, 0.03, 0.0557]
  periodic: [true, true, false]
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}   # E = 2.72e6 Pa
interactions:
  - {materials: [soil, soil], restitution: 0.4, static_friction: 0.4, rolling_friction: 0.2,
     surface_energy: 0.14, rolling_model: edem, cohesion: jkr}
walls:                       # the floor, of the same soil material (peers: atom type 2 = soil)
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: soil}
particles:
  - {csv: ../work/settle/init_10000.csv}   # relative to this file; the last time in the file is used
output:
  interval: 0.1              # frames at 0, 0.1, ..., 0.8 s; the tile stage uses the last one
  particles_csv: true
  vtk: false
