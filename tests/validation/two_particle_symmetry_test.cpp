// Two equal spheres with friction, rolling resistance and JKR cohesion colliding obliquely (with
// spins, away from the origin): momentum and angular momentum balance.
//
// Linear momentum: the pair force on j is minus the force on i, so sum m v is conserved to
// round-off.
// Angular momentum about the origin, L = sum (x x m v + I w): the tangential force F_t at the
// contact gives torques -l_i n x F_t and -l_j n x F_t with l_i + l_j = |x_i - x_j|, which cancel
// the orbital torque (x_i - x_j) x F exactly; the normal (Hertz/JKR) force is central; the
// relative rolling models (kConstantTorqueRelative, LIGGGHTS `cdt`: tau_i = -mu_r F_n R* w_r/|w_r|,
// and kEpsd) apply tau and -tau. Velocity Verlet then conserves L exactly up to round-off: the
// kick changes L by dt (sum x x F + sum tau) = 0 at the same positions, and the drift changes
// x x m v by dt v x m v = 0. So L is checked to 1e-12 of sum |x x m v| + |I w|.
// EDEM's own-spin model (kConstantTorqueEdem) does not conserve L: it turns each particle
// against its own angular velocity, tau_i = -mu_r F_n R_i w_i/|w_i| and tau_j = -mu_r F_n R_j
// w_j/|w_j|, which are not opposite unless w_j is parallel to -w_i: it acts like a torque from
// the surroundings (it even slows two spheres that roll together as a rigid body). The test
// shows the loss is large there, so the check above can see a non-conserving model.
// Soil spheres, R = 1 mm, gamma = 0.14 J/m^2, mu = 0.5, mu_r = 0.2, e = 0.5, dt = 0.2 Rayleigh
// time; at 0.05 m/s JKR captures the pair (a long contact that sticks, rolls and twists), at
// 0.5 m/s it bounces off.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/two_body.hpp"

namespace clod {
namespace {

constexpr double kR = 1e-3;

struct Balance {
  double momentum = 0.0;          ///< max |P(t) - P(0)| / sum |m v|
  double angular_momentum = 0.0;  ///< max |L(t) - L(0)| / (sum |x x m v| + |I w|)
  int contact_steps = 0;
};

Balance collide(RollingModel model, double speed, int steps) {
  const Material soil = test::soil();
  Interaction in;
  in.restitution = 0.5;
  in.static_friction = 0.5;
  in.rolling_friction = 0.2;
  in.rolling = model;
  in.surface_energy = 0.14;
  const double rayleigh =
      M_PI * kR * std::sqrt(soil.density / soil.shear_modulus) / (0.1631 * soil.poisson + 0.8766);
  auto sim = test::make_simulation({soil}, in, {}, 0.2 * rayleigh);
  const Vec3 centre{0.03, -0.02, 0.01};
  const double v = speed;
  sim->add_particle(
      test::sphere(centre + Vec3{-1.05 * kR, -0.6 * kR, 0}, kR, {v, 0.1 * v, 0}, {30, -50, 20}));
  sim->add_particle(test::sphere(centre + Vec3{1.05 * kR, 0.6 * kR, 0.1 * kR}, kR,
                                 {-v, 0, 0.05 * v}, {-10, 40, 60}));
  sim->initialize();
  Vec3 p0, l0;
  double p_scale = 0.0, l_scale = 0.0;
  auto totals = [&](Vec3& momentum, Vec3& angular, double* p_sum, double* l_sum) {
    const Particles& p = sim->particles();
    momentum = angular = Vec3{};
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 orbital = cross(p.position[i], p.mass[i] * p.velocity[i]);
      const Vec3 own = p.inertia[i] * p.angular_velocity[i];
      momentum += p.mass[i] * p.velocity[i];
      angular += orbital + own;
      if (p_sum) *p_sum += p.mass[i] * norm(p.velocity[i]);
      if (l_sum) *l_sum += norm(orbital) + norm(own);
    }
  };
  totals(p0, l0, &p_scale, &l_scale);
  Balance b;
  for (int s = 0; s < steps; ++s) {
    sim->step();
    if (sim->active_pair_contacts() > 0) ++b.contact_steps;
    Vec3 momentum, angular;
    totals(momentum, angular, nullptr, nullptr);
    b.momentum = std::max(b.momentum, norm(momentum - p0) / p_scale);
    b.angular_momentum = std::max(b.angular_momentum, norm(angular - l0) / l_scale);
  }
  return b;
}

struct Case {
  RollingModel model;
  double speed;
  const char* name;
};

class TwoParticleSymmetry : public ::testing::TestWithParam<Case> {};

TEST_P(TwoParticleSymmetry, ConservesMomentumAndAngularMomentum) {
  const Balance b = collide(GetParam().model, GetParam().speed, 4000);
  EXPECT_GT(b.contact_steps, 5);
  EXPECT_LT(b.momentum, 1e-13);
  EXPECT_LT(b.angular_momentum, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    RelativeRolling, TwoParticleSymmetry,
    ::testing::Values(Case{RollingModel::kConstantTorqueRelative, 0.05, "CdtCaptured"},
                      Case{RollingModel::kConstantTorqueRelative, 0.5, "CdtBouncing"},
                      Case{RollingModel::kEpsd, 0.05, "EpsdCaptured"},
                      Case{RollingModel::kEpsd, 0.5, "EpsdBouncing"}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

TEST(TwoParticleSymmetryEdem, ConservesMomentumButNotAngularMomentum) {
  const Balance b = collide(RollingModel::kConstantTorqueEdem, 0.05, 4000);
  EXPECT_GT(b.contact_steps, 1000);  // captured
  EXPECT_LT(b.momentum, 1e-13);
  EXPECT_GT(b.angular_momentum, 1e-3);  // the own-spin torques are not opposite
}

}  // namespace
}  // namespace clod
