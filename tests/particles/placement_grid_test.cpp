// The placement grid answers exactly as a test against every kept sphere would, over its 27
// cells: spheres kept in the margin outside the box, coarse cells, and spheres beyond the
// margin (not kept, by contract).
#include "particles/placement_grid.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace clod {
namespace {

struct Sphere {
  Vec3 x;
  double r;
};

bool free_by_scan(const std::vector<Sphere>& kept, const Vec3& x, double r) {
  for (const Sphere& s : kept) {
    const double reach = r + s.r;
    if (norm2(x - s.x) < reach * reach) return false;
  }
  return true;
}

// Spheres of radius 0.8-1.2 mm, centres over the box and one largest diameter around it, so
// that some lie in the grid's margin; queries at random points of the box. About half the
// queries of a dense set touch a kept sphere, so both answers are exercised.
void expect_same_answers(const Vec3& hi, std::size_t expected_hint, std::size_t kept_count) {
  const Vec3 lo{0.0, 0.0, 0.0};
  const double r_max = 1.2e-3;
  PlacementGrid grid(lo, hi, 2.0 * r_max, expected_hint);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto around = [&](double a, double b) {
    return a - 2 * r_max + (b - a + 4 * r_max) * unit(rng);
  };
  std::vector<Sphere> kept;
  for (std::size_t k = 0; k < kept_count; ++k) {
    const Sphere s{{around(lo.x, hi.x), around(lo.y, hi.y), around(lo.z, hi.z)},
                   0.8e-3 + 0.4e-3 * unit(rng)};
    kept.push_back(s);
    grid.insert(s.x, s.r);
  }
  ASSERT_EQ(grid.size(), kept.size());
  std::size_t blocked = 0;
  for (int q = 0; q < 20000; ++q) {
    const Vec3 x{lo.x + (hi.x - lo.x) * unit(rng), lo.y + (hi.y - lo.y) * unit(rng),
                 lo.z + (hi.z - lo.z) * unit(rng)};
    const double r = 0.8e-3 + 0.4e-3 * unit(rng);
    const bool expected = free_by_scan(kept, x, r);
    ASSERT_EQ(grid.free(x, r), expected)
        << "query " << q << " at " << x.x << " " << x.y << " " << x.z;
    blocked += expected ? 0 : 1;
  }
  EXPECT_GT(blocked, 2000u);
  EXPECT_LT(blocked, 18000u);
}

TEST(PlacementGrid, AnswersAsAScanOverEverySphere) {
  expect_same_answers({0.03, 0.02, 0.01}, 300, 300);  // 16 x 12 x 8 cells of 2.4 mm
}

TEST(PlacementGrid, CoarsenedCellsAnswerTheSame) {
  // 45 x 45 x 11 cells of 2.4 mm, and a hint of one sphere, which allows 4,104: the cells
  // grow to 5.4 mm, with a dozen spheres each.
  expect_same_answers({0.1, 0.1, 0.02}, 1, 6000);
}

TEST(PlacementGrid, FindsASphereInTheMarginOutsideTheBox) {
  PlacementGrid grid({0, 0, 0}, {0.01, 0.01, 0.01}, 2e-3, 10);
  grid.insert({-0.9e-3, 0.005, 0.005}, 1e-3);  // centre outside the box, surface inside
  EXPECT_FALSE(grid.free({0.5e-3, 0.005, 0.005}, 0.5e-3));
  EXPECT_TRUE(grid.free({1.2e-3, 0.005, 0.005}, 0.5e-3));  // 2.1 mm apart, 1.5 mm of reach
}

TEST(PlacementGrid, KeepsNoSphereBeyondItsMargin) {
  PlacementGrid grid({0, 0, 0}, {0.01, 0.01, 0.01}, 2e-3, 10);
  grid.insert({-0.05, 0.005, 0.005}, 1e-3);
  EXPECT_EQ(grid.size(), 0u);
  grid.insert({0.005, 0.005, 0.005}, 1e-3);
  EXPECT_EQ(grid.size(), 1u);
}

}  // namespace
}  // namespace clod
