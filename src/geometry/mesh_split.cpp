#include "geometry/mesh_split.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace clod {
namespace {

struct Point2 {
  double u = 0.0, v = 0.0;
};

double orient(const Point2& a, const Point2& b, const Point2& c) {
  return (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
}

// Inside or on the triangle (a, b, c), counter-clockwise; `tol` is in the units of orient().
bool in_triangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c, double tol) {
  return orient(a, b, p) >= -tol && orient(b, c, p) >= -tol && orient(c, a, p) >= -tol;
}

// Ear clipping of one simple polygon, counter-clockwise in 2D. A vertex on the diagonal of an
// ear (a collinear run along a side of the section) rules the ear out, so the cap meets every
// vertex of the sides and the part stays closed. O(n²) per ear: sections have tens of vertices.
std::vector<TriangleIndices> clip_ears(std::vector<std::uint32_t> loop,
                                       const std::vector<Point2>& at, double tol) {
  std::vector<TriangleIndices> out;
  while (loop.size() > 3) {
    const std::size_t n = loop.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const std::uint32_t a = loop[(i + n - 1) % n], b = loop[i], c = loop[(i + 1) % n];
      if (orient(at[a], at[b], at[c]) <= tol) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (const std::uint32_t q : loop) {
        if (q == a || q == b || q == c) continue;
        if (in_triangle(at[q], at[a], at[b], at[c], tol)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) {
      throw std::invalid_argument(
          "split_mesh: the section has no ear left to close (a loop that crosses itself); split "
          "the mesh by a plane that cuts it in simple outlines");
    }
  }
  if (orient(at[loop[0]], at[loop[1]], at[loop[2]]) <= tol) {
    throw std::invalid_argument(
        "split_mesh: the section closes in a flat triangle; split the mesh by a plane that cuts "
        "it in outlines with an area");
  }
  out.push_back({loop[0], loop[1], loop[2]});
  return out;
}

// An orthonormal (u, v) with u × v = w (w of unit length).
std::pair<Vec3, Vec3> plane_basis(const Vec3& w) {
  const Vec3 helper = std::fabs(w.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalized_or_zero(cross(helper, w));
  return {u, cross(w, u)};
}

// The part of the shared vertex soup on one side, with its cap; `cap_normal` points out of it.
MeshPart build_part(const std::vector<Vec3>& soup, const std::vector<TriangleIndices>& side,
                    const Vec3& cap_normal, double length_scale, int material) {
  // Boundary edges: those whose reverse the side does not have. The original was closed, so
  // they are the cut, in the plane.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const TriangleIndices& t : side) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  std::map<std::uint32_t, std::uint32_t> next;
  for (const auto& [edge, count] : directed) {
    if (directed.count({edge.second, edge.first})) continue;
    if (count != 1 || !next.emplace(edge.first, edge.second).second) {
      throw std::invalid_argument(
          "split_mesh: the section touches itself at a vertex; move the plane off that vertex");
    }
  }
  const auto [u, v] = plane_basis(cap_normal);
  std::vector<Point2> at(soup.size());
  for (const auto& [a, b] : next) at[a] = {dot(soup[a], u), dot(soup[a], v)};
  const double tol = 1e-14 * length_scale * length_scale;

  std::vector<TriangleIndices> cap;
  while (!next.empty()) {
    // The cut runs around the section as the sides' triangles traverse their edges; the cap
    // traverses each edge the other way.
    std::vector<std::uint32_t> loop;
    const std::uint32_t start = next.begin()->first;
    std::uint32_t at_vertex = start;
    do {
      const auto it = next.find(at_vertex);
      if (it == next.end()) {
        throw std::invalid_argument(
            "split_mesh: the section does not close (the mesh is not closed); check it first");
      }
      loop.push_back(at_vertex);
      at_vertex = it->second;
      next.erase(it);
    } while (at_vertex != start);
    std::reverse(loop.begin(), loop.end());
    double twice_area = 0.0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Point2& p = at[loop[i]];
      const Point2& q = at[loop[(i + 1) % loop.size()]];
      twice_area += p.u * q.v - q.u * p.v;
    }
    if (twice_area <= 0.0) {
      throw std::invalid_argument(
          "split_mesh: the section has a hole (a hollow part, or a loop inside another); the "
          "cap cannot close it: split a solid part");
    }
    for (const TriangleIndices& t : clip_ears(loop, at, tol)) cap.push_back(t);
  }

  // Compact the vertices the part uses, keeping the soup's order (deterministic).
  MeshPart part;
  part.mesh.material = material;
  std::vector<std::uint32_t> index(soup.size(), UINT32_MAX);
  auto add = [&](const TriangleIndices& t) {
    TriangleIndices r{};
    for (int k = 0; k < 3; ++k) {
      if (index[t[k]] == UINT32_MAX) {
        index[t[k]] = static_cast<std::uint32_t>(part.mesh.vertices.size());
        part.mesh.vertices.push_back(soup[t[k]]);
      }
      r[k] = index[t[k]];
    }
    part.mesh.triangles.push_back(r);
  };
  for (const TriangleIndices& t : side) add(t);
  part.cap_begin = part.mesh.triangles.size();
  for (const TriangleIndices& t : cap) add(t);
  return part;
}

}  // namespace

MeshSplit split_mesh(const TriangleMesh& mesh, const Vec3& point, const Vec3& normal) {
  const Vec3 n = normalized_or_zero(normal);
  if (norm2(n) == 0.0) throw std::invalid_argument("split_mesh: the plane's normal is zero");
  const Vec3 size = bounding_box(mesh).size();
  const double scale = std::max({size.x, size.y, size.z});
  const double snap = 1e-9 * scale;

  std::vector<Vec3> soup = mesh.vertices;
  std::vector<double> s(soup.size());
  bool any_below = false, any_above = false;
  for (std::size_t i = 0; i < soup.size(); ++i) {
    s[i] = dot(soup[i] - point, n);
    if (std::fabs(s[i]) < snap) s[i] = 0.0;
    any_below = any_below || s[i] < 0.0;
    any_above = any_above || s[i] > 0.0;
  }
  if (!any_below || !any_above) {
    throw std::invalid_argument(
        "split_mesh: the plane does not cut the mesh (all of it lies on one side); move the "
        "plane into the mesh");
  }

  // One new vertex per cut edge, computed from the edge's ends in index order, so that both
  // triangles along the edge, and both parts, share it exactly.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> cut;
  auto crossing = [&](std::uint32_t i, std::uint32_t j) {
    const std::pair<std::uint32_t, std::uint32_t> key{std::min(i, j), std::max(i, j)};
    const auto found = cut.find(key);
    if (found != cut.end()) return found->second;
    const double f = s[key.first] / (s[key.first] - s[key.second]);
    soup.push_back(soup[key.first] + f * (soup[key.second] - soup[key.first]));
    s.push_back(0.0);
    const auto index = static_cast<std::uint32_t>(soup.size() - 1);
    cut.emplace(key, index);
    return index;
  };

  std::vector<TriangleIndices> sides[2];  // 0: below, 1: above
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const TriangleIndices& tri = mesh.triangles[t];
    if (s[tri[0]] == 0.0 && s[tri[1]] == 0.0 && s[tri[2]] == 0.0) {
      throw std::invalid_argument("split_mesh: triangle " + std::to_string(t) +
                                  " lies in the plane; move the plane off the mesh's faces");
    }
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? -1.0 : 1.0;
      std::uint32_t polygon[4];
      int count = 0;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
        const double sa = sign * s[a], sb = sign * s[b];
        if (sa >= 0.0) polygon[count++] = a;
        if ((sa > 0.0 && sb < 0.0) || (sa < 0.0 && sb > 0.0)) polygon[count++] = crossing(a, b);
      }
      for (int k = 1; k + 1 < count; ++k) {
        sides[side].push_back({polygon[0], polygon[k], polygon[k + 1]});
      }
    }
  }
  MeshSplit out;
  out.below = build_part(soup, sides[0], n, scale, mesh.material);
  out.above = build_part(soup, sides[1], -1.0 * n, scale, mesh.material);
  return out;
}

}  // namespace clod
