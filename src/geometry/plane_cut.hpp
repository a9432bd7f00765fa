#pragma once
// Where a plane cuts a triangle mesh: the segments along which its triangles cross the plane
// (the outline of a tool in a section). Plain geometry on plain data.
#include <vector>

#include "geometry/triangle_mesh.hpp"

namespace clod {

struct Segment {
  Vec3 a, b;
};

/// The segments where the triangles of (vertices, triangles) cross the plane through `point`
/// with normal `normal` (any length). A triangle with a vertex exactly on the plane is cut as if
/// that vertex lay on the positive side, so an edge in the plane is drawn once, not twice; a
/// triangle wholly in the plane gives nothing.
std::vector<Segment> cut_by_plane(const std::vector<Vec3>& vertices,
                                  const std::vector<TriangleIndices>& triangles, const Vec3& point,
                                  const Vec3& normal);

}  // namespace clod
