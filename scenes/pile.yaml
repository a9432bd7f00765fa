# Default scene of the README's first command: cohesive soil (the reference study's calibrated
# parameters, Section 3.1) poured from a box region onto a steel plate, settling into a pile
# inside a 60 x 60 mm bin. About 6,000 particles of 1 mm nominal radius (EDEM volume factor
# 0.8-1.2); 0.6 s of simulated time; well under 3 minutes on 2 cores.
simulation:
  time_step: auto          # 20 % of the Rayleigh time of the smallest particle
  end_time: 0.6
  gravity: [0, 0, -9.81]
  seed: 42
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}
  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.30}
interactions:
  - {materials: [soil, soil], restitution: 0.4, static_friction: 0.49, rolling_friction: 0.26, surface_energy: 0.14}
  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.46, rolling_friction: 0.15, surface_energy: 0.14}
walls:
  - {type: box, min: [-0.03, -0.03, 0.0], max: [0.03, 0.03, 0.2], material: steel}
particles:
  - box: {min: [-0.015, -0.015, 0.01], max: [0.015, 0.015, 0.16]}
    count: 6000
    material: soil
    radius: {distribution: volume_factor, nominal: 1.0e-3, min: 0.8, max: 1.2}
output:
  interval: 0.05
  particles_csv: true
  vtk: true
