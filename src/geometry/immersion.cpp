#include "geometry/immersion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace clod {

namespace {

// A triangle clipped by z < level: 0, 3 or 4 corners, in the triangle's order (so its normal
// keeps the triangle's orientation). Sutherland–Hodgman against one plane. A corner on the plane
// counts as outside, so a face lying in the plane (a punch's root face at the soil line) is part
// of the section, not of the wetted surface; an edge to such a corner still ends on it.
struct Clipped {
  Vec3 p[4];
  int n = 0;
};

Clipped clip_below(const Vec3& a, const Vec3& b, const Vec3& c, double level) {
  Clipped out;
  const Vec3 in[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    const Vec3& p = in[k];
    const Vec3& q = in[(k + 1) % 3];
    const bool p_in = p.z < level, q_in = q.z < level;
    if (p_in) out.p[out.n++] = p;
    if (p_in != q_in) {
      const double t = (level - p.z) / (q.z - p.z);
      Vec3 x = p + (q - p) * t;
      x.z = level;  // on the plane exactly, whatever the round-off
      out.p[out.n++] = x;
    }
  }
  return out;
}

// Length of the union of intervals (sorts them).
double union_length(std::vector<std::pair<double, double>>& intervals) {
  std::sort(intervals.begin(), intervals.end());
  double total = 0.0, lo = 0.0, hi = 0.0;
  bool open = false;
  for (const auto& [a, b] : intervals) {
    if (!open || a > hi) {
      if (open) total += hi - lo;
      lo = a;
      hi = b;
      open = true;
    } else {
      hi = std::max(hi, b);
    }
  }
  return open ? total + (hi - lo) : 0.0;
}

}  // namespace

Immersion immersed_part(const TriangleMesh& mesh, double level, const Vec3& along, int rows) {
  if (rows < 1) throw std::invalid_argument("immersed_part: rows must be >= 1");
  const double along_norm = norm(along);
  if (!(along_norm > 0.0)) throw std::invalid_argument("immersed_part: `along` must not be zero");
  // Projection plane ⟂ d with axes e1 (across) and e2 (scan direction, z's projection when it
  // has one, so that the rows run parallel to the soil line for a horizontal `along`).
  const Vec3 d = along / along_norm;
  Vec3 e2 = Vec3{0, 0, 1} - d * d.z;
  if (norm(e2) < 1e-6) e2 = Vec3{1, 0, 0} - d * d.x;
  e2 = e2 / norm(e2);
  const Vec3 e1 = cross(e2, d);

  Immersion m;
  const Vec3 o{0.0, 0.0, level};
  double section = 0.0;
  // The clipped triangles (fanned), projected: (u, v) corners.
  std::vector<std::array<std::pair<double, double>, 3>> shadow;
  for (const TriangleIndices& t : mesh.triangles) {
    const Clipped c =
        clip_below(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]], level);
    for (int k = 1; k + 1 < c.n; ++k) {
      const Vec3 a = c.p[0] - o, b = c.p[k] - o, e = c.p[k + 1] - o;
      const Vec3 area2 = cross(b - a, e - a);
      m.volume += dot(a, cross(b, e)) / 6.0;
      m.wetted_area += 0.5 * norm(area2);
      section -= 0.5 * area2.z;
      shadow.push_back({{{dot(c.p[0], e1), dot(c.p[0], e2)},
                         {dot(c.p[k], e1), dot(c.p[k], e2)},
                         {dot(c.p[k + 1], e1), dot(c.p[k + 1], e2)}}});
    }
  }
  m.waterline_area = std::max(0.0, section);
  if (shadow.empty()) return m;

  double v_min = shadow.front()[0].second, v_max = v_min;
  for (const auto& tri : shadow)
    for (const auto& [u, v] : tri) {
      v_min = std::min(v_min, v);
      v_max = std::max(v_max, v);
    }
  const double h = (v_max - v_min) / rows;
  if (!(h > 0.0)) return m;
  // Per scan line (at the middle of its row), the u-interval each projected triangle covers.
  std::vector<std::vector<std::pair<double, double>>> row(static_cast<std::size_t>(rows));
  for (const auto& tri : shadow) {
    double lo = tri[0].second, hi = lo;
    for (const auto& corner : tri) {
      lo = std::min(lo, corner.second);
      hi = std::max(hi, corner.second);
    }
    const int j0 = std::max(0, static_cast<int>(std::ceil((lo - v_min) / h - 0.5)));
    const int j1 = std::min(rows - 1, static_cast<int>(std::floor((hi - v_min) / h - 0.5)));
    for (int j = j0; j <= j1; ++j) {
      const double v = v_min + (j + 0.5) * h;
      double u_lo = 0.0, u_hi = 0.0;
      bool hit = false;
      for (int k = 0; k < 3; ++k) {
        const auto [ua, va] = tri[k];
        const auto [ub, vb] = tri[(k + 1) % 3];
        if ((va - v) * (vb - v) > 0.0 || va == vb) continue;  // edge does not cross the line
        const double u = ua + (ub - ua) * (v - va) / (vb - va);
        u_lo = hit ? std::min(u_lo, u) : u;
        u_hi = hit ? std::max(u_hi, u) : u;
        hit = true;
      }
      if (hit && u_hi > u_lo) row[static_cast<std::size_t>(j)].emplace_back(u_lo, u_hi);
    }
  }
  for (auto& intervals : row) m.frontal_area += union_length(intervals) * h;
  return m;
}

Immersion immersion_from_tip(const TriangleMesh& mesh, double depth, int rows) {
  return immersed_part(mesh, bounding_box(mesh).min.z + depth, {1, 0, 0}, rows);
}

}  // namespace clod
