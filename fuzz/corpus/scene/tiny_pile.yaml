# A tiny pile for the calibration tests: 400 soil particles of 1.5 mm radius poured from a
# narrow disc onto a steel plate form a small cone (about a second of wall time on one core).
# Friction and cohesion change its angle.
simulation:
  time_step: auto
  end_time: 1.0
  seed: 3
  stop: {kinetic_energy_per_particle: 2.0e-9, after: 0.3, check_interval: 0.02}
domain: {min: [-0.06, -0.06, -0.01], max: [0.06, 0.06, 0.1]}
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}
  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.30}
interactions:
  - {materials: [soil, soil], restitution: 0.4, static_friction: 0.6, rolling_friction: 0.4, surface_energy: 0.02}
  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.6, rolling_friction: 0.4, surface_energy: 0.02}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
factories:
  - name: pour
    region: {disc: {centre: [0, 0, 0.04], radius: 0.004}}
    material: soil
    radius: 1.5e-3
    count: 400
    rate: 2000
    velocity: [0, 0, -0.3]
output: {interval: 0, particles_csv: true, vtk: false, forces_csv: false}
