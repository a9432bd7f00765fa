#pragma once
// Closest point on a triangle to a point, with the feature (face, edge or vertex) it lies on.
//
// Ericson, "Real-Time Collision Detection" (2005), §5.1.5 ClosestPtPointTriangle: the plane of
// triangle abc is split into seven Voronoi regions (3 vertices, 3 edges, the face). The tests
// use only dot products of the edge vectors with p − corner:
//   d1 = ab·ap, d2 = ac·ap, d3 = ab·bp, d4 = ac·bp, d5 = ab·cp, d6 = ac·cp,
//   vc = d1 d4 − d3 d2, vb = d5 d2 − d1 d6, va = d3 d6 − d5 d4
// (va, vb, vc are the barycentric weights times twice the area squared, with p projected).
// Vertex region a: d1 ≤ 0 and d2 ≤ 0; b: d3 ≥ 0 and d4 ≤ d3; c: d6 ≥ 0 and d5 ≤ d6.
// Edge ab: vc ≤ 0, d1 ≥ 0, d3 ≤ 0; edge ac: vb ≤ 0, d2 ≥ 0, d6 ≤ 0;
// edge bc: va ≤ 0, d4 − d3 ≥ 0, d5 − d6 ≥ 0. Otherwise the face: barycentric (u, v, w) =
// (va, vb, vc) / (va + vb + vc).
//
// Feature numbering follows the triangle's corners a = 0, b = 1, c = 2: vertex k is corner k,
// edge k runs from corner k to corner k+1 (edge 0 = ab, edge 1 = bc, edge 2 = ca). Contact
// code uses the feature to count a contact at an edge or vertex shared by several triangles
// once only.
#include <cstdint>

#include "math/hd.hpp"
#include "math/vec3.hpp"

namespace clod {

enum class TriangleFeature : std::uint8_t {
  face = 0,
  edge0 = 1,  ///< a–b
  edge1 = 2,  ///< b–c
  edge2 = 3,  ///< c–a
  vertex0 = 4,
  vertex1 = 5,
  vertex2 = 6,
};

CLOD_HD bool is_edge(TriangleFeature f) {
  return f == TriangleFeature::edge0 || f == TriangleFeature::edge1 || f == TriangleFeature::edge2;
}
CLOD_HD bool is_vertex(TriangleFeature f) {
  return static_cast<std::uint8_t>(f) >= 4;
}
/// k of edge k or vertex k; −1 for the face.
CLOD_HD int feature_index(TriangleFeature f) {
  const int i = static_cast<int>(f);
  return i == 0 ? -1 : (i <= 3 ? i - 1 : i - 4);
}

struct ClosestPoint {
  Vec3 point;               ///< closest point of the (closed) triangle to the query point
  TriangleFeature feature;  ///< where it lies: face interior, an edge interior or a corner
};

/// Closest point of triangle abc to p (any orientation). A degenerate (zero-area) triangle
/// gets the closest point of its longest side; such triangles are rejected when meshes are
/// checked, this only keeps the result finite.
CLOD_HD ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                               const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, TriangleFeature::vertex0};

  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, TriangleFeature::vertex1};

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);  // d1 − d3 = |ab|² > 0 here
    return {a + v * ab, TriangleFeature::edge0};
  }

  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, TriangleFeature::vertex2};

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);  // d2 − d6 = |ac|² > 0 here
    return {a + w * ac, TriangleFeature::edge2};
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), TriangleFeature::edge1};
  }

  const double sum = va + vb + vc;
  if (!(sum > 0.0)) {
    // Degenerate triangle: all three corners on a line. Its longest side covers it.
    const Vec3 bc = c - b;
    const double lab = norm2(ab), lbc = norm2(bc), lca = norm2(ac);
    Vec3 s0 = a, s1 = b;
    TriangleFeature f = TriangleFeature::edge0;
    if (lbc >= lab && lbc >= lca) {
      s0 = b;
      s1 = c;
      f = TriangleFeature::edge1;
    } else if (lca >= lab) {
      s0 = c;
      s1 = a;
      f = TriangleFeature::edge2;
    }
    const Vec3 d = s1 - s0;
    const double l2 = norm2(d);
    const double t = l2 > 0.0 ? dot(p - s0, d) / l2 : 0.0;
    return {s0 + (t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t)) * d, f};
  }
  const double v = vb / sum, w = vc / sum;
  return {a + v * ab + w * ac, TriangleFeature::face};
}

}  // namespace clod
