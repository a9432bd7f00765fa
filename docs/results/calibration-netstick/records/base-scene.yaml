# Angle-of-repose (funnel) test of the reference study, Section 2.7: a funnel of 14.0 cm top
# diameter, 2.6 cm outlet and 12.5 cm height, its outlet 15 cm above a steel plate; 200 g of
# soil particles (1 mm nominal radius, volume factor 0.8-1.2) generated in a plane at the top of
# the funnel fall through it and pile up on the plate. The run stops once the pile has settled.
# Soil parameters: the study's calibrated optimum (X2 = 0.49, X3 = 0.26, X5 = 0.46,
# X7 = 0.14 J/m^2) and the mid levels of Table 3 for the rest.
# Full scale is 200 g (about 18,000 particles); --set factories.0.mass=0.02 runs a tenth.
simulation:
  time_step: auto
  end_time: 6.0
  gravity: [0, 0, -9.81]
  seed: 7
  stop:
    kinetic_energy_per_particle: 2.0e-9
    after: 1.0
    check_interval: 0.05
    # Cohesive soil can arch over the outlet: the run then ends as "clogged" (run.json says how
    # much is left) instead of running on to end_time. The region is a column on the funnel's
    # axis, 14 mm wide, from the outlet to the top, so that the particles stuck to the walls
    # (a tenth of the mass of a small pour) do not count; a clog fills it (about 50 g). Less
    # than 10 % of the mass in it (a few grams hanging at the outlet) is not a clog.
    clog: {box: {min: [-0.007, -0.007, 0.15], max: [0.007, 0.007, 0.275]}, window: 0.3, residue: 0.1}
domain:
  min: [-0.25, -0.25, -0.01]
  max: [0.25, 0.25, 0.30]
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}
  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.30}    # the plate
  funnel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.30}   # the funnel, also steel
interactions:
  - {materials: [soil, soil], restitution: 0.4, static_friction: 0.49, rolling_friction: 0.26, surface_energy: 0.14}
  # Soil-steel has no cohesion: the study's JKR (X7) is the soil-soil surface energy (Section 2.6,
  # "between soil particles"). The other readings: surface_energy 0.14 on the plate (entry 1), on
  # the funnel (entry 2), or both. The plate and the funnel are separate entries with the same
  # values (the study's "soil-to-steel plate" X4-X6) so that each can be set alone.
  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.46, rolling_friction: 0.15, surface_energy: 0.0}
  - {materials: [soil, funnel], restitution: 0.5, static_friction: 0.46, rolling_friction: 0.15, surface_energy: 0.0}
  - {materials: [steel, funnel], restitution: 0.5, static_friction: 0.3}   # never in contact
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}   # the plate
meshes:
  - name: funnel
    shape: {kind: funnel, top_diameter: 0.140, bottom_diameter: 0.026, height: 0.125}
    translate: [0, 0, 0.15]          # outlet 15 cm above the plate
    material: funnel
factories:
  - name: pour
    region: {disc: {centre: [0, 0, 0.265], radius: 0.055}}   # a plane inside the funnel's mouth
    material: soil
    radius: {distribution: volume_factor, nominal: 1.0e-3, min: 0.8, max: 1.2}
    mass: 0.2
    rate: 0.4                        # kg/s: the 200 g go in within half a second
    velocity: [0, 0, -0.2]
output:
  interval: 0.1
  particles_csv: true
  vtk: true
