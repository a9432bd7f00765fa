// TriangleMesh measures, transforms and welding.
#include "geometry/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "test_meshes.hpp"

namespace clod {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(TriangleMesh, CubeNormalsPointOutAndMeasuresAreExact) {
  const TriangleMesh m = test::cube(2.0);
  const Vec3 centre{1, 1, 1};
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3 n = triangle_normal(m, t);
    EXPECT_NEAR(norm(n), 1.0, 1e-15);
    // Outward: from the centre towards the triangle's own centroid.
    const Vec3 c = (m.vertices[m.triangles[t][0]] + m.vertices[m.triangles[t][1]] +
                    m.vertices[m.triangles[t][2]]) /
                   3.0;
    EXPECT_GT(dot(n, c - centre), 0.0) << "triangle " << t;
    EXPECT_DOUBLE_EQ(triangle_area(m, t), 2.0);
  }
  EXPECT_DOUBLE_EQ(surface_area(m), 24.0);
  EXPECT_DOUBLE_EQ(signed_volume(m), 8.0);
  const Aabb box = bounding_box(m);
  EXPECT_EQ(box.min, (Vec3{0, 0, 0}));
  EXPECT_EQ(box.max, (Vec3{2, 2, 2}));
  EXPECT_EQ(box.size(), (Vec3{2, 2, 2}));
  EXPECT_EQ(box.center(), (Vec3{1, 1, 1}));
  EXPECT_DOUBLE_EQ(signed_volume(test::tetrahedron()), 1.0 / 6.0);
}

TEST(TriangleMesh, DegenerateTriangleHasZeroNormal) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  m.triangles = {{0, 1, 2}};
  EXPECT_EQ(triangle_normal(m, 0), Vec3{});
  EXPECT_EQ(triangle_area(m, 0), 0.0);
}

TEST(TriangleMesh, VolumeDoesNotDependOnPositionOrOrientation) {
  TriangleMesh m = test::cube(0.01);
  translate(m, {1000.0, -2000.0, 3000.0});
  EXPECT_NEAR(signed_volume(m), 1e-6, 1e-15);  // far from the origin: no cancellation
  rotate(m, {1, 1, 1}, 0.7, {1000, -2000, 3000});
  EXPECT_NEAR(signed_volume(m), 1e-6, 1e-15);
  EXPECT_NEAR(surface_area(m), 6e-4, 1e-13);  // edges lose digits at |x| = 3000
}

TEST(TriangleMesh, RotateAboutACentre) {
  TriangleMesh m = test::cube(1.0);
  rotate(m, from_axis_angle({0, 0, 1}, 0.25 * kPi), {0.5, 0.5, 0.5});
  const Aabb box = bounding_box(m);
  EXPECT_NEAR(box.size().x, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(box.size().y, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(box.size().z, 1.0, 1e-15);
  EXPECT_NEAR(box.center().x, 0.5, 1e-15);
  EXPECT_NEAR(box.center().y, 0.5, 1e-15);
}

TEST(TriangleMesh, TransformRotatesThenTranslates) {
  TriangleMesh m = test::tetrahedron();
  transform(m, from_axis_angle({0, 0, 1}, 0.5 * kPi), {10, 0, 0});
  EXPECT_NEAR(m.vertices[1].x, 10.0, 1e-15);  // e_x → e_y, then + 10 e_x
  EXPECT_NEAR(m.vertices[1].y, 1.0, 1e-15);
  EXPECT_NEAR(m.vertices[2].x, 9.0, 1e-15);  // e_y → −e_x
  EXPECT_NEAR(signed_volume(m), 1.0 / 6.0, 1e-15);
}

TEST(TriangleMesh, ScaleMultipliesVolumeAndMirrorsKeepNormalsOutward) {
  TriangleMesh mm = test::cube(74.0);  // "CAD millimetres"
  scale(mm, 0.001);
  EXPECT_NEAR(bounding_box(mm).size().x, 0.074, 1e-16);
  EXPECT_NEAR(signed_volume(mm), 0.074 * 0.074 * 0.074, 1e-18);

  TriangleMesh m = test::cube(1.0);
  scale(m, Vec3{2.0, 3.0, 4.0}, {0.5, 0.5, 0.5});
  EXPECT_DOUBLE_EQ(signed_volume(m), 24.0);
  EXPECT_DOUBLE_EQ(bounding_box(m).min.x, -0.5);
  scale(m, Vec3{-1.0, 1.0, 1.0});  // a mirror: the triangles are reversed
  EXPECT_DOUBLE_EQ(signed_volume(m), 24.0);
  EXPECT_TRUE(check_closed_and_oriented(m).ok);
  scale(m, -1.0);  // three mirrors: one net mirror
  EXPECT_DOUBLE_EQ(signed_volume(m), 24.0);
  EXPECT_THROW(scale(m, 0.0), std::invalid_argument);
  EXPECT_THROW(scale(m, Vec3{1.0, NAN, 1.0}), std::invalid_argument);
}

TEST(TriangleMesh, FlipAndAppend) {
  TriangleMesh m = test::cube(1.0);
  flip_orientation(m);
  EXPECT_DOUBLE_EQ(signed_volume(m), -1.0);
  TriangleMesh two = test::cube(1.0);
  TriangleMesh other = test::cube(1.0);
  translate(other, {3, 0, 0});
  append(two, other);
  EXPECT_EQ(two.vertices.size(), 16u);
  EXPECT_EQ(two.triangles.size(), 24u);
  EXPECT_EQ(two.triangles[12][0], 8u);
  EXPECT_DOUBLE_EQ(signed_volume(two), 2.0);
  EXPECT_TRUE(check_closed_and_oriented(two).ok);  // two separate closed bodies are fine
}

TEST(TriangleMesh, ExactWeldRebuildsSharedVertices) {
  TriangleMesh s = test::soup(test::cube(1.0));
  ASSERT_EQ(s.vertices.size(), 36u);
  EXPECT_FALSE(check_closed_and_oriented(s).ok);  // a soup has only open edges
  const WeldStats stats = weld_vertices(s, 0.0);
  EXPECT_EQ(s.vertices.size(), 8u);
  EXPECT_EQ(stats.merged_vertices, 28u);
  EXPECT_EQ(stats.dropped_triangles, 0u);
  EXPECT_EQ(s.triangles.size(), 12u);
  EXPECT_TRUE(check_closed_and_oriented(s).ok);
  // First-appearance order: the soup starts with triangle {0, 2, 1} of the cube.
  EXPECT_EQ(s.vertices[0], (Vec3{0, 0, 0}));
  EXPECT_EQ(s.vertices[1], (Vec3{1, 1, 0}));
}

TEST(TriangleMesh, ExactWeldTreatsSignedZerosAsEqual) {
  TriangleMesh s = test::soup(test::cube(1.0));
  for (Vec3& p : s.vertices)
    if (p.x == 0.0 && (&p - s.vertices.data()) % 2 == 0) p.x = -0.0;
  weld_vertices(s, 0.0);
  EXPECT_EQ(s.vertices.size(), 8u);
}

TEST(TriangleMesh, ToleranceWeldJoinsNearbyCornersOnly) {
  TriangleMesh s = test::soup(test::cube(1.0));
  for (std::size_t i = 0; i < s.vertices.size(); ++i)
    s.vertices[i] += Vec3{1e-9 * static_cast<double>(i % 5), -1e-9 * static_cast<double>(i % 3), 0};
  TriangleMesh exact = s;
  weld_vertices(exact, 0.0);
  EXPECT_GT(exact.vertices.size(), 8u);
  EXPECT_FALSE(check_closed_and_oriented(exact).ok);
  weld_vertices(s, 1e-7);
  EXPECT_EQ(s.vertices.size(), 8u);
  EXPECT_TRUE(check_closed_and_oriented(s).ok);
}

TEST(TriangleMesh, WeldDropsCollapsedTrianglesAndUnusedVertices) {
  // A square pyramid whose apex ring of 4 coincident points collapses to one apex.
  TriangleMesh m;
  m.vertices = {{0, 0, 0},   {1, 0, 0},   {1, 1, 0},   {0, 1, 0}, {.5, .5, 1},
                {.5, .5, 1}, {.5, .5, 1}, {.5, .5, 1}, {9, 9, 9}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}};
  for (std::uint32_t k = 0; k < 4; ++k) {
    const std::uint32_t a = k, b = (k + 1) % 4, c = 4 + (k + 1) % 4, d = 4 + k;
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  }
  const WeldStats stats = weld_vertices(m, 0.0);
  EXPECT_EQ(stats.merged_vertices, 3u);
  EXPECT_EQ(stats.dropped_triangles, 4u);
  EXPECT_EQ(stats.unused_vertices, 1u);  // (9, 9, 9)
  EXPECT_EQ(m.vertices.size(), 5u);
  EXPECT_EQ(m.triangles.size(), 6u);
  EXPECT_TRUE(check_closed_and_oriented(m).ok) << check_closed_and_oriented(m).message;
  EXPECT_NEAR(signed_volume(m), 1.0 / 3.0, 1e-15);
  EXPECT_THROW(weld_vertices(m, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace clod
