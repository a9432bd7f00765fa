# Every key that names a file (they resolve in the fuzz target's scene folder), a table motion
# from a CSV and a mechanism; output with a section.
simulation: {time_step: 1.0e-5, end_time: 0.01, seed: 5}
domain: {periodic: [true, false, false], min: [-0.02, -0.02, -0.02], max: [0.02, 0.02, 0.02]}
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.3}
  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.3}
interactions:
  - {materials: [soil, soil], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.2, rolling_model: epsd, cohesion: jkr, surface_energy: 0.1}
  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.5}
meshes:
  - {name: flap, shape: {kind: plate, length: 0.02, width: 0.02, thickness: 0.002}, material: steel}
  - {name: tool, stl: tool.stl, scale: 0.001, material: steel, check: none, motion: {type: table, csv: motion.csv}}
particles:
  - {csv: bed.csv}
  - {position: [0.002, 0.0, 0.00099], radius: 1.0e-3, material: soil}
  - box: {min: [0.001, -0.008, 0.0025], max: [0.009, 0.008, 0.008]}
    count: 40
    material: soil
    radius: {distribution: uniform, min: 0.8e-3, max: 1.0e-3}
    velocity: [0, 0, -1]
mechanism:
  mjcf: mechanism.xml
  coupling_interval: 5.0e-5
  bodies: {flap: flap}
  drives: [{joint: travel, rate: 0.1}]
output: {interval: 0.0025, particles_csv: true, section: {min: [0, 0, 0], max: [0.01, 0.01, 0.01], interval: 0.005}}
