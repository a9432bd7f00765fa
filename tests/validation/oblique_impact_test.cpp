// Oblique impact of a solid sphere on a plane wall and of two equal spheres, against impulse
// theory and against the continuum equations of the Hertz-Mindlin (no-slip) model.
//
// Impulse theory (Coulomb friction acting through the whole impact, "gross sliding"): the normal
// impulse is J_n = m* (1 + e) v_n and the tangential one J_t = mu J_n, so for a sphere on a wall
//   |dv_t| = mu (1 + e) v_n,   omega R = (5/2) mu (1 + e) v_n                     (I = 2/5 m R^2)
// and for two equal spheres (m* = m/2), the relative tangential velocity changes by the same
// mu (1 + e) v_n while each sphere spins up to omega R = (5/4) mu (1 + e) v_n. The contact point's
// slip changes by (7/2) mu (1 + e) v_n in both cases, so rigid-body theory puts the end of gross
// sliding at v_t / v_n = (7/2) mu (1 + e); below it a rigid sphere would leave rolling, with
// omega R = (5/7) v_t (Brach 1991; Stronge, Impact Mechanics, 2000).
//
// With tangential elasticity (Mindlin 1949) the picture changes, as Maw, Barber & Fawcett (1976,
// Wear 38, 101) showed in the normalised angles Psi = kappa v_slip / (mu v_n), kappa = S_t / S_n
// = 4 G* / E* (for one material 2(1-nu)/(2-nu)): gross slip lasts through the impact a little
// below the rigid-body threshold, the contact point's slip is reversed at rebound over a range of
// incidence below it (the sliding line Psi2 = Psi1 - 4 chi, chi = (1 + m R^2 / I) kappa / 2,
// continued below zero), and once slip stops the sphere and the tangential spring behave as a
// non-linear oscillator whose phase at rebound decides the sign of the final slip (Thornton &
// Yin 1991, Powder Technol. 65, 153; Di Renzo & Di Maio 2004, Chem. Eng. Sci. 59, 525, who ran
// this same Hertz-Mindlin no-slip model against Maw's curves). For a number that checks this
// model rather than Maw's partial-slip theory, the test integrates the model's own continuum
// equations (elastic, e = 1) with RK4 at 20 000 steps per impact:
//   delta'' = -F_n (1/m_i + 1/m_j),   F_n = 4/3 E* a^3 / R*,   a = sqrt(R* delta)
//   xi' = u = V - (l_i w_i + l_j w_j),  F_t = -8 G* a xi, clipped to |F_t| <= mu F_n (then xi
//   follows the limit),  V' = F_t (1/m_i + 1/m_j),  I_i w_i' = -l_i F_t,  I_j w_j' = -l_j F_t
// with the lever arms l = centre-to-contact-point distance (R - delta on a wall, R - delta/2 for a
// pair), and compares the rebound slip and spin along the whole curve. In the sticking limit the
// oscillation nearly completes a full period for glass on steel (kappa = 0.848): the contact
// point leaves moving forward at about 0.988 of its incident slip and the spin is only about 1 %
// of the rolling value (5/7) v_t / R, while in the reversed range the spin exceeds the rolling
// value (by up to about 1.35x near v_t / v_n = 1.1). The rolling value bounds the spin only in
// the sticking limit, and energy conservation bounds it by (10/7) v_t / R.
//
// Energy never increases: kinetic + Hertz elastic energy (a lower bound of the total, which also
// holds the tangential spring) never exceeds the incident kinetic energy, and the rebound kinetic
// energy is below it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/two_body.hpp"

namespace clod {
namespace {

constexpr double kR = 5e-3;    // m
constexpr double kVn = 0.5;    // m/s, normal approach speed
constexpr double kDt = 5e-9;   // s, about 7000 steps per impact (t_c = 35 us)
constexpr double kGap = 1e-9;  // m, initial gap

enum class Target { kWall, kSphere };

/// Rebound state in the plane of incidence: x tangential, z normal, spins about y.
struct Rebound {
  double vt = 0.0;       ///< relative tangential velocity of the centres (i relative to j)
  double vn = 0.0;       ///< normal separation speed
  double omega_i = 0.0;  ///< spin of the incident sphere (the upper one)
  double omega_j = 0.0;  ///< spin of the target sphere (0 for the wall)
  double slip = 0.0;     ///< tangential velocity of the contact point of i relative to j
  double ke_ratio = 0.0;          ///< kinetic energy after / before
  double energy_rise = 0.0;       ///< max over the impact of (KE + Hertz energy) / KE_0 - 1
};

struct Setup {
  Material particle, wall;
  double e_star, g_star, r_eff, mass, inertia;
};

Setup setup(Target target) {
  Setup s;
  s.particle = test::glass();
  s.wall = target == Target::kWall ? test::steel() : test::glass();
  s.e_star = effective_youngs_modulus(s.particle, s.wall);
  s.g_star = effective_shear_modulus(s.particle, s.wall);
  s.r_eff = target == Target::kWall ? kR : kR / 2;
  s.mass = test::sphere_mass(s.particle.density, kR);
  s.inertia = 0.4 * s.mass * kR * kR;
  return s;
}

/// Sphere i approaches with relative velocity (v_t, 0, -v_n): onto the wall z = 0, or onto an
/// equal sphere j below it (both moving, centre of mass at rest).
Rebound simulate(Target target, double e, double mu, double vt) {
  const Setup s = setup(target);
  Interaction in;
  in.restitution = e;
  in.static_friction = mu;
  in.rolling_friction = 0.0;
  std::unique_ptr<Simulation> sim;
  if (target == Target::kWall) {
    std::vector<PlaneWall> walls{{{0, 0, 0}, {0, 0, 1}, 1, 0, {}}};
    sim = test::make_simulation({s.particle, s.wall}, in, walls, kDt);
    sim->add_particle(test::sphere({0, 0, kR + kGap}, kR, {vt, 0, -kVn}));
  } else {
    sim = test::make_simulation({s.particle}, in, {}, kDt);
    sim->add_particle(test::sphere({0, 0, kR + kGap / 2}, kR, {vt / 2, 0, -kVn / 2}));   // id 0: i
    sim->add_particle(test::sphere({0, 0, -kR - kGap / 2}, kR, {-vt / 2, 0, kVn / 2}));  // id 1: j
  }
  const double ke0 = sim->kinetic_energy();
  auto slot = [&](std::int64_t id) { return sim->particles().id[0] == id ? 0u : 1u; };
  auto overlap = [&] {
    const Particles& p = sim->particles();
    return target == Target::kWall ? kR - p.position[0].z
                                   : 2 * kR - norm(p.position[0] - p.position[1]);
  };
  Rebound out;
  bool touched = false;
  for (int step = 0; step < 200000; ++step) {
    sim->step();
    const double delta = std::max(overlap(), 0.0);
    const double elastic = 8.0 / 15.0 * s.e_star * std::sqrt(s.r_eff) * std::pow(delta, 2.5);
    out.energy_rise = std::max(out.energy_rise, (sim->kinetic_energy() + elastic) / ke0 - 1.0);
    const bool active = target == Target::kWall ? sim->active_wall_contacts() > 0
                                                : sim->active_pair_contacts() > 0;
    if (active) touched = true;
    if (touched && !active) break;
  }
  EXPECT_TRUE(touched);
  const Particles& p = sim->particles();
  const std::size_t i = slot(0);
  Vec3 vj, wj;
  if (target == Target::kSphere) {
    vj = p.velocity[slot(1)];
    wj = p.angular_velocity[slot(1)];
  }
  out.vt = p.velocity[i].x - vj.x;
  out.vn = p.velocity[i].z - vj.z;
  out.omega_i = p.angular_velocity[i].y;
  out.omega_j = wj.y;
  out.slip = out.vt - kR * (out.omega_i + out.omega_j);  // contact over: lever arms are R again
  out.ke_ratio = sim->kinetic_energy() / ke0;
  return out;
}

/// The model's continuum equations for an elastic impact (header comment), RK4.
Rebound reference(Target target, double mu, double vt) {
  const Setup s = setup(target);
  const bool wall = target == Target::kWall;
  const double inv_m = wall ? 1.0 / s.mass : 2.0 / s.mass;  // 1/m_i + 1/m_j
  // y = {delta, delta', V, w_i, w_j, xi}
  auto arms = [&](double delta, double& li, double& lj) {
    li = wall ? kR - delta : kR - delta / 2;
    lj = wall ? 0.0 : kR - delta / 2;
  };
  auto rhs = [&](const double* y, double* dy) {
    const double delta = std::max(y[0], 0.0);
    const double a = std::sqrt(s.r_eff * delta);
    const double fn = 4.0 / 3.0 * s.e_star * a * a * a / s.r_eff;
    const double ft = -8.0 * s.g_star * a * y[5];
    double li, lj;
    arms(y[0], li, lj);
    dy[0] = y[1];
    dy[1] = -fn * inv_m;
    dy[2] = ft * inv_m;
    dy[3] = -li * ft / s.inertia;
    dy[4] = wall ? 0.0 : -lj * ft / s.inertia;
    dy[5] = y[2] - (li * y[3] + lj * y[4]);
  };
  const double m_eff = wall ? s.mass : s.mass / 2;
  const double t_c = 2.9432 * std::pow(15.0 * m_eff / (16.0 * s.e_star * std::sqrt(s.r_eff)), 0.4) *
                     std::pow(kVn, -0.2);
  const double h = t_c / 20000.0;
  double y[6] = {0.0, kVn, vt, 0.0, 0.0, 0.0};
  for (int step = 0; step < 40000; ++step) {
    double k[4][6], tmp[6], next[6];
    rhs(y, k[0]);
    for (int c = 0; c < 6; ++c) tmp[c] = y[c] + 0.5 * h * k[0][c];
    rhs(tmp, k[1]);
    for (int c = 0; c < 6; ++c) tmp[c] = y[c] + 0.5 * h * k[1][c];
    rhs(tmp, k[2]);
    for (int c = 0; c < 6; ++c) tmp[c] = y[c] + h * k[2][c];
    rhs(tmp, k[3]);
    for (int c = 0; c < 6; ++c) next[c] = y[c] + h / 6.0 * (k[0][c] + 2 * k[1][c] + 2 * k[2][c] + k[3][c]);
    // Coulomb limit: the spring follows the limit while sliding.
    const double delta = std::max(next[0], 0.0);
    const double a = std::sqrt(s.r_eff * delta);
    const double limit = mu * 4.0 / 3.0 * s.e_star * a * a * a / s.r_eff;
    const double spring = 8.0 * s.g_star * a;
    if (spring * std::fabs(next[5]) > limit) next[5] = std::copysign(limit / spring, next[5]);
    if (next[0] < 0.0 && step > 10) {  // contact over: interpolate to delta = 0
      const double f = y[0] / (y[0] - next[0]);
      for (int c = 0; c < 6; ++c) y[c] += f * (next[c] - y[c]);
      break;
    }
    std::copy(next, next + 6, y);
  }
  Rebound out;
  out.vn = -y[1];
  out.vt = y[2];
  out.omega_i = y[3];
  out.omega_j = y[4];
  out.slip = y[2] - kR * (y[3] + y[4]);
  return out;
}

// Sliding threshold of rigid-body theory, v_t / v_n.
double sliding_threshold(double e, double mu) { return 3.5 * mu * (1.0 + e); }

struct GrossSliding {
  Target target;
  double e;
};

class ObliqueGrossSliding : public ::testing::TestWithParam<GrossSliding> {};

TEST_P(ObliqueGrossSliding, ImpulseTheoryWithinOnePercent) {
  const auto [target, e] = GetParam();
  const double mu = 0.3;
  const double vt = 3.0 * sliding_threshold(e, mu) * kVn;  // far above the threshold
  const Rebound r = simulate(target, e, mu, vt);
  const double impulse = mu * (1.0 + e) * kVn;  // mu J_n / m*, per unit of velocity
  const double spin = target == Target::kWall ? 2.5 * impulse / kR : 1.25 * impulse / kR;
  EXPECT_NEAR(r.vn / (e * kVn), 1.0, 0.01);
  EXPECT_NEAR((vt - r.vt) / impulse, 1.0, 0.01) << "tangential velocity change";
  EXPECT_NEAR(r.omega_i / spin, 1.0, 0.01) << "rebound spin of the incident sphere";
  if (target == Target::kSphere) {
    EXPECT_NEAR(r.omega_j / spin, 1.0, 0.01) << "target's spin";
  }
  // Still sliding forward at rebound, by what impulse theory leaves.
  EXPECT_NEAR(r.slip / (vt - 3.5 * impulse), 1.0, 0.01);
  EXPECT_LT(r.ke_ratio, 1.0);
  EXPECT_LT(r.energy_rise, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    WallAndSphere, ObliqueGrossSliding,
    ::testing::Values(GrossSliding{Target::kWall, 0.2}, GrossSliding{Target::kWall, 0.5},
                      GrossSliding{Target::kWall, 0.9}, GrossSliding{Target::kWall, 1.0},
                      GrossSliding{Target::kSphere, 0.2}, GrossSliding{Target::kSphere, 0.5},
                      GrossSliding{Target::kSphere, 1.0}));

class ObliqueTransition : public ::testing::TestWithParam<Target> {};

// Elastic impacts (e = 1) over the whole range of incidence, v_t / v_n = k * 7 mu.
TEST_P(ObliqueTransition, SlidingBoundaryReversalAndStickingAgainstTheModelEquations) {
  const Target target = GetParam();
  const double mu = 0.3, e = 1.0;
  const double threshold = sliding_threshold(e, mu);
  const double sliding_spin = (target == Target::kWall ? 2.5 : 1.25) * mu * (1 + e) * kVn / kR;
  for (double k : {1.1, 0.95, 0.7, 0.5, 0.3, 0.1, 0.002}) {
    SCOPED_TRACE("v_t / v_n = " + std::to_string(k) + " x threshold");
    const double vt = k * threshold * kVn;
    const Rebound r = simulate(target, e, mu, vt);
    const Rebound ref = reference(target, mu, vt);
    // The curve of the model: rebound slip and spin within 0.3 % of the incident slip.
    EXPECT_NEAR(r.slip / vt, ref.slip / vt, 3e-3);
    EXPECT_NEAR(r.omega_i * kR / vt, ref.omega_i * kR / vt, 3e-3);
    EXPECT_NEAR(r.vn / kVn, 1.0, 1e-3);
    // Coulomb bounds the spin by the sliding value everywhere.
    EXPECT_LE(r.omega_i, sliding_spin * 1.001);
    if (k >= 0.95) {
      // Gross slip throughout, also a little below the rigid-body threshold (Maw et al.): the
      // spin is the sliding value and the slip lies on the sliding line (reversed below 1).
      EXPECT_NEAR(r.omega_i / sliding_spin, 1.0, 0.01);
      EXPECT_NEAR(r.slip / vt, 1.0 - 1.0 / k, 0.01);
    } else {
      // Slip stops during the impact: less spin than sliding would give.
      EXPECT_LT(r.omega_i, 0.99 * sliding_spin);
    }
    if (k < 1.0 && k >= 0.3) {
      EXPECT_LT(r.slip, 0.0) << "slip reversed at rebound";
    }
    if (k <= 0.002) {
      // Sticking limit: spin bounded by the rolling value; the contact point recoils forward.
      EXPECT_LE(r.omega_i * kR, 5.0 / 7.0 * vt);
      EXPECT_GT(r.slip, 0.9 * vt);
    }
    EXPECT_LE(r.omega_i * kR, 10.0 / 7.0 * vt) << "energy bound";
    EXPECT_LE(r.ke_ratio, 1.0 + 1e-12);
    EXPECT_LT(r.energy_rise, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(WallAndSphere, ObliqueTransition,
                         ::testing::Values(Target::kWall, Target::kSphere));

}  // namespace
}  // namespace clod
