// The list is rebuilt late enough to be cheap and early enough to be right: in a hot, dense gas
// of cohesive soil spheres, at every step every pair within the contact law's range is in the
// neighbour list (checked by brute force), with the adaptive skin and the two-largest-
// displacements criterion; the adaptive skin is at its floor at rest and grows with the speed.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "support/two_body.hpp"

namespace clod {
namespace {

Interaction sticky() {
  Interaction in;
  in.restitution = 0.5;
  in.static_friction = 0.5;
  in.surface_energy = 0.14;
  return in;
}

std::unique_ptr<Simulation> gas(double speed, std::uint64_t seed) {
  Domain box;
  box.bounded = true;
  box.min = {0, 0, 0};
  box.max = {0.02, 0.02, 0.02};
  box.periodic = {true, true, true};
  auto sim = test::make_simulation({test::soil()}, sticky(), {}, 2e-5, {}, box);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // 400 spheres of 0.8-1.2 mm on a jittered lattice (no initial overlaps), random velocities.
  int placed = 0;
  for (int i = 0; i < 8 && placed < 400; ++i)
    for (int j = 0; j < 8 && placed < 400; ++j)
      for (int k = 0; k < 8 && placed < 400; ++k, ++placed) {
        const Vec3 x{(i + 0.5) * 2.5e-3 + 1e-4 * u(rng), (j + 0.5) * 2.5e-3 + 1e-4 * u(rng),
                     (k + 0.5) * 2.5e-3 + 1e-4 * u(rng)};
        const Vec3 v{speed * (2 * u(rng) - 1), speed * (2 * u(rng) - 1), speed * (2 * u(rng) - 1)};
        sim->add_particle(test::sphere(x, 0.8e-3 + 0.4e-3 * u(rng), v));
      }
  return sim;
}

TEST(RebuildCriterion, EveryPairInRangeIsListedAtEveryStep) {
  auto sim = gas(2.0, 5);
  const double gap = sim->materials().max_cohesive_gap(1.2e-3);
  std::size_t checked = 0;
  for (int s = 0; s < 600; ++s) {
    sim->step();
    const Particles& p = sim->particles();
    const NeighborList& list = sim->neighbors();
    std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k)
        listed.insert({static_cast<std::uint32_t>(i), list.partner(k)});
    for (std::uint32_t i = 0; i < p.size(); ++i)
      for (std::uint32_t j = i + 1; j < p.size(); ++j) {
        const double reach = p.radius[i] + p.radius[j] + gap;
        if (norm2(sim->domain().minimum_image(p.position[i] - p.position[j])) < reach * reach) {
          ASSERT_TRUE(listed.count({i, j})) << "pair " << i << "-" << j << " at step " << s;
          ++checked;
        }
      }
  }
  EXPECT_GT(checked, 10000u) << "the gas should collide often";
  // 2 m/s at 20 us per step: the lists must be rebuilt, but far less often than every step.
  EXPECT_GT(sim->neighbors().builds(), 20u);
  EXPECT_LT(sim->neighbors().builds(), 300u);
}

TEST(RebuildCriterion, AdaptiveSkinIsAtItsFloorAtRestAndGrowsWithSpeed) {
  auto still = gas(0.0, 1);
  still->step();
  EXPECT_NEAR(still->skin() / 0.8e-3, Simulation::kSkinFloor, 0.05);
  auto fast = gas(1.0, 1);
  fast->step();
  // sqrt(3) m/s at most, 8 steps of 20 us, two particles: about 0.5 mm, below the ceiling.
  EXPECT_GT(fast->skin(), 2.5 * Simulation::kSkinFloor * 0.8e-3);
  EXPECT_LE(fast->skin(), Simulation::kSkinCeiling * 1.2e-3);
}

}  // namespace
}  // namespace clod
