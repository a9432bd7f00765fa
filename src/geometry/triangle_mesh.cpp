#include "geometry/triangle_mesh.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace clod {

namespace {

const Vec3& corner(const TriangleMesh& mesh, std::size_t t, int k) {
  return mesh.vertices[mesh.triangles[t][static_cast<std::size_t>(k)]];
}

std::string format_vertex(const TriangleMesh& mesh, std::uint32_t i) {
  char buffer[128];
  const Vec3& p = mesh.vertices[i];
  std::snprintf(buffer, sizeof buffer, "vertex %u (%.6g, %.6g, %.6g)", i, p.x, p.y, p.z);
  return buffer;
}

std::string format_count(std::size_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

// splitmix64 finaliser: a good spread of the coordinate bits before the table takes its modulo.
std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}

struct Key3Hash {
  std::size_t operator()(const std::array<std::uint64_t, 3>& k) const {
    return static_cast<std::size_t>(mix(k[0] ^ mix(k[1] ^ mix(k[2]))));
  }
};

std::int64_t cell_of(double x, double cell) {
  const double c = std::floor(x / cell);
  constexpr double limit = 4.0e18;  // inside int64; only absurd tolerance/coordinate ratios clamp
  return static_cast<std::int64_t>(std::clamp(c, -limit, limit));
}

// For each vertex, the index of the vertex that replaces it (itself when kept).
std::vector<std::uint32_t> representatives(const std::vector<Vec3>& v, double tolerance) {
  std::vector<std::uint32_t> rep(v.size());
  if (tolerance == 0.0) {
    // Bitwise-equal coordinates; adding +0.0 turns −0.0 into +0.0 so that the two compare equal.
    std::unordered_map<std::array<std::uint64_t, 3>, std::uint32_t, Key3Hash> first;
    first.reserve(v.size());
    for (std::uint32_t i = 0; i < v.size(); ++i) {
      const std::array<std::uint64_t, 3> key{std::bit_cast<std::uint64_t>(v[i].x + 0.0),
                                             std::bit_cast<std::uint64_t>(v[i].y + 0.0),
                                             std::bit_cast<std::uint64_t>(v[i].z + 0.0)};
      rep[i] = first.emplace(key, i).first->second;
    }
    return rep;
  }
  // Grid of cell size = tolerance: a vertex within the tolerance of p lies in p's cell or one
  // of its 26 neighbours. Each cell lists the kept vertices in it; p joins the lowest-index
  // kept vertex within the tolerance, so the result does not depend on hash-table order.
  std::unordered_map<std::array<std::uint64_t, 3>, std::vector<std::uint32_t>, Key3Hash> grid;
  grid.reserve(v.size());
  const double tol2 = tolerance * tolerance;
  for (std::uint32_t i = 0; i < v.size(); ++i) {
    const std::int64_t cx = cell_of(v[i].x, tolerance), cy = cell_of(v[i].y, tolerance),
                       cz = cell_of(v[i].z, tolerance);
    std::uint32_t best = i;
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it =
              grid.find({static_cast<std::uint64_t>(cx + dx), static_cast<std::uint64_t>(cy + dy),
                         static_cast<std::uint64_t>(cz + dz)});
          if (it == grid.end()) continue;
          for (const std::uint32_t j : it->second)
            if (j < best && norm2(v[i] - v[j]) <= tol2) best = j;
        }
    rep[i] = best;
    if (best == i)
      grid[{static_cast<std::uint64_t>(cx), static_cast<std::uint64_t>(cy),
            static_cast<std::uint64_t>(cz)}]
          .push_back(i);
  }
  return rep;
}

bool is_degenerate(const TriangleMesh& mesh, std::size_t t) {
  const TriangleIndices& tri = mesh.triangles[t];
  if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) return true;
  const Vec3 &a = corner(mesh, t, 0), &b = corner(mesh, t, 1), &c = corner(mesh, t, 2);
  // Zero area relative to the triangle's own size: |(b−a)×(c−a)| = longest edge × height,
  // so this flags a height below 1e-12 of the longest edge (and coincident corners).
  const double longest2 = std::max({norm2(b - a), norm2(c - b), norm2(a - c)});
  return !(norm(cross(b - a, c - a)) > 1e-12 * longest2);
}

// One use of an undirected edge by a triangle; `forward` when it runs from the lower vertex
// index to the higher.
struct EdgeUse {
  std::uint64_t key;
  std::uint32_t triangle;
  bool forward;
};

MeshCheck check_mesh(const TriangleMesh& mesh, bool closed) {
  MeshCheck check;
  std::vector<std::string> problems;
  std::string invalid_example;
  const std::size_t nv = mesh.vertices.size();

  if (mesh.triangles.empty()) {
    check.ok = false;
    check.message = "the mesh has no triangles; give a file or shape with at least one triangle";
    return check;
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const std::uint32_t i : mesh.triangles[t]) {
      if (i >= nv) {
        if (check.invalid_indices++ == 0)
          invalid_example = "triangle " + std::to_string(t) + " uses vertex " + std::to_string(i) +
                            ", but the mesh has only " + std::to_string(nv) + " vertices";
        break;
      }
    }
  }
  if (check.invalid_indices > 0) {
    check.ok = false;
    check.message = format_count(check.invalid_indices, "triangle refers", "triangles refer") +
                    " to vertices that do not exist (e.g. " + invalid_example +
                    "); the mesh data is corrupt: regenerate or re-export it";
    return check;
  }

  std::string degenerate_example;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!is_degenerate(mesh, t)) continue;
    if (check.degenerate_triangles++ == 0) {
      const TriangleIndices& tri = mesh.triangles[t];
      degenerate_example = "triangle " + std::to_string(t) + " with " +
                           format_vertex(mesh, tri[0]) + ", " + format_vertex(mesh, tri[1]) + ", " +
                           format_vertex(mesh, tri[2]);
    }
  }

  std::vector<EdgeUse> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const TriangleIndices& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tri[static_cast<std::size_t>(k)];
      const std::uint32_t b = tri[static_cast<std::size_t>((k + 1) % 3)];
      if (a == b) continue;  // a degenerate triangle's collapsed edge, reported above
      const std::uint64_t lo = std::min(a, b), hi = std::max(a, b);
      edges.push_back({(lo << 32) | hi, t, a < b});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.key != y.key ? x.key < y.key : x.triangle < y.triangle;
  });

  std::string open_example, non_manifold_example, misoriented_example;
  auto edge_text = [&](const EdgeUse& e) {
    const auto lo = static_cast<std::uint32_t>(e.key >> 32);
    const auto hi = static_cast<std::uint32_t>(e.key & 0xffffffffu);
    const std::uint32_t from = e.forward ? lo : hi, to = e.forward ? hi : lo;
    return "the edge from " + format_vertex(mesh, from) + " to " + format_vertex(mesh, to);
  };
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    const std::size_t uses = j - i;
    if (uses == 1) {
      if (check.open_edges++ == 0)
        open_example = edge_text(edges[i]) + " of triangle " + std::to_string(edges[i].triangle);
    } else if (uses > 2) {
      if (check.non_manifold_edges++ == 0) {
        non_manifold_example =
            edge_text(edges[i]) + " is used by " + std::to_string(uses) + " triangles:";
        for (std::size_t k = i; k < j && k < i + 4; ++k)
          non_manifold_example += " " + std::to_string(edges[k].triangle);
        if (uses > 4) non_manifold_example += " ...";
      }
    } else if (edges[i].forward == edges[i + 1].forward) {
      if (check.misoriented_edges++ == 0)
        misoriented_example = edge_text(edges[i]) + " in triangles " +
                              std::to_string(edges[i].triangle) + " and " +
                              std::to_string(edges[i + 1].triangle);
    }
    i = j;
  }

  check.volume = signed_volume(mesh);
  if (check.degenerate_triangles > 0)
    problems.push_back(format_count(check.degenerate_triangles, "degenerate triangle has",
                                    "degenerate triangles have") +
                       " zero area (e.g. " + degenerate_example +
                       "); remove them, e.g. by welding their vertices, or re-export the mesh");
  if (closed && check.open_edges > 0)
    problems.push_back(
        "the mesh is not closed: " +
        format_count(check.open_edges, "edge belongs", "edges belong") +
        " to only one triangle (e.g. " + open_example +
        "); close the holes in the CAD model, or, if vertices that should coincide differ "
        "slightly, weld them with a merge tolerance (STL import: merge_tolerance); a surface "
        "that is open on purpose must be declared as an open surface");
  if (check.non_manifold_edges > 0)
    problems.push_back(
        "the mesh is non-manifold: " +
        format_count(check.non_manifold_edges, "edge is", "edges are") +
        " shared by more than two triangles (e.g. " + non_manifold_example +
        "); a tool must be one surface: separate touching parts, remove internal or duplicate "
        "faces");
  if (check.misoriented_edges > 0)
    problems.push_back(
        "the orientation is inconsistent: " +
        format_count(check.misoriented_edges, "edge is", "edges are") +
        " traversed twice in the same direction (e.g. " + misoriented_example +
        "), so some triangles face the other way; make every triangle counter-clockwise seen "
        "from outside (re-export with consistent normals, or unify normals in a mesh repair "
        "tool)");
  const bool watertight = check.open_edges == 0 && check.non_manifold_edges == 0 &&
                          check.misoriented_edges == 0 && check.degenerate_triangles == 0;
  if (closed && watertight) {
    const Vec3 size = bounding_box(mesh).size();
    const double scale = norm(size);
    char buffer[256];
    if (!(std::abs(check.volume) > 1e-12 * scale * scale * scale)) {
      std::snprintf(buffer, sizeof buffer,
                    "the closed mesh encloses no volume (signed volume %.6g m^3): it is flat or "
                    "folded onto itself; a tool needs a solid body",
                    check.volume);
      problems.push_back(buffer);
    } else if (check.volume < 0.0) {
      check.inverted = true;
      std::snprintf(buffer, sizeof buffer,
                    "the mesh is inverted: its signed volume is %.6g m^3 < 0, so its normals "
                    "point inward (triangles are clockwise seen from outside); reverse the "
                    "triangles (flip_orientation) or re-export with outward normals",
                    check.volume);
      problems.push_back(buffer);
    }
  }
  check.ok = problems.empty();
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (i > 0) check.message += "; ";
    check.message += problems[i];
  }
  return check;
}

}  // namespace

Vec3 triangle_area_vector(const TriangleMesh& mesh, std::size_t t) {
  const Vec3& a = corner(mesh, t, 0);
  return cross(corner(mesh, t, 1) - a, corner(mesh, t, 2) - a);
}

Vec3 triangle_normal(const TriangleMesh& mesh, std::size_t t) {
  return normalized_or_zero(triangle_area_vector(mesh, t));
}

double triangle_area(const TriangleMesh& mesh, std::size_t t) {
  return 0.5 * norm(triangle_area_vector(mesh, t));
}

Aabb bounding_box(const TriangleMesh& mesh) {
  if (mesh.vertices.empty()) return {};
  Aabb box{mesh.vertices.front(), mesh.vertices.front()};
  for (const Vec3& p : mesh.vertices) {
    for (int axis = 0; axis < 3; ++axis) {
      box.min[axis] = std::min(box.min[axis], p[axis]);
      box.max[axis] = std::max(box.max[axis], p[axis]);
    }
  }
  return box;
}

double surface_area(const TriangleMesh& mesh) {
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) area += triangle_area(mesh, t);
  return area;
}

double signed_volume(const TriangleMesh& mesh) {
  // Relative to the box centre rather than the origin: the same value for a closed mesh, with
  // less cancellation for a small part far from the origin.
  const Vec3 o = bounding_box(mesh).center();
  double six_v = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    six_v += dot(corner(mesh, t, 0) - o, cross(corner(mesh, t, 1) - o, corner(mesh, t, 2) - o));
  return six_v / 6.0;
}

void translate(TriangleMesh& mesh, const Vec3& offset) {
  for (Vec3& p : mesh.vertices) p += offset;
}

void rotate(TriangleMesh& mesh, const Quat& q, const Vec3& center) {
  for (Vec3& p : mesh.vertices) p = center + clod::rotate(q, p - center);
}

void rotate(TriangleMesh& mesh, const Vec3& axis, double angle, const Vec3& center) {
  rotate(mesh, from_axis_angle(axis, angle), center);
}

void transform(TriangleMesh& mesh, const Quat& q, const Vec3& offset) {
  for (Vec3& p : mesh.vertices) p = clod::rotate(q, p) + offset;
}

void scale(TriangleMesh& mesh, double s, const Vec3& center) {
  scale(mesh, Vec3{s, s, s}, center);
}

void scale(TriangleMesh& mesh, const Vec3& factors, const Vec3& center) {
  for (int axis = 0; axis < 3; ++axis)
    if (!std::isfinite(factors[axis]) || factors[axis] == 0.0)
      throw std::invalid_argument("mesh scale factors must be finite and non-zero");
  for (Vec3& p : mesh.vertices) {
    const Vec3 d = p - center;
    p = center + Vec3{d.x * factors.x, d.y * factors.y, d.z * factors.z};
  }
  // A mirror (negative determinant) turns counter-clockwise into clockwise: reverse back.
  if (factors.x * factors.y * factors.z < 0.0) flip_orientation(mesh);
}

void flip_orientation(TriangleMesh& mesh) {
  for (TriangleIndices& tri : mesh.triangles) std::swap(tri[1], tri[2]);
}

void append(TriangleMesh& mesh, const TriangleMesh& other) {
  const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const TriangleIndices& tri : other.triangles)
    mesh.triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
}

WeldStats weld_vertices(TriangleMesh& mesh, double tolerance) {
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    throw std::invalid_argument("weld tolerance must be finite and >= 0");
  if (mesh.vertices.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("mesh has more vertices than 32-bit indices can address");
  WeldStats stats;
  const std::vector<std::uint32_t> rep = representatives(mesh.vertices, tolerance);
  for (std::uint32_t i = 0; i < rep.size(); ++i) stats.merged_vertices += rep[i] != i;

  std::vector<TriangleIndices> kept;
  kept.reserve(mesh.triangles.size());
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const TriangleIndices& tri : mesh.triangles) {
    const TriangleIndices r{rep[tri[0]], rep[tri[1]], rep[tri[2]]};
    if (r[0] == r[1] || r[1] == r[2] || r[2] == r[0]) {
      ++stats.dropped_triangles;
      continue;
    }
    for (const std::uint32_t i : r) used[i] = 1;
    kept.push_back(r);
  }
  // Compact: kept vertices in their original order.
  std::vector<std::uint32_t> new_index(mesh.vertices.size(), 0);
  std::vector<Vec3> vertices;
  for (std::uint32_t i = 0; i < mesh.vertices.size(); ++i) {
    if (rep[i] != i) continue;
    if (!used[i]) {
      ++stats.unused_vertices;
      continue;
    }
    new_index[i] = static_cast<std::uint32_t>(vertices.size());
    vertices.push_back(mesh.vertices[i]);
  }
  for (TriangleIndices& tri : kept)
    for (std::uint32_t& i : tri) i = new_index[i];
  mesh.vertices = std::move(vertices);
  mesh.triangles = std::move(kept);
  return stats;
}

MeshCheck check_closed_and_oriented(const TriangleMesh& mesh) {
  return check_mesh(mesh, true);
}

MeshCheck check_oriented_surface(const TriangleMesh& mesh) {
  return check_mesh(mesh, false);
}

}  // namespace clod
