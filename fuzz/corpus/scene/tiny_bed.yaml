# A tiny three-layer bed for the end-to-end test of clod holeform: 100 x 50 mm, about 25 mm
# deep, 2.5 mm particles (about 1,300). Same soil as scenes/holeform/bed_scaled.yaml.
simulation:
  time_step: auto
  end_time: 1.5
  gravity: [0, 0, -9.81]
  seed: 5
  stop: {kinetic_energy_per_particle: 1.0e-8, after: 0.5, check_interval: 0.05}
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}
  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.30}
interactions:
  - {materials: [soil, soil], restitution: 0.4, static_friction: 0.49, rolling_friction: 0.26, surface_energy: 0.14}
  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.46, rolling_friction: 0.15, surface_energy: 0.14}
walls:
  - {type: box, min: [0, 0, 0], max: [0.10, 0.05, 0.08], material: steel}
factories:
  - {name: lower, tag: 0, region: {box: {min: [0, 0, 0], max: [0.10, 0.05, 0.03]}},
     material: soil, count: 430, radius: {distribution: volume_factor, nominal: 2.5e-3, min: 0.8, max: 1.2}}
  - {name: middle, tag: 1, start_time: 0.15, region: {box: {min: [0, 0, 0.012], max: [0.10, 0.05, 0.042]}},
     material: soil, count: 430, radius: {distribution: volume_factor, nominal: 2.5e-3, min: 0.8, max: 1.2}}
  - {name: upper, tag: 2, start_time: 0.3, region: {box: {min: [0, 0, 0.022], max: [0.10, 0.05, 0.052]}},
     material: soil, count: 430, radius: {distribution: volume_factor, nominal: 2.5e-3, min: 0.8, max: 1.2}}
output:
  interval: 0.5
  particles_csv: true
