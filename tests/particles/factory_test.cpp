// Particle factories: totals by count and by mass, insertion rate, no overlaps, and a clear
// stop when the region is full.
#include "particles/factory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "support/two_body.hpp"

namespace clod {
namespace {

FactorySpec disc_pour() {
  FactorySpec f;
  f.name = "pour";
  f.region = FactorySpec::Region::kDisc;
  f.centre = {0, 0, 0.05};
  f.disc_radius = 0.01;
  f.density = 2600.0;
  f.size = SizeDistribution::volume_factor(1e-3, 0.8, 1.2);
  f.velocity = {0, 0, -0.5};
  f.seed = 9;
  return f;
}

FactorySpec box_at_once(const Vec3& max, std::size_t count) {
  FactorySpec f = disc_pour();
  f.region = FactorySpec::Region::kBox;
  f.min = {0, 0, 0};
  f.max = max;
  f.count = count;
  return f;
}

TEST(ParticleFactory, MassTargetIsMetWithinHalfAParticle) {
  FactorySpec spec = disc_pour();
  spec.mass = 0.005;
  spec.rate = 0.05;  // kg/s: 0.1 s of pouring
  ParticleFactory factory(spec);
  std::vector<Vec3> x;
  std::vector<double> r;
  double t = 0.0;
  std::size_t batches = 0;
  while (!factory.finished() && t < 1.0) {
    for (const ParticleSpec& p : factory.due(t, x, r, {})) {
      // Every new particle is clear of every other (they are moved away after each batch here).
      for (std::size_t k = 0; k < x.size(); ++k)
        ASSERT_GE(norm(p.position - x[k]), p.radius + r[k]);
      x.push_back(p.position);
      r.push_back(p.radius);
      ++batches;
    }
    for (Vec3& xi : x) xi.z -= 0.5 * 1e-4;  // the poured particles fall away at 0.5 m/s
    t += 1e-4;
  }
  ASSERT_TRUE(factory.finished());
  const double one = 2600.0 * 4.0 / 3.0 * M_PI * 1.2e-9;
  EXPECT_NEAR(factory.inserted_mass(), 0.005, 0.5 * one);
  // At 0.05 kg/s, 5 g take 0.1 s (within one batch interval).
  EXPECT_NEAR(t, 0.1, 0.01);
  EXPECT_GT(batches, 100u);
}

TEST(ParticleFactory, CountAtOnceInABox) {
  ParticleFactory factory(box_at_once({0.02, 0.02, 0.02}, 300));
  const auto placed = factory.due(0.0, {}, {}, {});
  EXPECT_EQ(placed.size(), 300u);
  EXPECT_TRUE(factory.finished());
  for (const ParticleSpec& p : placed) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(p.position[a] - p.radius, 0.0);
      EXPECT_LE(p.position[a] + p.radius, 0.02);
    }
  }
}

TEST(ParticleFactory, BoxWaitingForRoomAvoidsTheSpheresAlreadyThere) {
  // The layers of a bed: a box asked for more than fits around the soil already in it (some of
  // that soil just outside the box, its surface inside) places what fits, clear of all of it.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3> x;
  std::vector<double> r;
  for (int k = 0; k < 400; ++k) {
    x.push_back({-1e-3 + 0.022 * unit(rng), -1e-3 + 0.022 * unit(rng), -1e-3 + 0.012 * unit(rng)});
    r.push_back(0.9e-3 + 0.2e-3 * unit(rng));
  }
  ParticleFactory factory(box_at_once({0.02, 0.02, 0.01}, 2000));
  const auto placed = factory.due(0.0, x, r, {});
  EXPECT_GT(placed.size(), 50u);
  EXPECT_FALSE(factory.finished());
  for (std::size_t a = 0; a < placed.size(); ++a) {
    for (std::size_t k = 0; k < x.size(); ++k)
      ASSERT_GE(norm(placed[a].position - x[k]), placed[a].radius + r[k]) << a << " on " << k;
    for (std::size_t b = 0; b < a; ++b)
      ASSERT_GE(norm(placed[a].position - placed[b].position), placed[a].radius + placed[b].radius);
  }
}

TEST(ParticleFactory, FullRegionStallsAndTheSimulationSaysSo) {
  Interaction in;
  in.restitution = 0.5;
  in.static_friction = 0.5;  // Interaction{}'s until it took the scenes' default, 0
  auto sim =
      test::make_simulation({test::soil()}, in, {}, 5e-5, {0, 0, 0});  // no gravity: never clears
  FactorySpec spec = disc_pour();
  spec.velocity = {};
  spec.count = 100000;
  spec.rate = 1e6;
  sim->add_factory(spec);
  try {
    for (int s = 0; s < 40000; ++s) sim->step();  // 50 batches of 22 ms
    FAIL() << "expected the factory to report a full region";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("factory 'pour'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("enlarge its region"), std::string::npos) << e.what();
  }
}

TEST(ParticleFactory, SaveAndRestoreContinueIdentically) {
  FactorySpec spec = disc_pour();
  spec.count = 500;
  spec.rate = 5000;
  ParticleFactory a(spec);
  (void)a.due(0.0, {}, {}, {});
  ParticleFactory b(spec);
  b.restore(a.save());
  const auto next_a = a.due(0.01, {}, {}, {});
  const auto next_b = b.due(0.01, {}, {}, {});
  ASSERT_EQ(next_a.size(), next_b.size());
  for (std::size_t k = 0; k < next_a.size(); ++k) {
    EXPECT_EQ(next_a[k].position, next_b[k].position);
    EXPECT_EQ(next_a[k].radius, next_b[k].radius);
  }
}

}  // namespace
}  // namespace clod
