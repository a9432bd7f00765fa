# Two glass spheres in a head-on impact, no gravity (issue 2's first acceptance scene).
simulation: {time_step: 1.0e-7, end_time: 2.0e-4, gravity: [0, 0, 0]}
materials:
  glass: {density: 2500, shear_modulus: 2.6e10, poisson: 0.25}
interactions:
  - {materials: [glass, glass], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.0, surface_energy: 0.0}
particles:
  - {material: glass, radius: 0.005, position: [0, 0, 0], velocity: [0.5, 0, 0]}
  - {material: glass, radius: 0.005, position: [0.01001, 0, 0], velocity: [-0.5, 0, 0]}
output: {interval: 1.0e-6, particles_csv: true}
