// Effective properties and per-pair parameters (EDEM conventions).
#include "contact/material_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "contact/damping_restitution.hpp"

namespace clod {
namespace {

TEST(MaterialTable, EffectiveModuliOfEqualMaterials) {
  const Material soil{"soil", 2600.0, 1.0e6, 0.36};
  // Peers' params.py: E = 2.72e6, E* = E / (2 (1 - nu^2)) = 1.5625e6... for nu = 0.36
  EXPECT_NEAR(soil.youngs_modulus(), 2.72e6, 1e-6);
  EXPECT_NEAR(effective_youngs_modulus(soil, soil), 2.72e6 / (2.0 * (1.0 - 0.36 * 0.36)), 1e-6);
  // G* = E / (4 (2 - nu)(1 + nu)) = G / (2 (2 - nu))
  EXPECT_NEAR(effective_shear_modulus(soil, soil), 1.0e6 / (2.0 * 1.64), 1e-6);
}

TEST(MaterialTable, WallOfMuchStifferMaterialLeavesSoilModulus) {
  const Material soil{"soil", 2600.0, 1.0e6, 0.36};
  const Material steel{"steel", 7800.0, 7.0e10, 0.30};
  EXPECT_NEAR(effective_youngs_modulus(soil, steel) / (soil.youngs_modulus() / (1 - 0.36 * 0.36)),
              1.0, 1e-4);
}

TEST(MaterialTable, BetaFromRestitution) {
  EXPECT_DOUBLE_EQ(beta_from_restitution(1.0), 0.0);
  const double e = 0.4;
  EXPECT_NEAR(beta_from_restitution(e),
              std::log(e) / std::sqrt(std::log(e) * std::log(e) + M_PI * M_PI), 1e-15);
  EXPECT_NEAR(beta_from_restitution(0.4), -0.2799, 1e-4);  // peers' params.py
}

TEST(MaterialTable, PairsAreSymmetricAndTracked) {
  MaterialTable table({{"a", 1000, 1e7, 0.3}, {"b", 2000, 1e8, 0.2}});
  Interaction in;
  in.static_friction = 0.7;
  in.surface_energy = 0.1;
  table.set_interaction(0, 1, in);
  EXPECT_TRUE(table.has_interaction(1, 0));
  EXPECT_FALSE(table.has_interaction(0, 0));
  EXPECT_EQ(table.pair(1, 0).friction, 0.7);
  EXPECT_EQ(table.pair(0, 1).cohesion, CohesionModel::kJkr);
  EXPECT_GT(table.max_cohesive_gap(1e-3), 0.0);
}

}  // namespace
}  // namespace clod
