// Simulation bookkeeping: periodic images, lost particles, NaN detection, late insertion,
// free fall under gravity (velocity Verlet is exact for constant acceleration).
#include "solver/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/two_body.hpp"

namespace clod {
namespace {

Interaction frictionless(double e) {
  Interaction in;
  in.restitution = e;
  in.static_friction = 0.0;
  return in;
}

Domain periodic_x(double length) {
  Domain d;
  d.bounded = true;
  d.min = {0, -0.05, -0.05};
  d.max = {length, 0.05, 0.05};
  d.periodic = {true, false, false};
  return d;
}

/// Relative velocity after a head-on collision of two spheres placed around x = centre.
double rebound(double centre, double length) {
  auto sim =
      test::make_simulation({test::glass()}, frictionless(0.5), {}, 2e-8, {}, periodic_x(length));
  const double r = 5e-3;
  Vec3 a{centre - r - 5e-7, 0, 0}, b{centre + r + 5e-7, 0, 0};
  sim->domain().wrap(a);
  sim->domain().wrap(b);
  sim->add_particle(test::sphere(a, r, {0.5, 0, 0}));
  sim->add_particle(test::sphere(b, r, {-0.5, 0, 0}));
  for (int s = 0; s < 3000; ++s) sim->step();
  const Particles& p = sim->particles();
  const std::size_t first = p.id[0] == 0 ? 0 : 1;
  return p.velocity[1 - first].x - p.velocity[first].x;
}

TEST(Simulation, CollisionAcrossThePeriodicBoundaryEqualsOneInside) {
  const double inside = rebound(0.05, 0.1);
  const double across = rebound(0.0, 0.1);  // the pair straddles x = 0 = x = L
  EXPECT_NEAR(inside, 0.5, 0.01);
  EXPECT_NEAR(across, inside, 1e-5);  // round-off of positions near L vs L/2
}

TEST(Simulation, ParticlesLeavingTheDomainAreCountedAndRemoved) {
  Domain d;
  d.bounded = true;
  d.min = {-0.01, -0.01, -0.01};
  d.max = {0.01, 0.01, 0.01};
  auto sim = test::make_simulation({test::glass()}, frictionless(0.5), {}, 1e-6, {}, d);
  sim->add_particle(test::sphere({0, 0, 0}, 1e-3, {10.0, 0, 0}));
  sim->add_particle(test::sphere({0, 0.005, 0}, 1e-3));
  for (int s = 0; s < 2000; ++s) sim->step();
  EXPECT_EQ(sim->lost_particles(), 1u);
  EXPECT_EQ(sim->particles().size(), 1u);
  EXPECT_EQ(sim->particles().id[0], 1);
}

TEST(Simulation, NanInTheStateStopsTheRunWithAClearMessage) {
  auto sim = test::make_simulation({test::glass()}, frictionless(0.5), {}, 1e-6);
  sim->add_particle(test::sphere({0, 0, 0}, 1e-3));
  sim->step();
  sim->particles().velocity[0].x = std::numeric_limits<double>::quiet_NaN();
  try {
    sim->step();
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("time_step"), std::string::npos);
  }
}

TEST(Simulation, ParticleAddedDuringTheRunJoinsTheContactSearch) {
  std::vector<PlaneWall> walls{{{0, 0, 0}, {0, 0, 1}, 0, 0, {}}};
  auto sim = test::make_simulation({test::glass()}, frictionless(0.1), walls, 1e-6, {0, 0, -9.81});
  sim->add_particle(test::sphere({0, 0, 1e-3}, 1e-3));
  for (int s = 0; s < 1000; ++s) sim->step();
  sim->add_particle(test::sphere({0, 0, 3.2e-3}, 1e-3));  // drops onto the first
  for (int s = 0; s < 200000; ++s) sim->step();
  EXPECT_EQ(sim->active_pair_contacts(), 1u);
  const Particles& p = sim->particles();
  const double top = std::max(p.position[0].z, p.position[1].z);
  EXPECT_LT(top, 3.0e-3) << "rests on the first sphere, not inside it or above";
  EXPECT_GT(top, 2.99e-3);
}

TEST(Simulation, FreeFallIsExact) {
  auto sim = test::make_simulation({test::glass()}, frictionless(0.5), {}, 1e-4, {0, 0, -9.81});
  sim->add_particle(test::sphere({0, 0, 0}, 1e-3, {1.0, 0, 2.0}));
  for (int s = 0; s < 1000; ++s) sim->step();
  const double t = sim->time();
  EXPECT_NEAR(sim->particles().position[0].z, 2.0 * t - 0.5 * 9.81 * t * t, 1e-10);
  EXPECT_NEAR(sim->particles().position[0].x, t, 1e-12);
  EXPECT_NEAR(sim->particles().velocity[0].z, 2.0 - 9.81 * t, 1e-10);
}

}  // namespace
}  // namespace clod
