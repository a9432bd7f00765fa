// A sphere on an inclined plane wall under gravity, with rolling held by EPSD rolling resistance.
//
// Rolling: to stay at rest the contact must carry the tangential force F_t = m g sin(theta) and,
// about the centre, the torque R F_t; the EPSD rolling spring holds at most mu_r R* F_n =
// mu_r R m g cos(theta) (a wall has R* = R), so rolling is prevented while tan(theta) < mu_r
// (Ai, Chen, Rotter & Ooi 2011, Powder Technol. 206, 269). With mu_r = 1 that is theta < 45 deg.
// Sliding (Coulomb): with rolling prevented the sphere is a block on a slope,
//   at rest                            for tan(theta) <= mu   (static friction mu),
//   a = g (sin(theta) - mu cos(theta))  for tan(theta) >  mu   (sliding without rotating),
// since the sliding friction torque mu R F_n stays below the rolling limit mu_r R F_n.
// Tested at theta = atan(mu) - 2 deg (at rest: after the first contact transient it does not move
// by more than 1 nm in 0.8 s; the transient itself, a spring overshoot with some slip, moves it
// by 0.7-2.6 um, bounded here by R / 100) and atan(mu) + 5 deg (acceleration within 1 %), for mu =
// 0.3, 0.5, 0.7, on a plane whose downhill direction is oblique to the axes. Without rolling
// resistance the sphere would roll down at (5/7) g sin(theta) instead, which both checks would
// catch. Soil (G = 1 MPa) on steel, R = 1 mm, dt = 0.2 Rayleigh time (34 us).
#include <gtest/gtest.h>

#include <cmath>

#include "support/two_body.hpp"

namespace clod {
namespace {

constexpr double kR = 1e-3, kG = 9.81;
constexpr double kDegree = M_PI / 180.0;

struct Incline {
  std::unique_ptr<Simulation> sim;
  Vec3 downhill;  // unit vector in the plane, pointing down the slope
};

Incline make_incline(double theta, double mu) {
  Interaction in;
  in.restitution = 0.5;
  in.static_friction = mu;
  in.rolling_friction = 1.0;
  in.rolling = RollingModel::kEpsd;
  // The slope falls along a horizontal direction at 30 degrees to x.
  const Vec3 up{0, 0, 1}, across{std::cos(M_PI / 6), std::sin(M_PI / 6), 0};
  const Vec3 normal = std::cos(theta) * up - std::sin(theta) * across;
  const Vec3 downhill = -(std::sin(theta) * up + std::cos(theta) * across);
  const Material soil = test::soil(), steel = test::steel();
  const double rayleigh =
      M_PI * kR * std::sqrt(soil.density / soil.shear_modulus) / (0.1631 * soil.poisson + 0.8766);
  std::vector<PlaneWall> walls{{{0, 0, 0}, normal, 1, 0, {}}};
  Incline incline{test::make_simulation({soil, steel}, in, walls, 0.2 * rayleigh, {0, 0, -kG}),
                  downhill};
  // Start at the Hertz overlap of the static normal load m g cos(theta), at rest.
  const double m = test::sphere_mass(soil.density, kR);
  const double e_star = effective_youngs_modulus(soil, steel);
  const double overlap =
      std::pow(m * kG * std::cos(theta) / (4.0 / 3.0 * e_star * std::sqrt(kR)), 2.0 / 3.0);
  incline.sim->add_particle(test::sphere((kR - overlap) * normal, kR));
  return incline;
}

void run_for(Simulation& sim, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / sim.settings().time_step));
  for (int s = 0; s < steps; ++s) sim.step();
}

class InclineTest : public ::testing::TestWithParam<double> {};

TEST_P(InclineTest, StaysAtRestBelowTheFrictionAngle) {
  const double mu = GetParam();
  const double theta = std::atan(mu) - 2.0 * kDegree;
  Incline incline = make_incline(theta, mu);
  Simulation& sim = *incline.sim;
  const Vec3 start = sim.particles().position[0];
  run_for(sim, 0.2);  // the contact's first transient dies out
  const Vec3 settled = sim.particles().position[0];
  EXPECT_LT(norm(settled - start), 1e-5) << "moved during the initial transient";
  run_for(sim, 0.8);
  const Particles& p = sim.particles();
  EXPECT_LT(norm(p.position[0] - settled), 1e-9) << "creeps";
  EXPECT_LT(norm(p.velocity[0]), 1e-9);
  EXPECT_EQ(sim.active_wall_contacts(), 1u);
}

TEST_P(InclineTest, SlidesWithoutRollingAboveTheFrictionAngle) {
  const double mu = GetParam();
  const double theta = std::atan(mu) + 5.0 * kDegree;
  ASSERT_LT(std::tan(theta), 1.0);  // rolling stays prevented
  Incline incline = make_incline(theta, mu);
  Simulation& sim = *incline.sim;
  run_for(sim, 0.05);
  const double v1 = dot(sim.particles().velocity[0], incline.downhill), t1 = sim.time();
  run_for(sim, 0.25);
  const double v2 = dot(sim.particles().velocity[0], incline.downhill), t2 = sim.time();
  const double expected = kG * (std::sin(theta) - mu * std::cos(theta));
  EXPECT_NEAR((v2 - v1) / (t2 - t1) / expected, 1.0, 0.01);
  // It slides: the centre moves at v while the sphere barely turns.
  EXPECT_LT(norm(sim.particles().angular_velocity[0]) * kR, 1e-3 * v2);
  EXPECT_EQ(sim.active_wall_contacts(), 1u);
}

INSTANTIATE_TEST_SUITE_P(SeveralMu, InclineTest, ::testing::Values(0.3, 0.5, 0.7),
                         [](const ::testing::TestParamInfo<double>& p) {
                           return "Mu0" +
                                  std::to_string(static_cast<int>(std::lround(p.param * 10)));
                         });

}  // namespace
}  // namespace clod
