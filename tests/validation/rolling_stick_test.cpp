// The `edem` constant rolling torque, tau = -mu_r L R_c w/|w|, applied two ways.
//
// Explicitly (EDEM's documented formula, the default), along the spin a particle has when its
// forces are evaluated: a particle that should stand still chatters. Each half kick changes its
// spin by T dt / (2 I), T = mu_r L R_c, more than the spin it had, so every force evaluation
// sees the spin reversed and the torque turns over at every step at full magnitude. With the
// study's soil on steel (mu_r = 0.26, EDEM load L at rest = 50 weights) the spin between the
// half kicks swings by 0.8 rad/s at dt = 1e-5 s, 2.6 rad/s at the funnel's 3.2e-5 s.
//
// With `rolling_stick: true` the integrator sums T over the particle's contacts and applies it
// as dry friction (spin_kick_with_dry_rolling): it may stop a spin within a kick but never
// reverse it. A particle at rest stays exactly at rest; one under a smaller driving torque too;
// a rolling one decelerates as before (mu_r L R_c^2 / (I + m R_c^2)) and stops where it should.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "contact/contact_law.hpp"
#include "contact/normal_jkr.hpp"
#include "support/two_body.hpp"

namespace clod {
namespace {

constexpr double kGamma = 0.14;  // J/m^2, the study's X7
constexpr double kR = 1e-3, kG = 9.81, kDt = 1e-5;

TEST(SpinKickWithDryRolling, WithoutResistanceItIsThePlainKick) {
  const Vec3 w{1, -2, 3}, tau{4e-7, 5e-7, -6e-7};
  const Vec3 out = spin_kick_with_dry_rolling(w, tau, 0.0, 2.0);
  EXPECT_EQ(out, w + 2.0 * tau);
}

TEST(SpinKickWithDryRolling, StopsASpinButNeverReversesIt) {
  // 0.3 rad/s against a resistance that could remove 0.5 rad/s in this kick: stopped, not -0.2.
  EXPECT_EQ(spin_kick_with_dry_rolling({0, 0.3, 0}, {}, 0.5, 1.0), (Vec3{}));
  // 0.8 rad/s: slowed by 0.5 along its own direction.
  const Vec3 slowed = spin_kick_with_dry_rolling({0, 0.8, 0}, {}, 0.5, 1.0);
  EXPECT_NEAR(slowed.y, 0.3, 1e-15);
  EXPECT_EQ(slowed.x, 0.0);
  EXPECT_EQ(slowed.z, 0.0);
}

TEST(SpinKickWithDryRolling, HoldsBelowItsLimitAndAcceleratesByTheExcessAbove) {
  // From rest under a driving torque of 0.4 against a resistance of 0.5: held.
  EXPECT_EQ(spin_kick_with_dry_rolling({}, {0.4, 0, 0}, 0.5, 1.0), (Vec3{}));
  // Under 0.9: turns at (0.9 - 0.5) h / I along the torque.
  const Vec3 w = spin_kick_with_dry_rolling({}, {0.9, 0, 0}, 0.5, 0.1);
  EXPECT_NEAR(w.x, 0.04, 1e-15);
}

/// Contact radius of a soil sphere resting on steel under a normal load: F_JKR(a) = load.
double resting_contact_radius(const PairParams& p, double r, double load) {
  double lo = std::cbrt(2.25 * M_PI * kGamma * r * r / p.e_star), hi = 0.5 * r;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (jkr_force_of_radius(mid, r, p.e_star, kGamma) < load ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Resting {
  std::unique_ptr<Simulation> sim;
  double resistance = 0.0;  // T = mu_r L R_c (N m)
  double inertia = 0.0;     // kg m^2
  double mass = 0.0;        // kg
  double contact = 0.0;     // R_c = R - delta (m)
};

/// A soil sphere on a steel plane wall (z = 0) at its JKR equilibrium under gravity tilted by
/// `tilt` (rad) towards +x, with the given initial velocity and spin about y.
Resting resting_sphere(double mu_r, bool stick, double tilt, double v0 = 0.0, double w0 = 0.0) {
  const Material soil = test::soil(), steel = test::steel();
  Interaction in;
  in.restitution = 0.5;
  in.static_friction = 0.46;
  in.rolling_friction = mu_r;
  in.surface_energy = kGamma;
  in.rolling_stick = stick;
  Resting r;
  const Vec3 g{kG * std::sin(tilt), 0, -kG * std::cos(tilt)};
  r.sim = test::make_simulation({soil, steel}, in, {{{0, 0, 0}, {0, 0, 1}, 1, 0, {}}}, kDt, g);
  const PairParams& p = r.sim->materials().pair(0, 1);
  r.mass = test::sphere_mass(soil.density, kR);
  r.inertia = 0.4 * r.mass * kR * kR;
  const double a = resting_contact_radius(p, kR, r.mass * kG * std::cos(tilt));
  const double delta = a * a / kR - std::sqrt(4.0 * M_PI * kGamma * a / p.e_star);
  r.contact = kR - delta;
  r.resistance = mu_r * (4 * p.e_star * a * a * a / (3 * kR)) * r.contact;
  r.sim->add_particle(test::sphere({0, 0, r.contact}, kR, {v0, 0, 0}, {0, w0, 0}));
  return r;
}

/// The largest |spin| over `steps` steps, from step `skip` on.
double largest_spin(Simulation& sim, int skip, int steps) {
  for (int k = 0; k < skip; ++k) sim.step();
  double largest = 0.0;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    largest = std::max(largest, norm(sim.particles().angular_velocity[0]));
  }
  return largest;
}

TEST(RollingStick, ExplicitTorqueFlipsEveryStepOnAParticleAtRest) {
  // A tiny initial spin starts it. Each force evaluation sees the spin after a half kick of
  // T dt / (2 I) = 0.8 rad/s, against or along the last torque, so the torque turns over at
  // every step at its full magnitude T, and the spin between the half kicks swings by that much.
  Resting r = resting_sphere(0.26, false, 0.0, 0.0, 1e-3);
  ASSERT_GT(r.resistance * kDt / (2 * r.inertia), 0.5) << "the case must chatter visibly (rad/s)";
  for (int k = 0; k < 100; ++k) r.sim->step();
  double previous = r.sim->particles().torque[0].y;
  int flips = 0;
  for (int k = 0; k < 2000; ++k) {
    r.sim->step();
    const double now = r.sim->particles().torque[0].y;
    flips += now * previous < 0.0 ? 1 : 0;
    EXPECT_NEAR(std::fabs(now) / r.resistance, 1.0, 0.05) << "step " << k;
    previous = now;
  }
  EXPECT_EQ(flips, 2000);
}

TEST(RollingStick, DryRollingKeepsAParticleAtRestExactlyAtRest) {
  Resting r = resting_sphere(0.26, true, 0.0, 0.0, 1e-3);
  EXPECT_EQ(largest_spin(*r.sim, 2, 2000), 0.0);
}

TEST(RollingStick, DryRollingHoldsASphereOnASlopeBelowItsLimit) {
  // Gravity tilted by 20 deg: the torque that would roll it about its contact point is
  // m g sin(20) R_c, half the resistance at mu_r = 0.02 (the load is ~50 weights).
  const double tilt = 20.0 * M_PI / 180.0;
  Resting r = resting_sphere(0.02, true, tilt);
  const double driving = r.mass * kG * std::sin(tilt) * r.contact;
  ASSERT_GT(r.resistance / driving, 1.5);
  ASSERT_LT(r.resistance / driving, 3.0);
  const double x0 = r.sim->particles().position[0].x;
  for (int k = 0; k < 20000; ++k) r.sim->step();  // 0.2 s
  // It settles into its tangential spring (microns) and then stays: no rolling away.
  const double settled = r.sim->particles().position[0].x;
  EXPECT_LT(std::fabs(settled - x0), 0.01 * kR);
  for (int k = 0; k < 20000; ++k) r.sim->step();
  EXPECT_LT(std::fabs(r.sim->particles().position[0].x - settled), 1e-4 * kR);
  EXPECT_EQ(norm(r.sim->particles().angular_velocity[0]), 0.0);
}

TEST(RollingStick, ExplicitTorqueLetsTheSameSphereCreepDownTheSlope) {
  // The same slope with the explicit torque: the chatter ratchets it downhill although the
  // resistance is twice what the slope asks (measured: 25 um per 0.2 s, 0.12 mm/s, steady).
  // This is how a pile of the study's soil keeps slumping (docs/results/repose-at-optimum.md).
  const double tilt = 20.0 * M_PI / 180.0;
  Resting r = resting_sphere(0.02, false, tilt);
  for (int k = 0; k < 20000; ++k) r.sim->step();
  const double settled = r.sim->particles().position[0].x;
  for (int k = 0; k < 20000; ++k) r.sim->step();
  const double crept = r.sim->particles().position[0].x - settled;
  EXPECT_GT(crept, 5e-6);
  EXPECT_LT(crept, 1e-4);
}

TEST(RollingStick, DryRollingSphereRollsToRestAtTheClosedFormRate) {
  const double mu_r = 0.15, v0 = 0.5;
  Resting r = resting_sphere(mu_r, true, 0.0, v0, 0.0);
  r.sim->particles().angular_velocity[0] = {0, v0 / r.contact, 0};
  const double rc = r.contact;
  const double decel = r.resistance * rc / (r.inertia + r.mass * rc * rc);
  const double stop = v0 / decel;
  auto run_until = [&](double t) {
    while (r.sim->time() < t - 0.5 * kDt) r.sim->step();
  };
  run_until(0.1 * stop);
  const double v1 = r.sim->particles().velocity[0].x, t1 = r.sim->time();
  run_until(0.8 * stop);
  const double v2 = r.sim->particles().velocity[0].x, t2 = r.sim->time();
  EXPECT_NEAR((v1 - v2) / (t2 - t1) / decel, 1.0, 0.01);
  run_until(1.3 * stop);
  EXPECT_NEAR(r.sim->particles().position[0].x / (v0 * v0 / (2 * decel)), 1.0, 0.02);
  EXPECT_LT(std::fabs(r.sim->particles().velocity[0].x), 1e-3 * v0) << "still rolling";
}

}  // namespace
}  // namespace clod
