// A sphere rolling without slip on a horizontal plane wall, slowed by rolling resistance (and,
// at the end, two spheres stuck together that the EPSD spring stops rolling on each other).
//
// A rolling torque of constant magnitude tau = mu_r F_n R against the spin, with friction F at
// the contact keeping the contact point still (v = R w):
//   m v' = -F,   I w' = F R - mu_r m g R,   v' = R w'   =>   v' = -mu_r g / (1 + I/(m R^2))
//   = -(5/7) mu_r g for a solid sphere,
// stopping after t = v0 / a over v0^2 / (2a) (Ai, Chen, Rotter & Ooi 2011, Powder Technol. 206,
// 269, "type A"; DESIGN.md "Closed forms for tests"). Checked within 1 % for
//   kConstantTorqueEdem      tau = -mu_r F_n R_i w_i/|w_i|, R_i = centre-to-contact distance,
//   kConstantTorqueRelative  tau = -mu_r F_n R* w_r/|w_r|, w_r = w_i - 0 and R* = R on a wall,
//   kEpsd                    spring torque at its limit mu_r R* F_n while rolling,
// and, for EPSD, the stop: the spring holds the sphere, so after it has stopped it moves less
// than 1 nm in 0.1 s (the constant-torque models chatter around w = 0 instead, by up to
// mu_r F_n R dt / I per step, and keep a residual drift of about 1 um/s; not tested). Without
// rolling resistance the sphere rolls on at constant speed, within 1e-6. The sphere starts at its
// static Hertz overlap delta with w = v / (R - delta), which is rolling without slip for this
// contact law (the contact point sits at R - delta from the centre). Glass on steel, R = 5 mm, v0 =
// 0.1 m/s, mu = 0.5, mu_r = 0.1, dt = 3 us (0.18 Rayleigh time).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/two_body.hpp"

namespace clod {
namespace {

constexpr double kR = 5e-3, kG = 9.81, kV0 = 0.1, kDt = 3e-6;

std::unique_ptr<Simulation> rolling_sphere(RollingModel model, double rolling_friction) {
  Interaction in;
  in.restitution = 0.5;
  in.static_friction = 0.5;
  in.rolling_friction = rolling_friction;
  in.rolling = model;
  const Material glass = test::glass(), steel = test::steel();
  std::vector<PlaneWall> walls{{{0, 0, 0}, {0, 0, 1}, 1, 0, {}}};
  auto sim = test::make_simulation({glass, steel}, in, walls, kDt, {0, 0, -kG});
  const double m = test::sphere_mass(glass.density, kR);
  const double e_star = effective_youngs_modulus(glass, steel);
  const double overlap = std::pow(m * kG / (4.0 / 3.0 * e_star * std::sqrt(kR)), 2.0 / 3.0);
  sim->add_particle(
      test::sphere({0, 0, kR - overlap}, kR, {kV0, 0, 0}, {0, kV0 / (kR - overlap), 0}));
  return sim;
}

void run_until(Simulation& sim, double t) {
  while (sim.time() < t - 0.5 * kDt) sim.step();
}

struct Case {
  RollingModel model;
  const char* name;
};

class RollingResistance : public ::testing::TestWithParam<Case> {};

TEST_P(RollingResistance, DeceleratesAtFiveSeventhsMuRG) {
  const double mu_r = 0.1;
  const double a = 5.0 / 7.0 * mu_r * kG;
  const double stop = kV0 / a;  // 0.143 s
  auto sim = rolling_sphere(GetParam().model, mu_r);
  // The EPSD spring needs a few milliseconds to reach its limit; measure from 0.1 to 0.8 t_stop.
  run_until(*sim, 0.1 * stop);
  const double v1 = sim->particles().velocity[0].x, t1 = sim->time();
  run_until(*sim, 0.8 * stop);
  const Particles& p = sim->particles();
  const double v2 = p.velocity[0].x, t2 = sim->time();
  EXPECT_NEAR((v1 - v2) / (t2 - t1) / a, 1.0, 0.01);
  // Still rolling without slip: the contact point, at the wall's distance z below the centre,
  // is at rest.
  EXPECT_LT(std::fabs(v2 - p.position[0].z * p.angular_velocity[0].y), 1e-6 * v2);
}

INSTANTIATE_TEST_SUITE_P(ThreeModels, RollingResistance,
                         ::testing::Values(Case{RollingModel::kConstantTorqueEdem, "Edem"},
                                           Case{RollingModel::kConstantTorqueRelative, "Relative"},
                                           Case{RollingModel::kEpsd, "Epsd"}),
                         [](const ::testing::TestParamInfo<Case>& p) {
                           return std::string(p.param.name);
                         });

TEST(RollingResistanceEpsd, ComesToRestAndStaysThere) {
  const double mu_r = 0.1;
  const double a = 5.0 / 7.0 * mu_r * kG;
  const double stop = kV0 / a;
  auto sim = rolling_sphere(RollingModel::kEpsd, mu_r);
  run_until(*sim, 1.2 * stop);
  const double x1 = sim->particles().position[0].x;
  // It stopped near where constant deceleration would stop it, v0^2 / (2a) = 7.1 mm.
  EXPECT_NEAR(x1 / (kV0 * kV0 / (2 * a)), 1.0, 0.02);
  run_until(*sim, 1.2 * stop + 0.1);
  const Particles& p = sim->particles();
  EXPECT_LT(std::fabs(p.position[0].x - x1), 1e-9) << "creeps after stopping";
  EXPECT_LT(norm(p.velocity[0]), 1e-9);
  EXPECT_LT(norm(p.angular_velocity[0]) * kR, 1e-9);
}

TEST(RollingResistanceNone, RollsOnAtConstantSpeed) {
  auto sim = rolling_sphere(RollingModel::kConstantTorqueEdem, 0.0);
  run_until(*sim, 0.2);
  const Particles& p = sim->particles();
  EXPECT_NEAR(p.velocity[0].x / kV0, 1.0, 1e-6);
  EXPECT_NEAR(p.position[0].x / (kV0 * sim->time()), 1.0, 1e-6);
}

// The EPSD spring of a pair of particles lives in the neighbour list's history (PairHistory),
// apart from the walls' springs above. Two soil spheres held together by JKR cohesion, no
// gravity, one spun about an axis across the line of centres: sliding friction gives both
// spheres the same torque (the same arm, opposite forces), so only the rolling torque changes the
// relative spin w_r = w_a - w_b. The spring winds up, stops the relative rolling within a few
// milliseconds and, being elastic, turns it back (w_r overshoots below zero) before its damping
// settles it. A spring lost between steps would leave only torques proportional to w_r: w_r
// would decay without ever changing sign.
TEST(RollingResistanceEpsd, APairStuckTogetherStopsRollingOnEachOtherLikeASpring) {
  const double r = 1e-3, w0 = 50.0;
  const Material soil = test::soil();
  Interaction in;
  in.restitution = 0.5;
  in.static_friction = 0.5;
  in.rolling_friction = 0.2;
  in.rolling = RollingModel::kEpsd;
  in.surface_energy = 0.14;
  const double rayleigh =
      M_PI * r * std::sqrt(soil.density / soil.shear_modulus) / (0.1631 * soil.poisson + 0.8766);
  auto sim = test::make_simulation({soil}, in, {}, 0.2 * rayleigh);
  sim->add_particle(test::sphere({0, 0, 0}, r, {}, {0, w0, 0}));
  sim->add_particle(test::sphere({2 * r, 0, 0}, r));
  sim->initialize();
  auto relative_spin = [&] {
    const Particles& p = sim->particles();
    return p.angular_velocity[0].y - p.angular_velocity[1].y;
  };
  double lowest = w0;
  while (sim->time() < 0.005) {
    sim->step();
    lowest = std::min(lowest, relative_spin());
  }
  EXPECT_LT(lowest, -0.1 * w0) << "the spring turns the relative spin back";
  EXPECT_GT(lowest, -0.5 * w0) << "and its damping takes energy out";
  while (sim->time() < 0.05) sim->step();
  EXPECT_LT(std::fabs(relative_spin()), 1e-3 * w0);
  EXPECT_EQ(sim->active_pair_contacts(), 1u) << "still stuck together";
}

}  // namespace
}  // namespace clod
