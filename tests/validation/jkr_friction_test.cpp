// The normal load that bounds friction and rolling in a classic JKR contact.
//
// EDEM's Hertz-Mindlin with JKR takes the positive repulsive part of the JKR force,
//   L = 4 E* a^3 / (3 R*)        (a = JKR contact radius on the stable branch),
// LAMMPS' granular jkr takes L = |F + 6 pi gamma R*|. Closed forms that tell them apart:
//   zero net force (a^3 = 9 pi gamma R*^2 / E*):   EDEM 12 pi gamma R*,   LAMMPS 6 pi gamma R*
//   touching, delta = 0 (a^3 = 4 pi gamma R*^2 / E*): EDEM 16/3 pi gamma R*, LAMMPS 10/3 pi gamma
//   R* in the gap a stays positive down to delta_c, so EDEM's load does too (0.424 pi gamma R* at
//   delta_c, where the stable root is a = 0.99992 (gamma R*^2/E*)^(1/3)); at the maximum tension
//   (a^3 = 9/4 pi gamma R*^2 / E*) both give 3 pi gamma R*.
// In motion: a soil sphere resting on steel under gravity sits at F_JKR(a) = m g; sliding, it
// decelerates at mu L / m; rolling without slip against a constant rolling torque mu_r L R_c it
// decelerates at mu_r L R_c^2 / (I + m R_c^2) and stops after v0^2 / (2 v'). Each is checked within
// 1 % on a plane wall and on a triangle mesh; the LAMMPS load misses by 40-50 %.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/contact_law.hpp"
#include "support/two_body.hpp"

namespace clod {
namespace {

constexpr double kGamma = 0.14;  // J/m^2, the study's X7
constexpr double kR = 1e-3, kG = 9.81, kDt = 1e-5;

Interaction cohesive(double mu, double mu_r, std::optional<FrictionLoad> load = std::nullopt) {
  Interaction in;
  in.restitution = 0.5;
  in.static_friction = mu;
  in.rolling_friction = mu_r;
  in.surface_energy = kGamma;
  in.friction_load = load;
  return in;
}

/// Sliding at gross slip in one step: a huge tangential velocity saturates the spring at once,
/// so |F_t| = mu L.
double sliding_force(const PairParams& p, double overlap, double r_eff) {
  ContactInput c;
  c.normal = {0, 0, 1};
  c.overlap = overlap;
  c.r_eff = r_eff;
  c.m_eff = 1e-6;
  c.arm_i = c.arm_j = 2 * r_eff;
  c.v_rel = {10.0, 0, 0};
  ContactHistory h;
  const ContactOutput out = evaluate_contact(p, c, h, 1e-5);
  EXPECT_TRUE(out.active);
  return std::hypot(out.force.x, out.force.y);
}

/// Overlap of a JKR contact of radius a (Eq. 4).
double overlap_of(double a, const PairParams& p, double r_eff) {
  return jkr_overlap_of_radius(a, r_eff, p.e_star, p.surface_energy);
}

TEST(JkrFrictionLoad, EdemLoadIsTheRepulsivePartAtZeroForceAtTouchAndInTheGap) {
  const Material soil = test::soil();
  const double mu = 0.49, r_eff = 0.5 * kR;
  const PairParams edem = make_pair_params(soil, soil, cohesive(mu, 0.0));
  const PairParams lammps = make_pair_params(soil, soil, cohesive(mu, 0.0, FrictionLoad::kLammps));
  EXPECT_EQ(edem.friction_load, FrictionLoad::kEdem) << "EDEM's load is the default";
  const double pgr = M_PI * kGamma * r_eff;
  const double e = edem.e_star;

  // Zero net normal force.
  const double a0 = std::cbrt(9 * M_PI * kGamma * r_eff * r_eff / e);
  const double d0 = overlap_of(a0, edem, r_eff);
  EXPECT_NEAR(sliding_force(edem, d0, r_eff) / (mu * 12 * pgr), 1.0, 1e-9);
  EXPECT_NEAR(sliding_force(lammps, d0, r_eff) / (mu * 6 * pgr), 1.0, 1e-9);

  // Just touching: delta = 0.
  EXPECT_NEAR(sliding_force(edem, 0.0, r_eff) / (mu * 16.0 / 3.0 * pgr), 1.0, 1e-9);
  EXPECT_NEAR(sliding_force(lammps, 0.0, r_eff) / (mu * 10.0 / 3.0 * pgr), 1.0, 1e-9);

  // In the gap, at the maximum tension: both loads are 3 pi gamma R*.
  const double a_t = std::cbrt(2.25 * M_PI * kGamma * r_eff * r_eff / e);
  const double d_t = overlap_of(a_t, edem, r_eff);
  ASSERT_LT(d_t, 0.0);
  EXPECT_NEAR(sliding_force(edem, d_t, r_eff) / (mu * 3 * pgr), 1.0, 1e-7);

  // Near the end of the range, at delta_c (Eq. 5-6), the stable-branch radius is
  // 0.99992 (gamma R*^2 / E*)^(1/3) (not Eq. 6's a_c = 0.846, which lies on the unstable branch),
  // so EDEM's load falls to 0.4243 pi gamma R*; LAMMPS' stays above 4 pi gamma R*.
  const double d_c = 0.99999 * jkr_critical_overlap(r_eff, e, kGamma);
  const double a_near = jkr_contact_radius(d_c, r_eff, e, kGamma);
  EXPECT_NEAR(a_near / std::cbrt(kGamma * r_eff * r_eff / e), 0.99992, 0.01);
  EXPECT_NEAR(sliding_force(edem, d_c, r_eff) / (mu * 4 * e * std::pow(a_near, 3) / (3 * r_eff)),
              1.0, 1e-9);
  EXPECT_NEAR(sliding_force(edem, d_c, r_eff) / (mu * pgr), 0.4243, 0.015);
  EXPECT_GT(sliding_force(lammps, d_c, r_eff), mu * 4 * pgr);
}

TEST(JkrFrictionLoad, RollingTorqueTakesTheFrictionLoadUnlessToldOtherwise) {
  const Material soil = test::soil();
  const double mu_r = 0.26, r_eff = 0.5 * kR;
  Interaction in = cohesive(0.49, mu_r);
  const PairParams same = make_pair_params(soil, soil, in);
  in.rolling_load = FrictionLoad::kLammps;
  const PairParams split = make_pair_params(soil, soil, in);
  EXPECT_EQ(same.rolling_load, FrictionLoad::kEdem);
  const double a0 = std::cbrt(9 * M_PI * kGamma * r_eff * r_eff / same.e_star);
  ContactInput c;
  c.normal = {0, 0, 1};
  c.overlap = overlap_of(a0, same, r_eff);
  c.r_eff = r_eff;
  c.m_eff = 1e-6;
  c.arm_i = c.arm_j = kR;
  c.omega_i = {0, 3.0, 0};
  const double pgr = M_PI * kGamma * r_eff;
  ContactHistory h1, h2;
  EXPECT_NEAR(-evaluate_contact(same, c, h1, 1e-5).torque_i.y / (mu_r * 12 * pgr * kR), 1.0, 1e-9);
  EXPECT_NEAR(-evaluate_contact(split, c, h2, 1e-5).torque_i.y / (mu_r * 6 * pgr * kR), 1.0, 1e-9);
}

TEST(JkrFrictionLoad, NetLoadIsTheJkrForceItself) {
  // rolling_load / friction_load: net takes |F_JKR|: zero at zero net force, 8/3 pi gamma R* at
  // touch (16/3 repulsive - 8 adhesive), 3 pi gamma R* at the maximum tension.
  const Material soil = test::soil();
  const double mu = 0.49, r_eff = 0.5 * kR;
  const PairParams net = make_pair_params(soil, soil, cohesive(mu, 0.0, FrictionLoad::kNet));
  const double pgr = M_PI * kGamma * r_eff;
  const double a0 = std::cbrt(9 * M_PI * kGamma * r_eff * r_eff / net.e_star);
  EXPECT_LT(sliding_force(net, overlap_of(a0, net, r_eff), r_eff), 1e-9 * mu * pgr);
  EXPECT_NEAR(sliding_force(net, 0.0, r_eff) / (mu * 8.0 / 3.0 * pgr), 1.0, 1e-9);
  const double a_t = std::cbrt(2.25 * M_PI * kGamma * r_eff * r_eff / net.e_star);
  EXPECT_NEAR(sliding_force(net, overlap_of(a_t, net, r_eff), r_eff) / (mu * 3 * pgr), 1.0, 1e-7);
}

TEST(JkrFrictionLoad, WithoutGapFrictionAContactInTheGapHasOnlyItsNormalForce) {
  const Material soil = test::soil();
  const double r_eff = 0.5 * kR;
  Interaction in = cohesive(0.49, 0.26);
  in.gap_friction = false;
  const PairParams p = make_pair_params(soil, soil, in);
  const double a_t = std::cbrt(2.25 * M_PI * kGamma * r_eff * r_eff / p.e_star);
  ContactInput c;
  c.normal = {0, 0, 1};
  c.overlap = overlap_of(a_t, p, r_eff);  // in the gap, at the maximum tension
  c.r_eff = r_eff;
  c.m_eff = 1e-6;
  c.arm_i = c.arm_j = kR;
  c.v_rel = {10.0, 0, 0};
  c.omega_i = {0, 3.0, 0};
  ContactHistory h;
  h.tangential = {1e-6, 0, 0};
  const ContactOutput gap = evaluate_contact(p, c, h, 1e-5);
  EXPECT_TRUE(gap.active);
  EXPECT_NEAR(gap.force.z / (-3 * M_PI * kGamma * r_eff), 1.0, 1e-6) << "still attracts";
  EXPECT_EQ(gap.force.x, 0.0);
  EXPECT_EQ(norm(gap.torque_i), 0.0);
  EXPECT_EQ(norm(h.tangential), 0.0) << "the spring is forgotten in the gap";
  // Overlapping again, friction is back at EDEM's load (16/3 pi gamma R* at delta = 0).
  c.overlap = 0.0;
  EXPECT_NEAR(std::hypot(evaluate_contact(p, c, h, 1e-5).force.x, 0.0) /
                  (0.49 * 16.0 / 3.0 * M_PI * kGamma * r_eff),
              1.0, 1e-9);
}

TEST(JkrFrictionLoad, HystereticJkrKeepsLammpsLoad) {
  Interaction in = cohesive(0.5, 0.0);
  in.cohesion = CohesionModel::kJkrHysteretic;
  EXPECT_EQ(make_pair_params(test::soil(), test::steel(), in).friction_load, FrictionLoad::kLammps);
}

/// Contact radius of a soil sphere resting on steel under its weight: F_JKR(a) = m g on the
/// stable branch (bisection above the maximum-tension radius).
double resting_contact_radius(const PairParams& p, double r, double weight) {
  double lo = std::cbrt(2.25 * M_PI * kGamma * r * r / p.e_star), hi = 0.5 * r;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (jkr_force_of_radius(mid, r, p.e_star, kGamma) < weight ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MeshBody steel_plane() {
  MeshBody b;
  b.name = "plate";
  b.local.vertices = {{-0.1, -0.1, 0}, {0.1, -0.1, 0}, {0.1, 0.1, 0}, {-0.1, 0.1, 0}};
  b.local.triangles = {{0, 1, 2}, {0, 2, 3}};
  b.material = 1;
  return b;
}

struct Resting {
  std::unique_ptr<Simulation> sim;
  double load = 0.0;     // EDEM load at rest (N)
  double mass = 0.0;     // kg
  double contact = 0.0;  // centre-to-contact distance R - delta (m)
};

/// A soil sphere at rest on steel (a plane wall or a two-triangle mesh), at its JKR equilibrium.
Resting resting_sphere(bool mesh, const Interaction& in, Vec3 v, double spin) {
  const Material soil = test::soil(), steel = test::steel();
  std::vector<PlaneWall> walls;
  if (!mesh) walls.push_back({{0, 0, 0}, {0, 0, 1}, 1, 0, {}});
  Resting r;
  r.sim = test::make_simulation({soil, steel}, in, walls, kDt, {0, 0, -kG});
  if (mesh) r.sim->add_mesh(steel_plane());
  const PairParams& p = r.sim->materials().pair(0, 1);
  r.mass = test::sphere_mass(soil.density, kR);
  const double a = resting_contact_radius(p, kR, r.mass * kG);
  const double delta = overlap_of(a, p, kR);
  r.load = 4 * p.e_star * a * a * a / (3 * kR);
  r.contact = kR - delta;
  r.sim->add_particle(test::sphere({0, 0, kR - delta}, kR, v, {0, spin, 0}));
  return r;
}

void run_until(Simulation& sim, double t) {
  while (sim.time() < t - 0.5 * kDt) sim.step();
}

class CohesiveSphere : public ::testing::TestWithParam<bool> {};

TEST_P(CohesiveSphere, SlidesAtMuTimesTheRepulsiveLoad) {
  const double mu = 0.1, v0 = 1.0;
  Resting r = resting_sphere(GetParam(), cohesive(mu, 0.0), {v0, 0, 0}, 0.0);
  // The cohesive load is many times the weight (12 pi gamma R* / m g ~ 50): the test would not
  // see a load error otherwise.
  ASSERT_GT(r.load / (r.mass * kG), 20.0);
  const double decel = mu * r.load / r.mass;
  const double slide_end = 2 * v0 / (7 * decel);  // sliding stops when v = R w
  run_until(*r.sim, 0.15 * slide_end);
  const double v1 = r.sim->particles().velocity[0].x, t1 = r.sim->time();
  run_until(*r.sim, 0.8 * slide_end);
  const double v2 = r.sim->particles().velocity[0].x, t2 = r.sim->time();
  EXPECT_NEAR((v1 - v2) / (t2 - t1) / decel, 1.0, 0.01);
  // The normal balance holds while it slides: the sphere neither lifts nor sinks.
  EXPECT_NEAR(r.sim->particles().force[0].z / (r.mass * kG), 1.0, 0.02);
}

TEST_P(CohesiveSphere, RollsToRestAgainstTheRepulsiveLoad) {
  const double mu_r = 0.15, v0 = 0.5;
  Resting r = resting_sphere(GetParam(), cohesive(0.46, mu_r), {v0, 0, 0}, 0.0);
  r.sim->particles().angular_velocity[0] = {0, v0 / r.contact, 0};
  const double inertia = 0.4 * r.mass * kR * kR;
  const double rc = r.contact;
  const double decel = mu_r * r.load * rc * rc / (inertia + r.mass * rc * rc);
  const double stop = v0 / decel;
  run_until(*r.sim, 0.1 * stop);
  const double v1 = r.sim->particles().velocity[0].x, t1 = r.sim->time();
  run_until(*r.sim, 0.8 * stop);
  const double v2 = r.sim->particles().velocity[0].x, t2 = r.sim->time();
  EXPECT_NEAR((v1 - v2) / (t2 - t1) / decel, 1.0, 0.01);
  run_until(*r.sim, 1.3 * stop);
  EXPECT_NEAR(r.sim->particles().position[0].x / (v0 * v0 / (2 * decel)), 1.0, 0.02);
  EXPECT_LT(std::fabs(r.sim->particles().velocity[0].x), 0.01 * v0) << "still rolling";
}

INSTANTIATE_TEST_SUITE_P(WallAndMesh, CohesiveSphere, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) {
                           return p.param ? std::string("Mesh") : std::string("Wall");
                         });

}  // namespace
}  // namespace clod
