// Size distributions: bounds and moments of the samples against the distributions' own
// formulas, including the study's sieve table (Table 1) by mass.
#include "particles/size_distribution.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace clod {
namespace {

TEST(SizeDistribution, VolumeFactorIsUniformInVolume) {
  // EDEM "random" size of the study: 0.8-1.2 x the volume of a 1 mm sphere.
  const SizeDistribution d = SizeDistribution::volume_factor(1e-3, 0.8, 1.2);
  std::mt19937_64 rng(1);
  double mean_factor = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double r = d.sample(rng);
    ASSERT_GE(r, d.min_radius());
    ASSERT_LE(r, d.max_radius());
    mean_factor += std::pow(r / 1e-3, 3) / n;
  }
  EXPECT_NEAR(mean_factor, 1.0, 0.002);
  EXPECT_NEAR(d.max_radius(), 1e-3 * std::cbrt(1.2), 1e-15);
}

TEST(SizeDistribution, LogNormalHasTheRequestedMean) {
  SizeDistribution d;
  d.kind = SizeDistribution::Kind::kLogNormal;
  d.mean = 1e-3;
  d.std = 0.1;
  d.min = 0.5e-3;
  d.max = 2e-3;
  std::mt19937_64 rng(2);
  double mean = 0.0;
  for (int k = 0; k < 200000; ++k) mean += d.sample(rng) / 200000;
  EXPECT_NEAR(mean / 1e-3, 1.0, 0.002);
}

TEST(SizeDistribution, SieveTableByMassReproducesTheMassFractions) {
  // The study's Table 1: gravel > 1 mm 34.78 %, sand 0.075-1 mm 52.12 %, silt < 0.075 mm 13.10 %
  // (by mass), with a model coarse cut-off of 2 mm and a fine one of 0.05 mm.
  SizeDistribution d;
  d.kind = SizeDistribution::Kind::kSieve;
  d.sieve = {{0.5e-3, 1.0e-3, 34.78}, {0.0375e-3, 0.5e-3, 52.12}, {0.025e-3, 0.0375e-3, 13.10}};
  std::mt19937_64 rng(3);
  double mass[3] = {0, 0, 0};
  for (int k = 0; k < 400000; ++k) {
    const double r = d.sample(rng);
    const int c = r >= 0.5e-3 ? 0 : (r >= 0.0375e-3 ? 1 : 2);
    mass[c] += r * r * r;
  }
  const double total = mass[0] + mass[1] + mass[2];
  EXPECT_NEAR(mass[0] / total, 0.3478, 0.01);
  EXPECT_NEAR(mass[1] / total, 0.5212, 0.01);
  EXPECT_NEAR(mass[2] / total, 0.1310, 0.01);
}

}  // namespace
}  // namespace clod
