// Oblique impact of a solid sphere on a plane wall and of two equal spheres, against impulse
// theory and against the continuum equations of the Hertz-Mindlin (no-slip) model.
//
// Impulse theory with Coulomb friction acting through the whole impact ("gross sliding"): the
// normal impulse is J_n = m* (1 + e) v_n and the tangential one J_t = mu J_n, so for a sphere on
// a wall (I = 2/5 m R^2)
//   |dv_t| = mu (1 + e) v_n,   omega R = (5/2) mu (1 + e) v_n,
// and for two equal spheres (m* = m/2) the relative tangential velocity changes by the same
// mu (1 + e) v_n while each sphere spins up to omega R = (5/4) mu (1 + e) v_n. In both cases the
// contact point's slip changes by (7/2) mu (1 + e) v_n, so rigid-body theory ends gross sliding at
//   v_t / v_n = (7/2) mu (1 + e),
// below which a rigid sphere would leave rolling, omega R = (5/7) v_t (Brach 1991, J. Appl. Mech.
// 58, 1049; Stronge, Impact Mechanics, 2000).
//
// With tangential elasticity (Mindlin 1949) the picture changes, as Maw, Barber & Fawcett (1976,
// Wear 38, 101; 1981, J. Lubr. Technol. 103, 74) showed with the normalised angles
// Psi = kappa v_slip / (mu v_n), kappa = S_t / S_n = 4 G* / E* (2(1-nu)/(2-nu) for one material):
// gross slip lasts through the impact a little below the rigid-body threshold; just below it the
// slip is reversed at rebound (the sliding line Psi2 = Psi1 - 4 chi, chi = (1 + m R^2/I) kappa/2,
// carried below zero); once slip stops, sphere and tangential spring act as a non-linear
// oscillator whose phase at rebound sets the sign of the final slip (Thornton & Yin 1991, Powder
// Technol. 65, 153; Di Renzo & Di Maio 2004, Chem. Eng. Sci. 59, 525, who ran this Hertz-Mindlin
// no-slip model against Maw's curves). Maw's curves come from a partial-slip theory this model
// does not contain, so for numbers the test integrates the model's own continuum equations
// (elastic, e = 1) with RK4 at 20 000 steps per impact:
//   delta'' = -F_n (1/m_i + 1/m_j),   F_n = 4/3 E* a^3 / R*,   a = sqrt(R* delta)
//   xi' = u = V - (l_i w_i + l_j w_j),   F_t = -8 G* a xi, |F_t| <= mu F_n (xi follows the limit)
//   V' = F_t (1/m_i + 1/m_j),   I w_i' = -l_i F_t,   I w_j' = -l_j F_t
// with l the centre-to-contact-point distance (R - delta on a wall, R - delta/2 for a pair: it
// moves the sticking-limit recoil by 1.5e-3 v_t at v_n = 0.5 m/s), and compares rebound slip,
// rebound spin and peak spin along the whole curve within 0.2 % of v_t. Measured here (glass on
// steel, kappa = 0.848; glass on glass, kappa = 0.857): the slip is reversed for 0.3 <= k < 1
// (k = (v_t / v_n) / threshold) with a rebound spin above the rolling value (1.34x at k = 0.5;
// the rolling value is (5/7) v_t / R on the wall, (5/14) v_t / R for each sphere of the pair);
// in the sticking limit the tangential oscillation nearly completes a period, so the contact
// point leaves moving forward (0.989 v_t on the wall, 0.9998 v_t for the pair) and the spin stays
// below the rolling value (1.1 % of it on the wall). Energy conservation of the slip motion
// bounds the rebound spin by twice the rolling value (a fully reversed slip).
//
// Choices: mu = 0.1 and v_n = 0.1 m/s keep the line of centres of the free pair from turning
// during the impact (the turn, ~ (v_t/v_n) v_n t_c / R, adds a centrifugal term of order
// v_t^2 t_c / (2R) to the normal velocity, 3 % at mu = 0.3 and v_n = 0.5 m/s); the pair is
// measured along its final line of centres. dt = 5 ns (9600 steps per impact): the contact's
// first step gives the spring a full v_t dt, an O(dt) error (1.8e-3 v_t at dt = 20 ns).
//
// Energy: friction only takes energy, so the rebound kinetic energy is below the incident one,
// and during the impact kinetic + Hertz elastic energy (a lower bound of the total, which also
// holds the tangential spring) must not exceed the incident kinetic energy. The second check is
// a check on the tangential law: a spring on the total displacement, F_t = -S_t(a) xi, gains
// energy at the rate 1/2 (dS_t/dt) |xi|^2 while the contact stiffens with xi != 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "support/two_body.hpp"

namespace clod {
namespace {

constexpr double kR = 5e-3;    // m
constexpr double kVn = 0.1;    // m/s, normal approach speed
constexpr double kDt = 5e-9;   // s, about 9600 steps per impact (t_c = 48 us)
constexpr double kGap = 1e-9;  // m, initial gap

enum class Target { kWall, kSphere };

/// Rebound state in the plane of incidence: x tangential, z normal, spins about y.
struct Rebound {
  double vt = 0.0;           ///< relative tangential velocity of the centres (i relative to j)
  double vn = 0.0;           ///< normal separation speed
  double omega_i = 0.0;      ///< spin of the incident sphere (the upper one)
  double omega_j = 0.0;      ///< spin of the target sphere (0 for the wall)
  double slip = 0.0;         ///< tangential velocity of the contact point of i relative to j
  double omega_peak = 0.0;   ///< largest spin of i during the impact
  double ke_ratio = 0.0;     ///< kinetic energy after / before
  double energy_rise = 0.0;  ///< max over the impact of (KE + Hertz energy) / KE_0 - 1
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
    out.omega_peak = std::max(out.omega_peak, sim->particles().angular_velocity[slot(0)].y);
    const bool active =
        target == Target::kWall ? sim->active_wall_contacts() > 0 : sim->active_pair_contacts() > 0;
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
  // Two free spheres pass each other: measure along the final line of centres and its tangent.
  Vec3 n{0, 0, 1};
  if (target == Target::kSphere) n = normalized_or_zero(p.position[i] - p.position[slot(1)]);
  const Vec3 t{n.z, 0, -n.x};
  out.vt = dot(p.velocity[i] - vj, t);
  out.vn = dot(p.velocity[i] - vj, n);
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
  double omega_peak = 0.0;
  for (int step = 0; step < 40000; ++step) {
    double k[4][6], tmp[6], next[6];
    rhs(y, k[0]);
    for (int c = 0; c < 6; ++c) tmp[c] = y[c] + 0.5 * h * k[0][c];
    rhs(tmp, k[1]);
    for (int c = 0; c < 6; ++c) tmp[c] = y[c] + 0.5 * h * k[1][c];
    rhs(tmp, k[2]);
    for (int c = 0; c < 6; ++c) tmp[c] = y[c] + h * k[2][c];
    rhs(tmp, k[3]);
    for (int c = 0; c < 6; ++c)
      next[c] = y[c] + h / 6.0 * (k[0][c] + 2 * k[1][c] + 2 * k[2][c] + k[3][c]);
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
    omega_peak = std::max(omega_peak, y[3]);
  }
  Rebound out;
  out.omega_peak = omega_peak;
  out.vn = -y[1];
  out.vt = y[2];
  out.omega_i = y[3];
  out.omega_j = y[4];
  out.slip = y[2] - kR * (y[3] + y[4]);
  return out;
}

// Sliding threshold of rigid-body theory, v_t / v_n.
double sliding_threshold(double e, double mu) {
  return 3.5 * mu * (1.0 + e);
}

const char* name(Target target) {
  return target == Target::kWall ? "Wall" : "Sphere";
}

struct GrossSliding {
  Target target;
  double e;
};

class ObliqueGrossSliding : public ::testing::TestWithParam<GrossSliding> {};

TEST_P(ObliqueGrossSliding, ImpulseTheoryWithinOnePercent) {
  const auto [target, e] = GetParam();
  const double mu = 0.1;
  const double vt = 2.0 * sliding_threshold(e, mu) * kVn;  // slides through the whole impact
  const Rebound r = simulate(target, e, mu, vt);
  const double impulse = mu * (1.0 + e) * kVn;  // |dv_t| = mu J_n / m*
  const double spin = (target == Target::kWall ? 2.5 : 1.25) * impulse / kR;
  EXPECT_NEAR(r.vn / (e * kVn), 1.0, 0.01) << "normal restitution";
  EXPECT_NEAR((vt - r.vt) / impulse, 1.0, 0.01) << "tangential velocity change";
  EXPECT_NEAR(r.omega_i / spin, 1.0, 0.01) << "rebound spin of the incident sphere";
  if (target == Target::kSphere) {
    EXPECT_NEAR(r.omega_j / spin, 1.0, 0.01) << "rebound spin of the target sphere";
  }
  // Still sliding forward at rebound, by what impulse theory leaves: v_t - (7/2) mu (1+e) v_n.
  EXPECT_NEAR(r.slip / (vt - 3.5 * impulse), 1.0, 0.01) << "rebound slip";
  // Friction only takes energy.
  EXPECT_LT(r.ke_ratio, 1.0);
  EXPECT_LE(r.energy_rise, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    WallAndSphere, ObliqueGrossSliding,
    ::testing::Values(GrossSliding{Target::kWall, 0.2}, GrossSliding{Target::kWall, 0.5},
                      GrossSliding{Target::kWall, 0.9}, GrossSliding{Target::kWall, 1.0},
                      GrossSliding{Target::kSphere, 0.2}, GrossSliding{Target::kSphere, 0.5},
                      GrossSliding{Target::kSphere, 1.0}),
    [](const ::testing::TestParamInfo<GrossSliding>& p) {
      return std::string(name(p.param.target)) + "E" +
             std::to_string(static_cast<int>(std::lround(p.param.e * 10)));
    });

// Elastic impacts (e = 1, mu = 0.1) over the whole range of incidence, v_t / v_n = k * 7 mu.
constexpr double kMu = 0.1;
const double kIncidence[] = {1.1, 0.95, 0.7, 0.5, 0.3, 0.1, 0.002};

class ObliqueTransition : public ::testing::TestWithParam<Target> {};

TEST_P(ObliqueTransition, SlidingBoundaryReversalAndStickingAgainstTheModelEquations) {
  const Target target = GetParam();
  const double threshold = sliding_threshold(1.0, kMu);
  const bool wall = target == Target::kWall;
  const double sliding_spin = (wall ? 2.5 : 1.25) * kMu * 2.0 * kVn / kR;
  for (double k : kIncidence) {
    SCOPED_TRACE("v_t / v_n = " + std::to_string(k) + " x (7/2) mu (1 + e)");
    const double vt = k * threshold * kVn;
    const Rebound r = simulate(target, 1.0, kMu, vt);
    const Rebound ref = reference(target, kMu, vt);
    const double rolling_spin = (wall ? 5.0 / 7.0 : 5.0 / 14.0) * vt / kR;
    // The model's curve: rebound slip, rebound spin and peak spin within 0.2 % of v_t (/R).
    EXPECT_NEAR(r.slip / vt, ref.slip / vt, 2e-3) << "rebound slip";
    EXPECT_NEAR(r.omega_i * kR / vt, ref.omega_i * kR / vt, 2e-3) << "rebound spin";
    EXPECT_NEAR(r.omega_peak * kR / vt, ref.omega_peak * kR / vt, 2e-3) << "peak spin";
    EXPECT_NEAR(r.vn / kVn, 1.0, 1e-3);
    // Coulomb bounds the spin by the sliding value everywhere.
    EXPECT_LE(r.omega_i, sliding_spin * 1.001);
    if (k >= 0.95) {
      // Gross slip throughout, also a little below the rigid-body threshold (Maw et al.): the
      // spin is the sliding value and the slip lies on the sliding line, reversed below k = 1.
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
      // Sticking limit: the spin stays below the rolling value, the contact point recoils forward.
      EXPECT_LE(r.omega_i, rolling_spin);
      EXPECT_GT(r.slip, 0.9 * vt);
    }
    EXPECT_LE(r.omega_i, 2.0 * rolling_spin) << "energy bound";
    EXPECT_LE(r.ke_ratio, 1.0 + 1e-12) << "rebound energy above the incident energy";
  }
}

// No energy appears during the impact either: kinetic plus Hertz elastic energy stays below the
// incident kinetic energy at every step (the tangential spring's energy would only add to it).
// EDEM's no-slip law applies the current stiffness to the whole accumulated displacement,
// F_t = -S_t(a) xi, so it gains energy at (1/2)(dS_t/dt)|xi|^2 while the contact stiffens: the
// model's own equations (solved with RK4) put the transient rise at 0.160 of the incident
// tangential kinetic energy in the sticking range. The bound below allows that property of the
// model and no more; the energy after the impact must not exceed the incident one at all.
TEST_P(ObliqueTransition, EnergyRiseDuringTheImpactIsTheNoSlipModelsOwn) {
  const Target target = GetParam();
  for (double k : kIncidence) {
    SCOPED_TRACE("v_t / v_n = " + std::to_string(k) + " x (7/2) mu (1 + e)");
    const double vt = k * sliding_threshold(1.0, kMu) * kVn;
    const Rebound r = simulate(target, 1.0, kMu, vt);
    // As a fraction of the incident tangential kinetic energy m v_t^2 / 2.
    const double tangential_share = vt * vt / (vt * vt + kVn * kVn);
    EXPECT_LE(r.energy_rise / tangential_share, 0.17);
  }
}

INSTANTIATE_TEST_SUITE_P(WallAndSphere, ObliqueTransition,
                         ::testing::Values(Target::kWall, Target::kSphere),
                         [](const ::testing::TestParamInfo<Target>& p) {
                           return std::string(name(p.param));
                         });

}  // namespace
}  // namespace clod
