// Bulk density of a bed: a simple cubic packing of spheres (spacing 2r) has solid fraction
// pi/6 exactly in any slab spanning whole layers, and the slab's mass counts exact sphere caps,
// so the uneven top and the floor's half-spheres cannot bias the figure.
#include "analysis/bulk_density.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace clod {
namespace {

std::vector<DensitySphere> cubic_bed(int n, int layers, double r, double rho) {
  std::vector<DensitySphere> bed;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) bed.push_back({{2 * r * i, 2 * r * j, r + 2 * r * k}, r, rho});
  return bed;
}

TEST(BulkDensity, SphereCapFractions) {
  EXPECT_DOUBLE_EQ(sphere_fraction_below(0.0, 1.0, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(sphere_fraction_below(0.0, 1.0, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(sphere_fraction_below(0.0, 1.0, 1.0), 1.0);
  // A cap of height r/2: pi h^2 (3r - h) / 3 over 4/3 pi r^3 = 5/32.
  EXPECT_NEAR(sphere_fraction_below(0.0, 1.0, -0.5), 5.0 / 32.0, 1e-15);
}

TEST(BulkDensity, SimpleCubicPackingIsPiOverSixOfTheParticleDensity) {
  const double r = 1e-3, rho = 2600;
  const auto bed = cubic_bed(30, 10, r, rho);
  BulkDensityOptions o;
  o.margin = 4.5 * 2 * r;  // sample edges midway between sphere centres
  const BulkDensity d = measure_bulk_density(bed, o);
  EXPECT_NEAR(d.surface_height, 20 * r, 1e-12);
  EXPECT_NEAR(d.depth, 16 * r, 1e-12);  // 8 whole layers
  EXPECT_NEAR(d.solid_fraction, M_PI / 6, 1e-9);
  EXPECT_NEAR(d.bulk_density, rho * M_PI / 6, 1e-6);
  EXPECT_NEAR(d.particle_density, rho, 1e-9);
  EXPECT_EQ(d.spheres, 20u * 20u * 10u);
}

TEST(BulkDensity, SlabThroughSphereCentresStillCountsExactly) {
  // Depth 0.75 of 20 r = 15 r: 7.5 layers, the top plane through the 8th layer's centres.
  const double r = 1e-3;
  const auto bed = cubic_bed(30, 10, r, 1000);
  BulkDensityOptions o;
  o.margin = 4.5 * 2 * r;
  o.depth_fraction = 0.75;
  EXPECT_NEAR(measure_bulk_density(bed, o).solid_fraction, M_PI / 6, 1e-9);
}

TEST(BulkDensity, ATooLargeMarginIsNamed) {
  const auto bed = cubic_bed(4, 2, 1e-3, 2600);
  EXPECT_GT(measure_bulk_density(bed).bulk_density, 0.0) << "the default margin fits small beds";
  BulkDensityOptions o;
  o.margin = 5e-3;  // the bed spans 6 mm between centres
  try {
    measure_bulk_density(bed, o);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--margin"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace clod
