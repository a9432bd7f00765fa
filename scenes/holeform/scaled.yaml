# The study's hole-forming comparison (Sections 2.8, 2.9, 3.2), scaled for a 2-core machine:
# square, cone and bionic punches, each on the same seeder wheel with a spring-loaded jaw
# (MuJoCo), over the same three-layer bed (bed_scaled.yaml, ~34,000 particles).
#   build/clod holeform scenes/holeform/scaled.yaml --out runs/holeform
# Full scale: study.yaml. Every seeder value below is a default (docs/holeform.md says where
# each comes from); --set seeder.forward_speed=1.0 and the like change one.
bed: bed_scaled.yaml
# Two beds (seeds 21 and 22), each passed by every device: every metric as mean ± sd, and each of
# the study's orderings counted bed by bed (--replicates N changes it).
replicates: 2
# The study's three devices in their default readings (docs/shapes.md has each with its
# picture). Another reading is an entry with a name, such as
#   {name: bionic-stretched, kind: bionic, mapping: stretched}
#   {name: cone-tipped, kind: cone, tip_width: 0, tip_length: 0.030}
# and a punch of your own {name: mine, stl: mine.stl, scale: 0.001} (docs/holeform.md).
devices: [square, cone, bionic]
# The bed scene's bin can be resized here instead of in the scene, e.g. the study's 150 mm
# width: bin: {width: 0.15} (docs/holeform.md; a changed bin builds a new bed).
seeder:
  tip_radius: 0.30         # m, axle to punch tip
  insertion_depth: 0.040   # m, tip below the surface at the lowest point
  forward_speed: 0.8       # m/s; with the radius, puts the study's events at 0.44 s and 0.6 s
  slip: 0.0
  bottom_time: 0.44        # s, the tip's lowest point (the study's jaw-opening picture)
  inclination_deg: 86      # the study's punch inclination
  punches: 1
  coupling_interval: 1.0e-4
  jaw: {length: 0.045, thickness: 0.002, heel: 0.012, stiffness: 0.02, pretension: 0.007,
        damping: 5.0e-4, opening_limit_deg: 20}
analysis:
  displacement_threshold: 0.003   # m (one mean diameter of the scaled bed)
  jaw_open_angle_deg: 1.0
output:
  forces_interval: 0.002
  section_interval: 0.01
  section_half_width: 0.005
