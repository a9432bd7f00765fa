# A hole-forming punch (the study's bionic punch, Eq. 8) pushed into a settled three-layer bed
# and drawn forward and out along a prescribed path: the force on it goes to forces.csv, the
# particles and the punch to the VTK series.
#   build/clod run scenes/soil_bin_bed.yaml --out runs/bed
#   build/clod run scenes/punch_through_bin.yaml --out runs/punch
# (the bed path is relative to this file: ../runs/bed/particles.csv). Swap the shape kind for
# punch-square or punch-cone to compare.
simulation:
  time_step: auto
  end_time: 0.5
  gravity: [0, 0, -9.81]
  seed: 12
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
meshes:
  - name: punch
    shape: {kind: punch-bionic}      # root at z = 0, tip at z = -74 mm, 36.3 mm along x, 30 mm along y
    translate: [0.035, 0.02, 0.125]  # tip 1 mm above the bed surface (about 50 mm)
    reference_point: [0.035, 0.02, 0.125]
    material: steel
    motion:
      type: table                    # t, x, y, z of the body origin (the root centre)
      rows: [[0.0, 0, 0, 0], [0.2, 0, 0, -0.030], [0.35, 0.015, 0, -0.030], [0.5, 0.015, 0, 0.0]]
particles:
  - {csv: bed.csv}
output:
  interval: 0.01
  particles_csv: false
  vtk: true
