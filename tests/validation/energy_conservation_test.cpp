// An elastic, frictionless gas in a fully periodic box conserves energy and momentum.
//
// With e = 1 (no damping), mu = 0 and no cohesion the only force is Hertz's,
// F = 4/3 E* sqrt(R*) delta^(3/2), the gradient of U = 8/15 E* sqrt(R*) delta^(5/2) (Johnson 1985,
// Section 4.2), so kinetic + elastic energy is a constant of the motion; velocity Verlet is
// symplectic and keeps it to a bounded error that shrinks fast with dt (Hairer, Lubich & Wanner,
// Geometric Numerical Integration, 2006). Pair forces act equal and opposite, so the total
// momentum is conserved to round-off, and with no tangential force nothing spins.
// 343 glass spheres (R = 1 mm, 17 % solids) with velocities uniform in [-1, 1] m/s per component,
// mean removed, no gravity, periodic along x, y and z; dt = 0.1 Rayleigh time (54 steps per
// collision at the rms relative speed), 120 000 steps, about 14 collisions per particle (counted
// as contact-steps over steps per collision). The energy error stays below 1e-4 of the total at
// every check (measured: 1.1e-5; at the default 0.2 Rayleigh time it grows to ~1e-4 after 50
// collisions per particle, from the non-smooth onset of the Hertz force).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "support/two_body.hpp"

namespace clod {
namespace {

constexpr double kR = 1e-3;
constexpr int kPerSide = 7;
constexpr double kSpacing = 2.9 * kR;

/// Hertz elastic energy of all overlapping pairs (minimum image), O(N^2).
double elastic_energy(const Simulation& sim, double e_star) {
  const Particles& p = sim.particles();
  double energy = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double overlap = p.radius[i] + p.radius[j] -
                             norm(sim.domain().minimum_image(p.position[i] - p.position[j]));
      if (overlap <= 0.0) continue;
      const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      energy += 8.0 / 15.0 * e_star * std::sqrt(r_eff) * std::pow(overlap, 2.5);
    }
  }
  return energy;
}

TEST(EnergyConservation, ElasticFrictionlessPeriodicGas) {
  const Material glass = test::glass();
  const double e_star = effective_youngs_modulus(glass, glass);
  const double rayleigh = M_PI * kR * std::sqrt(glass.density / glass.shear_modulus) /
                          (0.1631 * glass.poisson + 0.8766);
  const double dt = 0.1 * rayleigh;
  Interaction in;
  in.restitution = 1.0;
  in.static_friction = 0.0;
  in.rolling_friction = 0.0;
  in.surface_energy = 0.0;
  Domain domain;
  domain.bounded = true;
  domain.min = {0, 0, 0};
  domain.max = {kPerSide * kSpacing, kPerSide * kSpacing, kPerSide * kSpacing};
  domain.periodic = {true, true, true};
  auto sim = test::make_simulation({glass}, in, {}, dt, {}, domain);

  // Jittered lattice, no overlaps; velocities with zero mean. Uniform doubles from the raw
  // 64-bit generator, so the sequence is the same with every standard library.
  std::mt19937_64 rng(20240611);
  auto uniform = [&] { return 2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0; };
  std::vector<ParticleSpec> specs;
  Vec3 mean;
  const double jitter = 0.45 * (kSpacing - 2 * kR);
  for (int a = 0; a < kPerSide; ++a) {
    for (int b = 0; b < kPerSide; ++b) {
      for (int c = 0; c < kPerSide; ++c) {
        const Vec3 x = kSpacing * Vec3{a + 0.5, b + 0.5, c + 0.5} +
                       jitter * Vec3{uniform(), uniform(), uniform()};
        const Vec3 v{uniform(), uniform(), uniform()};
        specs.push_back(test::sphere(x, kR, v));
        mean += v;
      }
    }
  }
  mean = mean / static_cast<double>(specs.size());
  for (ParticleSpec& s : specs) {
    s.velocity -= mean;
    sim->add_particle(s);
  }
  sim->initialize();
  const std::size_t n = sim->particles().size();
  const double e0 = sim->kinetic_energy() + elastic_energy(*sim, e_star);
  double momentum_scale = 0.0;  // sum of |m v|
  for (std::size_t i = 0; i < n; ++i) {
    momentum_scale += sim->particles().mass[i] * norm(sim->particles().velocity[i]);
  }

  // Duration of a collision at the rms relative speed (Hertz, m* = m/2, R* = R/2).
  const double m = test::sphere_mass(glass.density, kR);
  const double v_rel = std::sqrt(2.0);  // rms relative speed: <|v|^2> = 3 x 1/3 (m/s)^2
  const double t_c = 2.9432 * std::pow(15.0 * (m / 2) / (16.0 * e_star * std::sqrt(kR / 2)), 0.4) *
                     std::pow(v_rel, -0.2);

  const int steps = 120000, checks = 12;
  double contact_steps = 0.0, worst_energy = 0.0, worst_momentum = 0.0, spin = 0.0;
  for (int s = 1; s <= steps; ++s) {
    sim->step();
    contact_steps += static_cast<double>(sim->active_pair_contacts());
    if (s % (steps / checks) != 0) continue;
    const Particles& p = sim->particles();
    const double e = sim->kinetic_energy() + elastic_energy(*sim, e_star);
    worst_energy = std::max(worst_energy, std::fabs(e / e0 - 1.0));
    Vec3 momentum;
    for (std::size_t i = 0; i < n; ++i) {
      momentum += p.mass[i] * p.velocity[i];
      spin += norm(p.angular_velocity[i]);
    }
    worst_momentum = std::max(worst_momentum, norm(momentum) / momentum_scale);
  }
  const double collisions_per_particle = 2.0 * contact_steps * dt / t_c / static_cast<double>(n);
  EXPECT_EQ(sim->particles().size(), n);
  EXPECT_GT(collisions_per_particle, 5.0) << "too few collisions to test anything";
  EXPECT_LT(worst_energy, 1e-4);
  EXPECT_LT(worst_momentum, 1e-13);
  EXPECT_EQ(spin, 0.0) << "frictionless contacts made particles spin";
  RecordProperty("collisions_per_particle", std::to_string(collisions_per_particle));
  RecordProperty("relative_energy_error", std::to_string(worst_energy));
}

}  // namespace
}  // namespace clod
