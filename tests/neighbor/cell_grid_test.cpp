// The cell grid's spatial-sort order: z slowest by default, and across the long axis first when
// one axis has more than twice as many cells as z (a long, flat bed), so that each particle's
// neighbours lie close to it in the sorted order.
#include "neighbor/cell_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <vector>

namespace clod {
namespace {

constexpr double kCell = 0.0025;

std::vector<Vec3> random_points(const Vec3& extent, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(n);
  for (Vec3& p : x) p = {u(rng) * extent.x, u(rng) * extent.y, u(rng) * extent.z};
  return x;
}

// The cell coordinates of x as the grid bins it: from the points' lower corner, cells of kCell.
std::array<int, 3> cell_coordinates(const std::vector<Vec3>& points, const Vec3& x) {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    double lo = points[0][a];
    for (const Vec3& p : points) lo = std::min(lo, p[a]);
    c[static_cast<std::size_t>(a)] = static_cast<int>((x[a] - lo) * (1.0 / kCell));
  }
  return c;
}

// Whether sorted() visits the cells in lexicographic order of (slow, middle, fast) coordinates.
bool sorted_by(const CellGrid& grid, const std::vector<Vec3>& points, int slow, int middle,
               int fast) {
  std::array<int, 3> previous{-1, -1, -1};
  for (const std::uint32_t i : grid.sorted()) {
    const std::array<int, 3> c = cell_coordinates(points, points[i]);
    const std::array<int, 3> key{c[static_cast<std::size_t>(slow)],
                                 c[static_cast<std::size_t>(middle)],
                                 c[static_cast<std::size_t>(fast)]};
    if (key < previous) return false;
    previous = key;
  }
  return true;
}

TEST(CellGridOrder, ALongFlatBedIsSortedAcrossItsLongAxisFirst) {
  // 240 x 48 x 20 cells, like the 200k benchmark bed.
  const std::vector<Vec3> points = random_points({0.6, 0.12, 0.05}, 5000, 1);
  CellGrid grid;
  grid.build(points, Domain{}, kCell, CellGrid::Order::kLongAxisSlowest);
  EXPECT_TRUE(sorted_by(grid, points, 0, 2, 1));  // x slowest, then z, then y
  EXPECT_FALSE(sorted_by(grid, points, 2, 1, 0));
  // The same points along y: y slowest.
  std::vector<Vec3> turned = points;
  for (Vec3& p : turned) std::swap(p.x, p.y);
  grid.build(turned, Domain{}, kCell, CellGrid::Order::kLongAxisSlowest);
  EXPECT_TRUE(sorted_by(grid, turned, 1, 2, 0));
  // The search grid keeps z slowest whatever the shape.
  grid.build(points, Domain{}, kCell);
  EXPECT_TRUE(sorted_by(grid, points, 2, 1, 0));
}

TEST(CellGridOrder, ZStaysSlowestUnlessAnAxisHasMoreThanTwiceItsCells) {
  CellGrid sort, search;
  // A funnel's shape, taller than wide.
  const std::vector<Vec3> tall = random_points({0.14, 0.14, 0.28}, 3000, 2);
  sort.build(tall, Domain{}, kCell, CellGrid::Order::kLongAxisSlowest);
  search.build(tall, Domain{}, kCell);
  EXPECT_TRUE(std::ranges::equal(sort.sorted(), search.sorted()));
  // x with 1.9 times the cells of z: still z slowest.
  const std::vector<Vec3> wide = random_points({0.095, 0.02, 0.05}, 3000, 3);
  sort.build(wide, Domain{}, kCell, CellGrid::Order::kLongAxisSlowest);
  search.build(wide, Domain{}, kCell);
  EXPECT_TRUE(std::ranges::equal(sort.sorted(), search.sorted()));
  // 2.4 times: x slowest.
  const std::vector<Vec3> wider = random_points({0.12, 0.02, 0.05}, 3000, 4);
  sort.build(wider, Domain{}, kCell, CellGrid::Order::kLongAxisSlowest);
  EXPECT_TRUE(sorted_by(sort, wider, 0, 2, 1));
}

}  // namespace
}  // namespace clod
