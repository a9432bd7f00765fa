#pragma once
// TriangleMesh: an indexed triangle surface (a tool, a wall, a bin), SI metres.
//
// Convention: each triangle lists its vertices counter-clockwise seen from outside, so that
// n = (b − a) × (c − a) points out of the body (STL's convention). A closed mesh then has a
// positive signed volume V = Σ a · (b × c) / 6 (divergence theorem over the tetrahedra that
// each triangle spans with the origin). Open surfaces (a funnel) document which side their
// normals face.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "math/quat.hpp"
#include "math/vec3.hpp"

namespace clod {

/// Three vertex indices, counter-clockwise seen from outside.
using TriangleIndices = std::array<std::uint32_t, 3>;

struct TriangleMesh {
  std::vector<Vec3> vertices;              ///< positions (m)
  std::vector<TriangleIndices> triangles;  ///< counter-clockwise seen from outside
  int material = 0;                        ///< index into the material table
};

/// Axis-aligned bounding box; an empty mesh gives min = max = 0.
struct Aabb {
  Vec3 min, max;
  Vec3 size() const { return max - min; }
  Vec3 center() const { return 0.5 * (min + max); }
};

// ---- per-triangle and whole-mesh measures --------------------------------------------------

/// (b − a) × (c − a): along the outward normal, with length twice the area.
Vec3 triangle_area_vector(const TriangleMesh& mesh, std::size_t t);
/// Unit outward normal; the zero vector for a degenerate (zero-area) triangle.
Vec3 triangle_normal(const TriangleMesh& mesh, std::size_t t);
/// Area (m²) = |(b − a) × (c − a)| / 2.
double triangle_area(const TriangleMesh& mesh, std::size_t t);

Aabb bounding_box(const TriangleMesh& mesh);
/// Σ areas (m²).
double surface_area(const TriangleMesh& mesh);
/// Signed enclosed volume (m³), Σ a · (b × c) / 6: positive for a closed, outward-oriented
/// mesh, negative for an inverted one; independent of the origin only for closed meshes.
double signed_volume(const TriangleMesh& mesh);

// ---- transforms (all in place) -------------------------------------------------------------

void translate(TriangleMesh& mesh, const Vec3& offset);
/// Rotates every vertex by unit quaternion q about the point `center`.
void rotate(TriangleMesh& mesh, const Quat& q, const Vec3& center = {});
/// Rotation by `angle` (rad, right-handed) about `axis` through `center`.
void rotate(TriangleMesh& mesh, const Vec3& axis, double angle, const Vec3& center = {});
/// Rigid motion x → rotate(q, x) + offset (rotation about the origin first, then translation).
void transform(TriangleMesh& mesh, const Quat& q, const Vec3& offset);
/// Uniform scale about `center` (CAD millimetres to metres: 0.001). Throws
/// std::invalid_argument unless s is finite and non-zero; a negative s mirrors the mesh and
/// the triangles are reversed so that normals still point out.
void scale(TriangleMesh& mesh, double s, const Vec3& center = {});
/// Per-axis scale about `center`; an odd number of negative factors mirrors the mesh and
/// reverses the triangles (normals stay outward). Throws std::invalid_argument on a zero or
/// non-finite factor.
void scale(TriangleMesh& mesh, const Vec3& factors, const Vec3& center = {});
/// Reverses every triangle (a, b, c) → (a, c, b): normals flip, the signed volume changes sign.
void flip_orientation(TriangleMesh& mesh);
/// Appends `other`'s vertices and triangles (indices shifted); `mesh.material` is kept.
void append(TriangleMesh& mesh, const TriangleMesh& other);

// ---- topology ------------------------------------------------------------------------------

struct WeldStats {
  std::size_t merged_vertices = 0;    ///< vertices that were replaced by an earlier one
  std::size_t dropped_triangles = 0;  ///< triangles that lost a corner (two merged vertices)
  std::size_t unused_vertices = 0;    ///< vertices no triangle uses, removed
};

/// Merges vertices closer than `tolerance` (m; 0 = bitwise equal coordinates, with −0 == +0)
/// into the one that appears first, drops the triangles that collapse (two corners merged),
/// and removes unused vertices, keeping the first-appearance order. Deterministic. Needed
/// before checking topology of a triangle soup (STL stores each triangle's corners apart).
WeldStats weld_vertices(TriangleMesh& mesh, double tolerance);

/// What check_closed_and_oriented / check_oriented_surface found. `ok` is true only when no
/// problem was found; `message` then is empty, otherwise it has one sentence per problem
/// (with an example edge or triangle and what to do).
struct MeshCheck {
  bool ok = true;
  std::string message;
  std::size_t invalid_indices = 0;       ///< triangles that refer to a missing vertex
  std::size_t degenerate_triangles = 0;  ///< repeated corner or zero area
  std::size_t open_edges = 0;            ///< edges used by one triangle only (boundary)
  std::size_t non_manifold_edges = 0;    ///< edges shared by more than two triangles
  std::size_t misoriented_edges = 0;     ///< edges traversed twice in the same direction
  bool inverted = false;                 ///< closed and consistent, but negative volume
  double volume = 0.0;                   ///< signed volume (m³), meaningful when closed
};

/// A solid tool or wall: every edge shared by exactly two triangles that traverse it in
/// opposite directions (closed, manifold, consistently oriented), no degenerate triangle, and
/// a positive signed volume (normals point out).
MeshCheck check_closed_and_oriented(const TriangleMesh& mesh);

/// An open surface (a funnel, a bin without walls' thickness): as above, except that edges
/// used once (the rim) are allowed and the volume is not judged.
MeshCheck check_oriented_surface(const TriangleMesh& mesh);

}  // namespace clod
