// check_closed_and_oriented / check_oriented_surface: each defect is found and named.
#include <gtest/gtest.h>

#include "geometry/triangle_mesh.hpp"
#include "test_meshes.hpp"

namespace clod {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(MeshCheck, ClosedCubePasses) {
  const MeshCheck c = check_closed_and_oriented(test::cube(0.5));
  EXPECT_TRUE(c.ok);
  EXPECT_EQ(c.message, "");
  EXPECT_DOUBLE_EQ(c.volume, 0.125);
  EXPECT_EQ(c.open_edges + c.non_manifold_edges + c.misoriented_edges + c.degenerate_triangles, 0u);
}

TEST(MeshCheck, OpenMeshIsNamedWithAnEdge) {
  TriangleMesh m = test::cube();
  m.triangles.pop_back();  // remove one triangle of the x = 1 face: a triangular hole
  const MeshCheck c = check_closed_and_oriented(m);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.open_edges, 3u);
  EXPECT_EQ(c.misoriented_edges, 0u);
  EXPECT_FALSE(c.inverted);
  EXPECT_TRUE(contains(c.message, "not closed")) << c.message;
  EXPECT_TRUE(contains(c.message, "3 edges belong to only one triangle")) << c.message;
  EXPECT_TRUE(contains(c.message, "merge tolerance")) << c.message;  // what to do
  EXPECT_FALSE(contains(c.message, "inverted")) << c.message;
  // The same mesh is a valid open surface.
  const MeshCheck s = check_oriented_surface(m);
  EXPECT_TRUE(s.ok) << s.message;
  EXPECT_EQ(s.open_edges, 3u);
}

TEST(MeshCheck, FlippedTriangleIsInconsistentOrientation) {
  TriangleMesh m = test::cube();
  std::swap(m.triangles[4][1], m.triangles[4][2]);
  const MeshCheck c = check_closed_and_oriented(m);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.misoriented_edges, 3u);  // each of its three edges now runs like its neighbour's
  EXPECT_EQ(c.open_edges, 0u);
  EXPECT_FALSE(c.inverted);
  EXPECT_TRUE(contains(c.message, "orientation is inconsistent")) << c.message;
  EXPECT_TRUE(contains(c.message, "same direction")) << c.message;
  EXPECT_TRUE(contains(c.message, "in triangles 0 and 4)")) << c.message;
  EXPECT_FALSE(contains(c.message, "inverted")) << c.message;
  // An open surface must be consistently oriented too.
  EXPECT_FALSE(check_oriented_surface(m).ok);
}

TEST(MeshCheck, InvertedMeshIsNamedWithItsVolume) {
  TriangleMesh m = test::cube(2.0);
  flip_orientation(m);
  const MeshCheck c = check_closed_and_oriented(m);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(c.inverted);
  EXPECT_EQ(c.misoriented_edges, 0u);
  EXPECT_DOUBLE_EQ(c.volume, -8.0);
  EXPECT_TRUE(contains(c.message, "inverted")) << c.message;
  EXPECT_TRUE(contains(c.message, "-8 m^3")) << c.message;
  EXPECT_TRUE(contains(c.message, "point inward")) << c.message;
  EXPECT_FALSE(contains(c.message, "not closed")) << c.message;
  // An open surface's side is its own business: not judged.
  EXPECT_TRUE(check_oriented_surface(m).ok);
}

TEST(MeshCheck, NonManifoldEdge) {
  TriangleMesh m = test::cube();
  m.triangles.push_back(m.triangles[0]);  // a duplicate face: its edges are used 3 times
  const MeshCheck c = check_closed_and_oriented(m);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.non_manifold_edges, 3u);
  EXPECT_TRUE(contains(c.message, "non-manifold")) << c.message;
  EXPECT_TRUE(contains(c.message, "used by 3 triangles")) << c.message;
}

TEST(MeshCheck, DegenerateTriangle) {
  // Split the cube's edge 0–1 at its midpoint (vertex 8) on the bottom face only: triangle
  // (0, 2, 1) becomes (0, 2, 8) and (8, 2, 1). The y = 0 face still uses the whole edge 0 → 1,
  // so the zero-area sliver (0, 8, 1) closes the gap: topology closed and consistent, and
  // only the sliver is wrong.
  TriangleMesh m = test::cube();
  m.vertices.push_back({0.5, 0, 0});  // index 8
  m.triangles[0] = {0, 2, 8};
  m.triangles.push_back({8, 2, 1});
  m.triangles.push_back({0, 8, 1});
  const MeshCheck c = check_closed_and_oriented(m);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.degenerate_triangles, 1u);
  EXPECT_EQ(c.open_edges, 0u);
  EXPECT_EQ(c.misoriented_edges, 0u);
  EXPECT_EQ(c.non_manifold_edges, 0u);
  EXPECT_TRUE(contains(c.message, "degenerate triangle has zero area")) << c.message;
  EXPECT_TRUE(contains(c.message, "triangle 13")) << c.message;
}

TEST(MeshCheck, RepeatedCornerIsDegenerate) {
  TriangleMesh m = test::cube();
  m.triangles.push_back({3, 3, 4});
  const MeshCheck c = check_closed_and_oriented(m);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.degenerate_triangles, 1u);
}

TEST(MeshCheck, InvalidIndexAndEmptyMesh) {
  TriangleMesh m = test::cube();
  m.triangles[5][1] = 99;
  const MeshCheck c = check_closed_and_oriented(m);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.invalid_indices, 1u);
  EXPECT_TRUE(contains(c.message, "triangle 5 uses vertex 99")) << c.message;
  const MeshCheck e = check_closed_and_oriented(TriangleMesh{});
  EXPECT_FALSE(e.ok);
  EXPECT_TRUE(contains(e.message, "no triangles")) << e.message;
}

TEST(MeshCheck, FlatDoubleSidedSheetEnclosesNoVolume) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 1}};
  const MeshCheck c = check_closed_and_oriented(m);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(contains(c.message, "encloses no volume")) << c.message;
}

}  // namespace
}  // namespace clod
