#pragma once
// Small hand-made meshes whose every number is known.
#include "geometry/triangle_mesh.hpp"

namespace clod::test {

/// The cube [0, a]³: 8 vertices, 12 triangles counter-clockwise seen from outside.
inline TriangleMesh cube(double a = 1.0) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {a, 0, 0}, {a, a, 0}, {0, a, 0},
                {0, 0, a}, {a, 0, a}, {a, a, a}, {0, a, a}};
  m.triangles = {
      {0, 2, 1}, {0, 3, 2},  // z = 0, normal −z
      {4, 5, 6}, {4, 6, 7},  // z = a, normal +z
      {0, 1, 5}, {0, 5, 4},  // y = 0, normal −y
      {3, 7, 6}, {3, 6, 2},  // y = a, normal +y
      {0, 4, 7}, {0, 7, 3},  // x = 0, normal −x
      {1, 2, 6}, {1, 6, 5},  // x = a, normal +x
  };
  return m;
}

/// The corner tetrahedron (0, e_x, e_y, e_z): volume 1/6.
inline TriangleMesh tetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

/// The same mesh as a triangle soup: three fresh vertices per triangle (as STL stores it).
inline TriangleMesh soup(const TriangleMesh& mesh) {
  TriangleMesh s;
  for (const TriangleIndices& t : mesh.triangles) {
    const auto i = static_cast<std::uint32_t>(s.vertices.size());
    for (const std::uint32_t k : t) s.vertices.push_back(mesh.vertices[k]);
    s.triangles.push_back({i, i + 1, i + 2});
  }
  return s;
}

}  // namespace clod::test
