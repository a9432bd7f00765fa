# scenes/calibration/study.yaml scaled down for a machine with 2 cores (docs/calibration.md,
# "Scale" and "Demo on 2 cores"): the study's 200 g, but of particles twice as large (2 mm
# nominal radius): about 2,300 particles per run instead of 18,000, and a time step twice as
# long; poured at 0.2 kg/s, stopped at 3 s; profile bins of 2.5 mm (0.6 particle diameter).
# The four factors the study found significant (X2, X3, X5, X7; X1, X4, X6 at their mid levels),
# each over half the study's range (the +-1 levels of its Table 6), in a 12-run Plackett-Burman
# screening (7 dummy columns), then a central composite design with +-2 axial points and three
# centre points over at most three of them (17 runs), and the confirmation.
#   clod calibrate scenes/calibration/demo.yaml --out runs/calibration-demo
# Why this scale: with the study's 1 mm particles the funnel clogs at the mid levels of Table 3
# (X7 = 0.2 J/m^2: 50 g and 200 g poured at 0.4 kg/s, and 50 g at 0.1 kg/s, each held back more
# than half of the soil), and smaller pours (20-100 g) pile up flat-topped under the 26 mm outlet,
# which clod repose cannot measure. 200 g of 2 mm particles (cohesion a quarter as strong against
# their weight) flow through the funnel at the mid levels (10 of 2,291 particles stay on its
# walls) and give a measurable pile (46.3 deg). Why four factors over half ranges: with all seven
# over the full (and also half) ranges, 5 of 12 screening piles were rounded domes or joined to a
# trickling funnel and could not be measured, too many for seven main effects. The calibrated
# values are those of this scaled test, not the study's.
scene: ../funnel_repose.yaml
scale: {mass: 1.0, radius: 2.0}
set:
  - output.vtk=false
  - output.interval=0
  - output.forces_csv=false
  - factories.0.rate=0.2              # kg/s: 0.4 kg/s arches over the outlet more often
  - simulation.end_time=3.0           # a funnel that only trickles does not run for 6 s
  - interactions.0.restitution=0.4    # X1, X4, X6 at the mid levels of Table 3
  - interactions.2.restitution=0.5
  - interactions.1.restitution=0.5
  - interactions.2.rolling_friction=0.15
  - interactions.1.rolling_friction=0.15
factors:                              # the four the study found significant (Table 5)
  - name: X2
    description: Soil-to-soil static friction coefficient
    keys: [interactions.0.static_friction]
    low: 0.3
    high: 0.5
  - name: X3
    description: Soil-to-soil dynamic (rolling) friction coefficient
    keys: [interactions.0.rolling_friction]
    low: 0.125
    high: 0.275
  - name: X5
    description: Soil-to-steel static friction coefficient
    keys: [interactions.1.static_friction, interactions.2.static_friction]   # plate and funnel
    low: 0.3
    high: 0.5
  - name: X7
    description: JKR surface energy (J/m^2)
    keys: [interactions.0.surface_energy]
    low: 0.125
    high: 0.275
screening: {design: plackett-burman, runs: 12, alpha: 0.05}
selection: {min_factors: 2, max_factors: 3}
response_surface: {design: ccd, alpha: 2, centre_points: 3}
target: {angle: 39.37}
measure: {directions: 4, bin_width: 0.0025}
