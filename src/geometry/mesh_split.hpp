#pragma once
// Splitting a closed triangle mesh by a plane into two closed meshes: the fixed half and the
// moving half of a duckbill punch (the study's "dynamic hole-forming device", hinged to the
// fixed one). Each part keeps the original's triangles on its side, clipped where they cross
// the plane, and gets a cap in the plane, so that both are closed and outward-oriented again.
// Plain geometry on plain data.
#include <cstddef>

#include "geometry/triangle_mesh.hpp"

namespace clod {

/// One side of the split. The first `cap_begin` triangles come from the original surface; the
/// rest are the cap in the plane (what a sheet-metal half does not have: see
/// shell_mass_properties).
struct MeshPart {
  TriangleMesh mesh;
  std::size_t cap_begin = 0;
};

struct MeshSplit {
  MeshPart below;  ///< dot(x − point, normal) ≤ 0
  MeshPart above;  ///< dot(x − point, normal) ≥ 0
};

/// Splits a closed, outward-oriented mesh by the plane through `point` with normal `normal`
/// (any length). Vertices within 1e-9 of the mesh's size from the plane count as on it. Both
/// parts are closed and outward-oriented, their volumes add up to the original's, and the
/// vertices of each cut edge are computed once, so the two caps meet the sides exactly.
/// Throws std::invalid_argument when the plane misses the mesh (one part would be empty),
/// holds one of its faces, or cuts it in a section the cap cannot close (a loop that touches
/// itself, or one with holes: the message says which).
MeshSplit split_mesh(const TriangleMesh& mesh, const Vec3& point, const Vec3& normal);

}  // namespace clod
