# Three-layer soil bed of the study's hole-forming test at full size (Section 2.9): the
# 600 x 150 x 50 mm bin, about 460,000 particles. The particles have a 1.1 mm nominal radius
# (volume factor 0.8-1.2), so that the study's particle count fills the study's bin. Layers:
# lower (tag 0), middle (tag 1), upper (tag 2), generated one after the other; the run stops
# when the bed is at rest. Soil parameters as in bed_scaled.yaml (the study's calibration).
# Needs a machine with more cores and about 2 GB of memory; the scaled bed is bed_scaled.yaml.
simulation:
  time_step: auto
  end_time: 3.0
  gravity: [0, 0, -9.81]
  seed: 21
  stop: {kinetic_energy_per_particle: 2.0e-9, after: 1.0, check_interval: 0.05}
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}
  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.30}
interactions:
  # The study's 0.14 J/m^2 as it is: these particles are 1.1 times the study's 1 mm, so their
  # pull-off force per weight is 0.83 of its (the Bond-number rule would give 0.17 J/m^2; the
  # scaled bed, 1.5 times larger, applies it).
  - {materials: [soil, soil], restitution: 0.4, static_friction: 0.49, rolling_friction: 0.26, surface_energy: 0.14}
  # Soil-steel has no cohesion: the study's JKR (X7) is the soil-soil surface energy (Section 2.6,
  # "between soil particles"). The other reading is surface_energy: 0.14 here too.
  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.46, rolling_friction: 0.15, surface_energy: 0.0}
walls:
  - {type: box, min: [0, 0, 0], max: [0.60, 0.15, 0.12], material: steel}
factories:
  - {name: lower, tag: 0, region: {box: {min: [0, 0, 0], max: [0.60, 0.15, 0.040]}},
     material: soil, count: 153000, radius: {distribution: volume_factor, nominal: 1.1e-3, min: 0.8, max: 1.2}}
  - {name: middle, tag: 1, start_time: 0.3, region: {box: {min: [0, 0, 0.018], max: [0.60, 0.15, 0.058]}},
     material: soil, count: 153000, radius: {distribution: volume_factor, nominal: 1.1e-3, min: 0.8, max: 1.2}}
  - {name: upper, tag: 2, start_time: 0.6, region: {box: {min: [0, 0, 0.035], max: [0.60, 0.15, 0.075]}},
     material: soil, count: 153000, radius: {distribution: volume_factor, nominal: 1.1e-3, min: 0.8, max: 1.2}}
output:
  interval: 0.25
  particles_csv: true
  vtk: false
  # A bed of this size takes hours on 2 cores: clod holeform resumes an interrupted build from
  # the latest checkpoint (about 0.2 GB, replaced at each interval).
  checkpoint_interval: 0.25
