# The scaled bed (bed_scaled.yaml) at 1.25 mm nominal radius instead of 1.5 mm, for the
# resolution series of docs/results/holeform-resolution.md: the same 240 x 80 mm strip, three
# layers and soil, the particle counts scaled by (1.5 / R)^3 so that each layer keeps its depth,
# and the surface energy by the Bond-number rule below. Run with
#   build/clod holeform scenes/holeform/scaled.yaml --set bed=bed_scaled_r125.yaml --out DIR
# Everything else is bed_scaled.yaml's; its comments follow.
# Three-layer soil bed for the hole-forming comparison, scaled for a 2-core machine: a
# 240 x 80 mm strip of the study's 600 x 150 mm bin, 50 mm deep, with particles of 1.5 mm
# nominal radius (volume factor 0.8-1.2) instead of 1.1 mm: about 34,000 particles instead of
# 460,000. Layers: lower (tag 0), middle (tag 1), upper (tag 2), generated one after the other
# and settled under gravity; the run stops when the bed is at rest. Soil parameters: the
# study's calibration (soil-soil static friction 0.49, rolling 0.26; soil-steel 0.46; JKR
# 0.14 J/m^2 at 1 mm, scaled to these particles below; G = 1 MPa, Poisson 0.36) and the mid levels of Table 3 for the rest.
# Full scale: bed_study.yaml.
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
  # Surface energy scaled with the particle size so that the pull-off force keeps its ratio to a
  # particle's weight (JKR pull-off 1.5 pi gamma R* against rho g R^3: gamma x (R / R_study)^2,
  # the Bond-number rule of clod calibrate's scale.cohesion: bond): 0.14 x (1.25 / 1.0)^2. With
  # the study's 0.14 J/m^2 unscaled these 1.25 mm particles would have 0.64 of its cohesion per
  # weight. The other reading, the study's value unscaled: surface_energy: 0.14 in this entry.
  - {materials: [soil, soil], restitution: 0.4, static_friction: 0.49, rolling_friction: 0.26, surface_energy: 0.21875}
  # Soil-steel has no cohesion: the study's JKR (X7) is the soil-soil surface energy (Section 2.6,
  # "between soil particles"). The other reading is surface_energy: 0.14 here too.
  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.46, rolling_friction: 0.15, surface_energy: 0.0}
walls:
  - {type: box, min: [0, 0, 0], max: [0.24, 0.08, 0.12], material: steel}
factories:
  # Each layer settles to about 16.7 mm; a loose random fill is about half as dense, so each
  # region is about twice that tall and starts above the layer below once it has settled.
  - {name: lower, tag: 0, region: {box: {min: [0, 0, 0], max: [0.24, 0.08, 0.040]}},
     material: soil, count: 19526, radius: {distribution: volume_factor, nominal: 1.25e-3, min: 0.8, max: 1.2}}
  - {name: middle, tag: 1, start_time: 0.3, region: {box: {min: [0, 0, 0.018], max: [0.24, 0.08, 0.058]}},
     material: soil, count: 19526, radius: {distribution: volume_factor, nominal: 1.25e-3, min: 0.8, max: 1.2}}
  - {name: upper, tag: 2, start_time: 0.6, region: {box: {min: [0, 0, 0.035], max: [0.24, 0.08, 0.075]}},
     material: soil, count: 19526, radius: {distribution: volume_factor, nominal: 1.25e-3, min: 0.8, max: 1.2}}
output:
  interval: 0.25
  particles_csv: true
  vtk: false
