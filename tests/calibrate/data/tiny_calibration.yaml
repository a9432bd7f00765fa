# A calibration small enough for a test: three factors of tests/calibrate/data/tiny_pile.yaml
# (400 particles) screened in 8 runs (4 dummy columns), a face-centred central composite design
# over the two chosen, one confirmation: 18 runs of about a second each.
scene: tiny_pile.yaml
# The seed with which the tiny piles, rough as they are, let the calibration complete both in a
# portable build and with -march=native (whose rounding differs: FMA). A change that moves any
# run's rounding (the particles' own shares of the skin rebuild at other steps, and sort at
# other steps) can make a point fail twice; then another seed is chosen: 3 since those shares,
# 5 before. Of seeds 1, 2, 3 and 5, two completed before the change and one after.
set: [simulation.seed=3]
factors:
  - name: X1
    description: Soil-to-soil static friction coefficient
    keys: [interactions.0.static_friction]
    low: 0.3
    high: 0.7
  - name: X2
    description: Rolling friction coefficient (soil-soil and soil-steel)
    keys: [interactions.0.rolling_friction, interactions.1.rolling_friction]
    low: 0.1
    high: 0.5
  - name: X3
    description: Soil-to-soil restitution coefficient
    key: interactions.0.restitution
    low: 0.3
    high: 0.5
screening: {design: plackett-burman, runs: 8, alpha: 0.05}
selection: {min_factors: 2, max_factors: 2}
response_surface: {design: ccd, alpha: face, centre_points: 2}
target: {angle: 35.0}
measure: {directions: 4, bin_width: 1.5e-3}
