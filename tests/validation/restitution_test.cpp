// The measured coefficient of restitution equals the input e (EDEM's damping, unclamped).
// A clamped (never attractive) damped force would give e = 0.2 -> about 0.33, failing here.
#include <gtest/gtest.h>

#include <cmath>

#include "support/two_body.hpp"

namespace clod {
namespace {

double measured_restitution_sphere_sphere(double e, double v) {
  Interaction in;
  in.restitution = e;
  in.static_friction = 0.0;
  const double r = 5e-3;
  auto sim = test::make_simulation({test::glass()}, in, {}, 2e-8);
  sim->add_particle(test::sphere({0, 0, 0}, r, {v, 0, 0}));
  sim->add_particle(test::sphere({2 * r + 1e-6, 0, 0}, r, {-v, 0, 0}));
  for (int s = 0; s < 4000; ++s) sim->step();
  const Particles& p = sim->particles();
  return (p.velocity[1].x - p.velocity[0].x) / (2 * v);
}

double measured_restitution_sphere_wall(double e, double v) {
  Interaction in;
  in.restitution = e;
  in.static_friction = 0.0;
  const double r = 1e-3;
  std::vector<PlaneWall> walls{{{0, 0, 0}, {0, 0, 1}, 1, 0, {}}};
  auto sim = test::make_simulation({test::soil(), test::steel()}, in, walls, 1e-6);
  sim->add_particle(test::sphere({0, 0, r + 1e-7}, r, {0, 0, -v}));
  for (int s = 0; s < 3000; ++s) sim->step();
  return sim->particles().velocity[0].z / v;
}

class Restitution : public ::testing::TestWithParam<double> {};

TEST_P(Restitution, SphereSphereEqualsInput) {
  const double e = GetParam();
  EXPECT_NEAR(measured_restitution_sphere_sphere(e, 0.5), e, 0.01 * e);
}

TEST_P(Restitution, SphereWallEqualsInputForSoilOnSteel) {
  const double e = GetParam();
  EXPECT_NEAR(measured_restitution_sphere_wall(e, 0.3), e, 0.01 * e);
}

TEST_P(Restitution, IndependentOfImpactSpeed) {
  const double e = GetParam();
  EXPECT_NEAR(measured_restitution_sphere_sphere(e, 0.05),
              measured_restitution_sphere_sphere(e, 2.0), 0.005);
}

INSTANTIATE_TEST_SUITE_P(SeveralE, Restitution, ::testing::Values(0.2, 0.4, 0.6, 0.9));

}  // namespace
}  // namespace clod
