# Three-layer soil bed of the reference study, Section 2.9: lower, middle and upper soil
# (tags 0, 1, 2) generated one after the other in the soil bin and settled under gravity; the
# run stops when the bed is at rest. Its particles.csv is the bed file later runs start from
# (particles: [{csv: runs/bed/particles.csv}]).
# The study's bin is 600 x 150 x 50 mm (about 460,000 particles); this scene is a 100 x 40 mm
# strip of it, 50 mm deep (about 28,000 particles). For the full bin set the box walls and the
# three factory regions to 0.6 x 0.15 and multiply the counts by 22.5.
simulation:
  time_step: auto
  end_time: 3.0
  gravity: [0, 0, -9.81]
  seed: 11
  stop: {kinetic_energy_per_particle: 1.0e-9, after: 1.2, check_interval: 0.05}
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}
  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.30}
interactions:
  - {materials: [soil, soil], restitution: 0.4, static_friction: 0.49, rolling_friction: 0.26, surface_energy: 0.14}
  # Soil-steel has no cohesion: the study's JKR (X7) is the soil-soil surface energy (Section 2.6,
  # "between soil particles"). The other reading is surface_energy: 0.14 here too.
  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.46, rolling_friction: 0.15, surface_energy: 0.0}
walls:
  - {type: box, min: [0, 0, 0], max: [0.10, 0.04, 0.12], material: steel}
factories:
  # Each layer settles to about 16.7 mm; a loose random fill is about half as dense, so each
  # region is about twice that tall and starts above the layer below once it has settled.
  - {name: lower, tag: 0, region: {box: {min: [0, 0, 0], max: [0.10, 0.04, 0.040]}},
     material: soil, count: 9300, radius: {distribution: volume_factor, nominal: 1.0e-3, min: 0.8, max: 1.2}}
  - {name: middle, tag: 1, start_time: 0.4, region: {box: {min: [0, 0, 0.018], max: [0.10, 0.04, 0.058]}},
     material: soil, count: 9300, radius: {distribution: volume_factor, nominal: 1.0e-3, min: 0.8, max: 1.2}}
  - {name: upper, tag: 2, start_time: 0.8, region: {box: {min: [0, 0, 0.035], max: [0.10, 0.04, 0.075]}},
     material: soil, count: 9300, radius: {distribution: volume_factor, nominal: 1.0e-3, min: 0.8, max: 1.2}}
output:
  interval: 0.2
  particles_csv: true
  vtk: true
