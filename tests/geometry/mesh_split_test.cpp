// split_mesh: both parts closed and outward-oriented, volumes adding up to the whole, each cap
// where the plane is; and the refusals. Checked on a cube (every number known), a tilted cut
// through a cylinder, and the study's three punches as the duckbill halves use them.
#include "geometry/mesh_split.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/punch_spec.hpp"
#include "geometry/shapes.hpp"
#include "test_meshes.hpp"

namespace clod {
namespace {

void expect_closed(const MeshPart& part, const char* what) {
  const MeshCheck check = check_closed_and_oriented(part.mesh);
  EXPECT_TRUE(check.ok) << what << ": " << check.message;
}

TEST(MeshSplit, ACubeCutOffCentreGivesTwoBoxesOfTheRightVolume) {
  const TriangleMesh cube = test::cube(1.0);
  const MeshSplit s = split_mesh(cube, {0.3, 0, 0}, {1, 0, 0});
  expect_closed(s.below, "below");
  expect_closed(s.above, "above");
  EXPECT_NEAR(signed_volume(s.below.mesh), 0.3, 1e-12);
  EXPECT_NEAR(signed_volume(s.above.mesh), 0.7, 1e-12);
  const Aabb b = bounding_box(s.below.mesh), a = bounding_box(s.above.mesh);
  EXPECT_NEAR(b.max.x, 0.3, 1e-15);
  EXPECT_NEAR(a.min.x, 0.3, 1e-15);
  // The cap is the unit square in x = 0.3: area 1, facing +x on the lower part, −x on the upper.
  Vec3 cap_below, cap_above;
  for (std::size_t t = s.below.cap_begin; t < s.below.mesh.triangles.size(); ++t)
    cap_below += 0.5 * triangle_area_vector(s.below.mesh, t);
  for (std::size_t t = s.above.cap_begin; t < s.above.mesh.triangles.size(); ++t)
    cap_above += 0.5 * triangle_area_vector(s.above.mesh, t);
  EXPECT_NEAR(cap_below.x, 1.0, 1e-12);
  EXPECT_NEAR(cap_above.x, -1.0, 1e-12);
  EXPECT_NEAR(norm(cap_below - Vec3{1, 0, 0}), 0.0, 1e-12);
}

TEST(MeshSplit, ATiltedCutThroughACylinderKeepsTheVolumeAndClosesBothParts) {
  CylinderParams c;
  c.radius = 0.02;
  c.height = 0.1;
  c.segments = 48;
  const TriangleMesh cyl = make_cylinder(c);
  const Aabb box = bounding_box(cyl);
  const Vec3 mid = box.center();
  const MeshSplit s = split_mesh(cyl, mid, {0.3, 0.2, 1.0});
  expect_closed(s.below, "below");
  expect_closed(s.above, "above");
  const double whole = signed_volume(cyl);
  EXPECT_NEAR(signed_volume(s.below.mesh) + signed_volume(s.above.mesh), whole, 1e-12 * whole);
  // Through the axis the plane halves a cylinder (it is symmetric about its centre).
  EXPECT_NEAR(signed_volume(s.below.mesh), 0.5 * whole, 1e-9 * whole);
}

TEST(MeshSplit, EachOfTheStudysPunchesSplitsIntoTwoClosedHalvesAtItsAxis) {
  for (const PunchKind kind : {PunchKind::square, PunchKind::cone, PunchKind::bionic}) {
    PunchSpec spec;
    spec.kind = kind;
    const TriangleMesh punch = make_punch(spec);
    const MeshSplit s = split_mesh(punch, {0, 0, 0}, {1, 0, 0});
    expect_closed(s.below, punch_kind_name(kind));
    expect_closed(s.above, punch_kind_name(kind));
    const double whole = signed_volume(punch);
    EXPECT_NEAR(signed_volume(s.below.mesh) + signed_volume(s.above.mesh), whole, 1e-9 * whole)
        << punch_kind_name(kind);
    EXPECT_GT(signed_volume(s.above.mesh), 0.05 * whole) << punch_kind_name(kind);
    EXPECT_LE(bounding_box(s.below.mesh).max.x, 1e-12) << punch_kind_name(kind);
    EXPECT_GE(bounding_box(s.above.mesh).min.x, -1e-12) << punch_kind_name(kind);
  }
}

TEST(MeshSplit, APlaneThatMissesTheMeshOrHoldsAFaceIsRefused) {
  const TriangleMesh cube = test::cube(1.0);
  EXPECT_THROW(split_mesh(cube, {2, 0, 0}, {1, 0, 0}), std::invalid_argument);
  EXPECT_THROW(split_mesh(cube, {1, 0, 0}, {1, 0, 0}), std::invalid_argument);  // a face
  EXPECT_THROW(split_mesh(cube, {0.5, 0, 0}, {0, 0, 0}), std::invalid_argument);
}

TEST(MeshSplit, AHollowSectionIsRefusedRatherThanCappedAcrossItsHole) {
  // A cube with a cube-shaped cavity (inner surface inward): cut through the middle, the section
  // is a square with a square hole, which one cap per loop would fill wrongly.
  TriangleMesh hollow = test::cube(1.0);
  TriangleMesh cavity = test::cube(0.5);
  translate(cavity, {0.25, 0.25, 0.25});
  flip_orientation(cavity);
  append(hollow, cavity);
  try {
    split_mesh(hollow, {0.5, 0, 0}, {1, 0, 0});
    ADD_FAILURE() << "a section with a hole was capped";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hole"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace clod
