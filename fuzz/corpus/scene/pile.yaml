# Default scene of the README's first command: cohesive soil (the reference study's calibrated
# parameters, Section 3.1) poured from a 16 mm disc onto a steel plate, where it forms a pile.
# About 3,700 particles of 1 mm nominal radius (EDEM volume factor 0.8-1.2), 40 g poured in
# 0.4 s from 9 cm; the run stops once the pile has settled (about 1.3 s of simulated time,
# under a minute on 2 cores). Measure it with: build/clod repose runs/pile (about 47 deg:
# a small cohesive pile poured from a narrow stream, not the study's funnel test, which is
# scenes/funnel_repose.yaml).
simulation:
  time_step: auto          # 20 % of the Rayleigh time of the smallest particle
  end_time: 1.5
  gravity: [0, 0, -9.81]
  seed: 42
  stop: {kinetic_energy_per_particle: 1.0e-9, after: 0.6, check_interval: 0.05}
domain:                    # particles rolling off the plate are counted as lost
  min: [-0.1, -0.1, -0.01]
  max: [0.1, 0.1, 0.2]
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}
  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.30}
interactions:
  - {materials: [soil, soil], restitution: 0.4, static_friction: 0.49, rolling_friction: 0.26, surface_energy: 0.14}
  # Soil-steel has no cohesion: the study's JKR (X7) is the soil-soil surface energy (Section 2.6,
  # "between soil particles"). The other reading is surface_energy: 0.14 here too.
  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.46, rolling_friction: 0.15, surface_energy: 0.0}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
factories:
  - name: pour
    region: {disc: {centre: [0, 0, 0.09], radius: 0.008}}
    material: soil
    radius: {distribution: volume_factor, nominal: 1.0e-3, min: 0.8, max: 1.2}
    mass: 0.04
    rate: 0.1
    velocity: [0, 0, -0.3]
output:
  interval: 0.1
  particles_csv: true
  vtk: true
