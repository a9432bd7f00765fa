# The study's calibration (scenes/calibration/study.yaml, every factor and level the same) with
# the one reading of the rolling torque under which the study's funnel both drains and comes to
# rest at its optimum (`netstick`, docs/results/repose-at-optimum.md): EDEM's constant rolling
# torque on the net JKR normal force |F| (rolling_load: net) between soil particles, integrated
# as dry friction that can hold (rolling_stick on every soil pair), with the creep criterion of
# rest (median particle below 0.1 mm/s).
#   clod calibrate scenes/calibration/study-netstick.yaml --out runs/calibration-netstick
# Why: with EDEM's torque applied explicitly (study.yaml) the piles never come to rest and eight
# of twelve screening points leave no pile; with the torque held on EDEM's repulsive load
# (study-stick.yaml) the high-cohesion corners clog. This calibration asks which parameters give
# the study's 39.37 deg in Clod under a reading where the funnel test is defined, and runs the
# study's whole plan (screening, CCD, reduced quadratic, optimum, confirmation) on real points.
scene: ../funnel_repose.yaml
set:                                # every run: no VTK, only the first and last state; netstick
  - output.vtk=false
  - output.interval=0
  - output.forces_csv=false
  - interactions.0.rolling_load=net
  - interactions.0.rolling_stick=true
  - interactions.1.rolling_stick=true
  - interactions.2.rolling_stick=true
  - simulation.stop.creep_speed=1.0e-4
factors:                            # Table 3; the interactions are [soil, soil] and [soil, steel]
  - name: X1
    description: Soil-to-soil collision restitution coefficient
    keys: [interactions.0.restitution]
    low: 0.2
    high: 0.6
  - name: X2
    description: Soil-to-soil static friction coefficient
    keys: [interactions.0.static_friction]
    low: 0.2
    high: 0.6
  - name: X3
    description: Soil-to-soil dynamic (rolling) friction coefficient
    keys: [interactions.0.rolling_friction]
    low: 0.05
    high: 0.35
  - name: X4
    description: Soil-to-steel collision restitution coefficient
    keys: [interactions.1.restitution, interactions.2.restitution]   # plate and funnel
    low: 0.3
    high: 0.7
  - name: X5
    description: Soil-to-steel static friction coefficient
    keys: [interactions.1.static_friction, interactions.2.static_friction]   # plate and funnel
    low: 0.2
    high: 0.6
  - name: X6
    description: Soil-to-steel dynamic (rolling) friction coefficient
    keys: [interactions.1.rolling_friction, interactions.2.rolling_friction]   # plate and funnel
    low: 0.05
    high: 0.25
  - name: X7                        # the soil-soil surface energy (soil-steel has none, Section 2.6;
                                    # add interactions.1.surface_energy for the other reading)
    description: JKR surface energy (J/m^2)
    keys: [interactions.0.surface_energy]
    low: 0.05                       # Table 3 gives 0.25 as its centre, Table 6 uses 0.20, the
    high: 0.35                      # mid level, which the non-significant case uses too
screening: {design: plackett-burman, runs: 12, alpha: 0.05}
# The study's selection (Table 5: X2, X3, X5, X7). Under this reading the screening leaves five of
# its twelve corners without a measurable pile (docs/results/calibration-netstick.md), too few to
# analyse, so the response surface takes the study's four factors; the screening is still run
# and reported.
selection: {factors: [X2, X3, X5, X7]}
response_surface: {design: ccd, alpha: 2, centre_points: 6, reduce: true, reduce_alpha: 0.05}
target: {angle: 39.37, tolerance: 0.01, solutions: 5}
# 36 directions, not the study's four: at the optimum the 4-direction mean of one pile scatters by
# 2.1 deg between seeds, the 36-direction mean by 0.5 deg (docs/results/repose-at-optimum.md), and
# X3's coded effect is 0.84 deg (Eq. 9). Set 4 to measure as the study's inclinometer did.
measure: {directions: 36}
