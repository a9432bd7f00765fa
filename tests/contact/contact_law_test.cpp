// The composed contact law on single contacts: Hertz values, tangential history handling,
// Coulomb truncation, torques and the rolling sub-models.
#include "contact/contact_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "contact/material_table.hpp"

namespace clod {
namespace {

const Material kGlass{"glass", 2500.0, 2.6e10, 0.25};

PairParams glass_pair(double mu, double mu_r, RollingModel rolling, double e = 0.5) {
  Interaction in;
  in.restitution = e;
  in.static_friction = mu;
  in.rolling_friction = mu_r;
  in.rolling = rolling;
  return make_pair_params(kGlass, kGlass, in);
}

ContactInput resting(double overlap) {
  ContactInput c;
  c.normal = {0, 0, 1};
  c.overlap = overlap;
  c.r_eff = 2.5e-3;
  c.m_eff = 6.5e-4;
  c.arm_i = c.arm_j = 5e-3 - overlap / 2;
  c.rolling_inertia = 1e-8;
  return c;
}

TEST(ContactLaw, HertzNormalForceAtRest) {
  const PairParams p = glass_pair(0.3, 0.0, RollingModel::kNone);
  ContactHistory h;
  const double delta = 1e-6;
  const ContactOutput out = evaluate_contact(p, resting(delta), h, 1e-7);
  EXPECT_TRUE(out.active);
  EXPECT_NEAR(out.force.z / (4.0 / 3.0 * p.e_star * std::sqrt(2.5e-3) * std::pow(delta, 1.5)), 1.0,
              1e-12);
  EXPECT_EQ(out.force.x, 0.0);
  ContactHistory apart;
  EXPECT_FALSE(evaluate_contact(p, resting(-1e-9), apart, 1e-7).active);
}

TEST(ContactLaw, TangentialHistoryIsRotatedIntoTheNewPlaneKeepingItsLength) {
  const Vec3 xi{1e-7, 0, 3e-8};
  const Vec3 n = normalized_or_zero(Vec3{0.1, 0, 1});
  const Vec3 r = rotate_into_tangent_plane(xi, n);
  EXPECT_NEAR(dot(r, n), 0.0, 1e-22);
  EXPECT_NEAR(norm(r), norm(xi), 1e-20);
}

TEST(ContactLaw, StuckSpringFollowsARotatingNormal) {
  // A stuck contact whose normal turns by 20 degrees: the history is rotated into the new
  // tangent plane, so the tangential force stays tangential and keeps its magnitude.
  const PairParams p = glass_pair(0.9, 0.0, RollingModel::kNone, 1.0);
  ContactHistory h;
  ContactInput c = resting(1e-6);
  c.v_rel = {1e-3, 0, 0};
  for (int k = 0; k < 10; ++k) evaluate_contact(p, c, h, 1e-7);
  const double angle = 20.0 * M_PI / 180.0;
  c.normal = {std::sin(angle), 0, std::cos(angle)};
  c.v_rel = {};
  const ContactOutput out = evaluate_contact(p, c, h, 1e-7);
  const Vec3 tangential = out.force - dot(out.force, c.normal) * c.normal;
  const double s_t = 8.0 * p.g_star * std::sqrt(2.5e-3 * 1e-6);
  EXPECT_NEAR(norm(tangential) / (s_t * 10 * 1e-3 * 1e-7), 1.0, 1e-9);
  EXPECT_NEAR(dot(h.tangential, c.normal), 0.0, 1e-20);
  EXPECT_LT(tangential.x, 0.0);
}

TEST(ContactLaw, CoulombLimitTruncatesTheSpring) {
  const PairParams p = glass_pair(0.3, 0.0, RollingModel::kNone);
  ContactHistory h;
  ContactInput c = resting(1e-6);
  c.v_rel = {0.05, 0, 0};
  ContactOutput out;
  for (int k = 0; k < 200; ++k) out = evaluate_contact(p, c, h, 1e-7);
  const double normal = out.force.z;
  EXPECT_NEAR(-out.force.x / (0.3 * normal), 1.0, 1e-9) << "sliding: |F_t| = mu F_n";
  // Sliding: the spring holds exactly the limited force.
  const double s_t = 8.0 * p.g_star * std::sqrt(2.5e-3 * 1e-6);
  const double eta_t = damping_coefficient(p.beta, s_t, 6.5e-4);
  EXPECT_NEAR(-s_t * h.tangential.x, out.force.x, 1e-12);
  (void)eta_t;
}

TEST(ContactLaw, StickingSpringGrowsLinearlyWithDisplacement) {
  const PairParams p = glass_pair(0.9, 0.0, RollingModel::kNone, 1.0);  // no damping
  ContactHistory h;
  ContactInput c = resting(1e-6);
  c.v_rel = {1e-3, 0, 0};
  ContactOutput out;
  for (int k = 0; k < 10; ++k) out = evaluate_contact(p, c, h, 1e-7);
  const double s_t = 8.0 * p.g_star * std::sqrt(2.5e-3 * 1e-6);
  EXPECT_NEAR(out.force.x / (-s_t * 10 * 1e-3 * 1e-7), 1.0, 1e-9);
  // Torques: tau_i = -arm_i n x F_t, the same on j (arm_j n x -F_t seen from j's side).
  EXPECT_NEAR(out.torque_i.y, -c.arm_i * out.force.x, 1e-15);
  EXPECT_NEAR(out.torque_j.y, -c.arm_j * out.force.x, 1e-15);
}

TEST(ContactLaw, EdemRollingTorqueOpposesEachParticlesSpin) {
  const PairParams p = glass_pair(0.3, 0.2, RollingModel::kConstantTorqueEdem);
  ContactHistory h;
  ContactInput c = resting(1e-6);
  c.omega_i = {0, 5.0, 0};
  c.omega_j = {0, 0, 0};
  const ContactOutput out = evaluate_contact(p, c, h, 1e-7);
  EXPECT_NEAR(out.torque_i.y / (-0.2 * out.force.z * c.arm_i), 1.0, 1e-9);
  EXPECT_EQ(out.torque_j.y, 0.0) << "j does not spin: EDEM applies no torque to it";
}

TEST(ContactLaw, RelativeRollingTorqueUsesEffectiveRadiusAndActsOnBoth) {
  const PairParams p = glass_pair(0.3, 0.2, RollingModel::kConstantTorqueRelative);
  ContactHistory h;
  ContactInput c = resting(1e-6);
  c.omega_i = {0, 5.0, 0};
  const ContactOutput out = evaluate_contact(p, c, h, 1e-7);
  EXPECT_NEAR(out.torque_i.y / (-0.2 * out.force.z * c.r_eff), 1.0, 1e-9);
  EXPECT_NEAR(out.torque_j.y, -out.torque_i.y, 1e-18);
}

TEST(ContactLaw, EpsdSpringSaturatesAtTheRollingLimit) {
  const PairParams p = glass_pair(0.3, 0.2, RollingModel::kEpsd);
  ContactHistory h;
  ContactInput c = resting(1e-6);
  c.omega_i = {0, 50.0, 0};
  ContactOutput out;
  for (int k = 0; k < 5000; ++k) out = evaluate_contact(p, c, h, 1e-7);
  EXPECT_NEAR(out.torque_i.y / (-0.2 * c.r_eff * out.force.z), 1.0, 1e-9);
  EXPECT_NEAR(out.torque_j.y, -out.torque_i.y, 1e-18);
}

TEST(ContactLaw, SwappedHistoryNegatesVectorsOnly) {
  const ContactHistory h{{1, 2, 3}, {4, 5, 6}, 1.0};
  const ContactHistory s = swapped(h);
  EXPECT_EQ(s.tangential, (Vec3{-1, -2, -3}));
  EXPECT_EQ(s.rolling, (Vec3{-4, -5, -6}));
  EXPECT_EQ(s.bonded, 1.0);
}

}  // namespace
}  // namespace clod
