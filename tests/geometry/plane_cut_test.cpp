// A plane through a cube cuts it along a square: the segments lie in the plane and on the
// cube's surface, join end to end, and add up to the square's perimeter.
#include "geometry/plane_cut.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_meshes.hpp"

namespace clod {
namespace {

TEST(PlaneCut, APlaneThroughACubeGivesItsSquareOutline) {
  const TriangleMesh cube = test::cube(2.0);
  const std::vector<Segment> cut =
      cut_by_plane(cube.vertices, cube.triangles, {0, 0.7, 0}, {0, 3, 0});
  // Each of the four side faces is two triangles: the plane y = 0.7 crosses both of each.
  ASSERT_EQ(cut.size(), 8u);
  double length = 0.0;
  for (const Segment& s : cut) {
    for (const Vec3& p : {s.a, s.b}) {
      EXPECT_NEAR(p.y, 0.7, 1e-12);
      const bool on_side = std::abs(p.x) < 1e-12 || std::abs(p.x - 2) < 1e-12 ||
                           std::abs(p.z) < 1e-12 || std::abs(p.z - 2) < 1e-12;
      EXPECT_TRUE(on_side) << p.x << " " << p.z;
    }
    length += norm(s.b - s.a);
  }
  EXPECT_NEAR(length, 8.0, 1e-12);
  // A plane that misses the cube cuts nothing.
  EXPECT_TRUE(cut_by_plane(cube.vertices, cube.triangles, {0, 2.5, 0}, {0, 1, 0}).empty());
  // An oblique plane through the centre, x + z = 2: a rectangle 2 by 2*sqrt(2).
  const std::vector<Segment> oblique =
      cut_by_plane(cube.vertices, cube.triangles, {1, 1, 1}, {1, 0, 1});
  double perimeter = 0.0;
  for (const Segment& s : oblique) perimeter += norm(s.b - s.a);
  EXPECT_NEAR(perimeter, 4.0 + 4.0 * std::sqrt(2.0), 1e-9);
}

}  // namespace
}  // namespace clod
