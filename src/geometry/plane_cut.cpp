#include "geometry/plane_cut.hpp"

namespace clod {

std::vector<Segment> cut_by_plane(const std::vector<Vec3>& vertices,
                                  const std::vector<TriangleIndices>& triangles, const Vec3& point,
                                  const Vec3& normal) {
  std::vector<Segment> segments;
  for (const TriangleIndices& t : triangles) {
    const Vec3 p[3] = {vertices[t[0]], vertices[t[1]], vertices[t[2]]};
    double s[3];
    for (int k = 0; k < 3; ++k) s[k] = dot(p[k] - point, normal);
    // The crossings of the three edges whose ends lie on opposite sides (0 counts as +).
    Vec3 ends[2];
    int found = 0;
    for (int k = 0; k < 3; ++k) {
      const int l = (k + 1) % 3;
      const bool pk = s[k] >= 0.0, pl = s[l] >= 0.0;
      if (pk == pl) continue;
      const double f = s[k] / (s[k] - s[l]);
      if (found < 2) ends[found] = p[k] + f * (p[l] - p[k]);
      ++found;
    }
    if (found == 2) segments.push_back({ends[0], ends[1]});
  }
  return segments;
}

}  // namespace clod
