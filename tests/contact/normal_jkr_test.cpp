// JKR closed forms of the reference study's Eq. 3-7, and the contact law's force curve F(delta).
#include "contact/normal_jkr.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "contact/contact_law.hpp"
#include "contact/material_table.hpp"

namespace clod {
namespace {

// Soil of the reference study: G = 1 MPa, nu = 0.36, gamma = 0.14 J/m^2, R = 1 mm spheres.
constexpr double kGamma = 0.14;
const double kEStar = 2.0 * 1.0e6 * 1.36 / (2.0 * (1.0 - 0.36 * 0.36));
constexpr double kReff = 0.5e-3;
const double kUnit = std::cbrt(kGamma * kGamma * kReff / (kEStar * kEStar));  // (g^2 R/E^2)^(1/3)
const double kPi = M_PI;

TEST(JkrClosedForms, CriticalRadiusGivesPullOutForceAndCriticalOverlap) {
  const double a_c = jkr_critical_radius(kReff, kEStar, kGamma);
  // Eq. 7: F(a_c) = -3/2 pi gamma R*
  EXPECT_NEAR(jkr_force_of_radius(a_c, kReff, kEStar, kGamma) / (-1.5 * kPi * kGamma * kReff), 1.0,
              1e-12);
  // Eq. 5: delta_c = delta(a_c) = -2.5449 u
  EXPECT_NEAR(jkr_critical_overlap(kReff, kEStar, kGamma) / kUnit, -2.544925779, 1e-8);
  EXPECT_NEAR(kJkrCriticalGapFactor, 2.544925779, 1e-8);
}

TEST(JkrClosedForms, ContactRadiusInvertsEquationFour) {
  for (double x : {20.0, 5.0, 1.0, 0.1, 0.0, -0.5, -1.2285, -2.0, -2.5, -2.5449}) {
    const double a = jkr_contact_radius(x * kUnit, kReff, kEStar, kGamma);
    EXPECT_NEAR(jkr_overlap_of_radius(a, kReff, kEStar, kGamma) / kUnit, x, 1e-9)
        << "delta/u = " << x;
    // Stable branch: d delta / d a > 0, i.e. a^3 > pi gamma R*^2 / (4 E*).
    EXPECT_GT(a * a * a, kPi * kGamma * kReff * kReff / (4.0 * kEStar)) << x;
  }
}

// The pair loop refines the previous step's root by Newton's method and stops on an estimate of
// the error left (K h^2). Started from the root of a nearby overlap, it must land on the closed
// form's root to far better than the force needs; it must refuse (-1) rather than return a root
// of the unstable branch.
TEST(JkrClosedForms, NewtonRefinementFromThePreviousRootMatchesTheClosedForm) {
  const double p = kReff * std::sqrt(4.0 * kPi * kGamma / kEStar);
  for (double x : {20.0, 5.0, 1.0, 0.1, 0.0, -0.5, -1.2285, -2.0, -2.5}) {
    for (double change : {1e-6, 1e-4, 1e-2, -1e-2}) {
      const double q = kReff * x * kUnit;
      const double start = jkr_sqrt_contact_radius(p, kReff * (x + change) * kUnit);
      const double exact = jkr_sqrt_contact_radius(p, q);
      const double refined = jkr_refine_sqrt_contact_radius(start, p, q);
      ASSERT_GT(refined, 0.0) << "delta/u = " << x << ", change " << change;
      EXPECT_NEAR(refined / exact, 1.0, 1e-11) << "delta/u = " << x << ", change " << change;
    }
  }
  // From the unstable branch (d delta / d a < 0) it refuses.
  const double s_unstable =
      std::sqrt(0.3 * std::cbrt(kPi * kGamma * kReff * kReff / (4.0 * kEStar)));
  EXPECT_EQ(jkr_refine_sqrt_contact_radius(s_unstable, p, kReff * -2.0 * kUnit), -1.0);
}

TEST(JkrClosedForms, ZeroLoadMaximumTensionAndLargeOverlapLimit) {
  const double a0 = std::cbrt(9.0 * kPi * kGamma * kReff * kReff / kEStar);
  const double delta0 = jkr_overlap_of_radius(a0, kReff, kEStar, kGamma);
  const double a = jkr_contact_radius(delta0, kReff, kEStar, kGamma);
  EXPECT_NEAR(a / a0, 1.0, 1e-10);
  EXPECT_NEAR(jkr_force_of_radius(a, kReff, kEStar, kGamma) / (kPi * kGamma * kReff), 0.0, 1e-9);
  // Maximum tension 3 pi gamma R* at delta = -1.2285 u.
  const double a_t = jkr_contact_radius(-1.228459 * kUnit, kReff, kEStar, kGamma);
  EXPECT_NEAR(jkr_force_of_radius(a_t, kReff, kEStar, kGamma) / (-3.0 * kPi * kGamma * kReff), 1.0,
              1e-6);
  // Far into contact JKR tends to Hertz: the adhesive term shrinks relative to the elastic one.
  const double delta = 1000.0 * kUnit;
  const double hertz = 4.0 / 3.0 * kEStar * std::sqrt(kReff) * std::pow(delta, 1.5);
  const double jkr =
      jkr_force_of_radius(jkr_contact_radius(delta, kReff, kEStar, kGamma), kReff, kEStar, kGamma);
  EXPECT_NEAR(jkr / hertz, 1.0, 0.01);
  EXPECT_LT(jkr, hertz);
}

/// Force of the full contact law at a given overlap, particles at rest.
double law_force(const PairParams& p, double overlap, ContactHistory& h) {
  ContactInput c;
  c.normal = {0, 0, 1};
  c.overlap = overlap;
  c.r_eff = kReff;
  c.m_eff = 5e-6;
  c.arm_i = c.arm_j = 1e-3;
  return evaluate_contact(p, c, h, 1e-6).force.z;
}

PairParams soil_pair(CohesionModel model) {
  const Material soil{"soil", 2600.0, 1.0e6, 0.36};
  Interaction in;
  in.restitution = 0.5;
  in.static_friction = 0.5;
  in.surface_energy = kGamma;
  in.cohesion = model;
  return make_pair_params(soil, soil, in);
}

TEST(JkrContactLaw, ForceCurveOnSeparationMatchesTheory) {
  const PairParams p = soil_pair(CohesionModel::kJkr);
  EXPECT_NEAR(p.e_star / kEStar, 1.0, 1e-12);
  ContactHistory h;
  double min_force = 0.0, delta_at_min = 0.0, last_active = 0.0;
  for (double x = 10.0; x > -3.0; x -= 1e-4) {
    const double f = law_force(p, x * kUnit, h);
    if (f != 0.0 || x >= 0.0) last_active = x;
    if (f < min_force) {
      min_force = f;
      delta_at_min = x;
    }
  }
  EXPECT_NEAR(min_force / (-3.0 * kPi * kGamma * kReff), 1.0, 0.005);
  EXPECT_NEAR(delta_at_min / -1.2285, 1.0, 0.005);
  // Breaks at delta_c (Eq. 5), not before, not after.
  EXPECT_NEAR(last_active / -2.544925779, 1.0, 0.0005);
  // Zero-load overlap: F changes sign at delta_0.
  const double a0 = std::cbrt(9.0 * kPi * kGamma * kReff * kReff / kEStar);
  const double delta0 = jkr_overlap_of_radius(a0, kReff, kEStar, kGamma);
  EXPECT_GT(law_force(p, delta0 * 1.001, h), 0.0);
  EXPECT_LT(law_force(p, delta0 * 0.999, h), 0.0);
}

TEST(JkrContactLaw, ClassicModelAttractsOnApproachWithinDeltaC) {
  const PairParams p = soil_pair(CohesionModel::kJkr);
  ContactHistory fresh;
  EXPECT_EQ(law_force(p, -2.56 * kUnit, fresh), 0.0);
  EXPECT_LT(law_force(p, -2.54 * kUnit, fresh), 0.0);
}

TEST(JkrContactLaw, HysteresticModelFormsOnlyOnTouchingAndHoldsToDeltaC) {
  const PairParams p = soil_pair(CohesionModel::kJkrHysteretic);
  ContactHistory h;
  EXPECT_EQ(law_force(p, -1.0 * kUnit, h), 0.0) << "no attraction before touching";
  EXPECT_LT(law_force(p, 0.0, h), 0.0) << "attraction once touching";
  EXPECT_LT(law_force(p, -2.5 * kUnit, h), 0.0) << "held beyond contact";
  EXPECT_EQ(law_force(p, -2.56 * kUnit, h), 0.0) << "broken beyond delta_c";
  EXPECT_EQ(law_force(p, -1.0 * kUnit, h), 0.0) << "stays broken until touching again";
}

// Hysteretic JKR keeps its source's (LAMMPS') friction load |F + 6 pi gamma R*|; classic JKR's
// EDEM load is tested in validation/jkr_friction_test.cpp.
TEST(JkrContactLaw, HystereticFrictionLimitUsesLoadPlusTwicePullOff) {
  const PairParams p = soil_pair(CohesionModel::kJkrHysteretic);
  const double a0 = std::cbrt(9.0 * kPi * kGamma * kReff * kReff / kEStar);
  ContactInput c;
  c.normal = {0, 0, 1};
  c.overlap = jkr_overlap_of_radius(a0, kReff, kEStar, kGamma);  // zero net normal force
  c.r_eff = kReff;
  c.m_eff = 5e-6;
  c.v_rel = {1.0, 0, 0};  // fast sliding: the Coulomb limit is reached at once
  ContactHistory h;
  const ContactOutput out = evaluate_contact(p, c, h, 1e-3);
  EXPECT_NEAR(std::fabs(out.force.x) / (0.5 * 6.0 * kPi * kGamma * kReff), 1.0, 1e-6);
}

}  // namespace
}  // namespace clod
