#include "solver/initial_state.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "geometry/closest_point.hpp"
#include "neighbor/cell_grid.hpp"

namespace clod {

namespace {

// Two centres this close (relative to the smaller radius) have no usable contact normal.
constexpr double kCoincident = 1e-9;

int rank(InitialFinding::Kind k) {
  switch (k) {
    case InitialFinding::Kind::kCoincident:
      return 0;
    case InitialFinding::Kind::kBehindWall:
      return 1;
    case InitialFinding::Kind::kInsideMesh:
      return 2;
    default:
      return 3;
  }
}

/// Triangles of one mesh binned into a dense grid over a box: each triangle in every cell that
/// its bounding box, grown by `grow`, touches. With `columns` the z axis has one cell (the
/// columns a vertical ray crosses).
class TriangleBins {
 public:
  TriangleBins(const MeshBody& body, const Vec3& lo, const Vec3& hi, double grow, bool columns) {
    const std::size_t triangles = body.local.triangles.size();
    lo_ = lo;
    // Cells of a few triangles each, never more than a few per triangle (memory stays linear).
    const double max_cells = 4.0 * static_cast<double>(triangles) + 1024.0;
    double size = std::max({hi.x - lo.x, hi.y - lo.y, columns ? 0.0 : hi.z - lo.z}) /
                  std::cbrt(std::max(1.0, static_cast<double>(triangles)));
    // No smaller than the growth: a fine mesh would otherwise put each triangle in many cells.
    size = std::max({size, 2.0 * grow, 1e-12});
    for (;;) {
      double total = 1.0;
      for (int a = 0; a < 3; ++a) {
        dims_[a] = (columns && a == 2) ? 1 : static_cast<int>((hi[a] - lo[a]) / size) + 1;
        total *= dims_[a];
      }
      if (total <= max_cells) break;
      size *= 1.5;
    }
    inv_size_ = 1.0 / size;
    cells_.resize(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2]);
    for (std::size_t t = 0; t < triangles; ++t) {
      const TriangleIndices& tri = body.local.triangles[t];
      std::array<int, 3> c0{}, c1{};
      for (int a = 0; a < 3; ++a) {
        const double mn =
            std::min({body.world[tri[0]][a], body.world[tri[1]][a], body.world[tri[2]][a]}) - grow;
        const double mx =
            std::max({body.world[tri[0]][a], body.world[tri[1]][a], body.world[tri[2]][a]}) + grow;
        c0[a] = clamp_cell(mn, a);
        c1[a] = clamp_cell(mx, a);
      }
      for (int z = c0[2]; z <= c1[2]; ++z)
        for (int y = c0[1]; y <= c1[1]; ++y)
          for (int x = c0[0]; x <= c1[0]; ++x)
            cells_[index(x, y, z)].push_back(static_cast<std::uint32_t>(t));
    }
  }

  /// Triangles binned in the cell of x.
  const std::vector<std::uint32_t>& at(const Vec3& x) const {
    return cells_[index(clamp_cell(x.x, 0), clamp_cell(x.y, 1), clamp_cell(x.z, 2))];
  }

 private:
  int clamp_cell(double v, int a) const {
    if (dims_[a] == 1) return 0;
    const double c = std::floor((v - lo_[a]) * inv_size_);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(dims_[a] - 1)));
  }
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x;
  }
  Vec3 lo_;
  double inv_size_ = 1.0;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::vector<std::uint32_t>> cells_;
};

/// Parity of the crossings of the vertical ray from x upwards with the triangles: odd = inside
/// a closed mesh.
bool inside_closed(const MeshBody& body, const std::vector<std::uint32_t>& candidates,
                   const Vec3& x) {
  int crossings = 0;
  for (std::uint32_t t : candidates) {
    const TriangleIndices& tri = body.local.triangles[t];
    const Vec3 &a = body.world[tri[0]], &b = body.world[tri[1]], &c = body.world[tri[2]];
    // Barycentric coordinates of (x, y) in the triangle's projection onto the xy plane.
    const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (det == 0.0) continue;  // a vertical triangle: the ray runs along it
    const double u = ((x.x - a.x) * (c.y - a.y) - (c.x - a.x) * (x.y - a.y)) / det;
    const double v = ((b.x - a.x) * (x.y - a.y) - (x.x - a.x) * (b.y - a.y)) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0) continue;
    const double z = a.z + u * (b.z - a.z) + v * (c.z - a.z);
    if (z > x.z) ++crossings;
  }
  return crossings % 2 == 1;
}

}  // namespace

double hertz_energy(double e_star, double r_eff, double overlap) {
  // F = (4/3) E* sqrt(R*) d^(3/2), integrated from 0 to d.
  return overlap > 0.0 ? (8.0 / 15.0) * e_star * std::sqrt(r_eff) * std::pow(overlap, 2.5) : 0.0;
}

InitialStateReport inspect_initial_state(const Particles& p, const Domain& domain,
                                         const std::vector<PlaneWall>& walls,
                                         const std::vector<MeshBody>& meshes,
                                         const MaterialTable& materials, double overlap_limit,
                                         const std::vector<bool>& closed) {
  InitialStateReport report;
  std::vector<InitialFinding> all;
  const std::size_t n = p.size();
  auto note = [&](InitialFinding f) {
    ++report.count;
    if (rank(f.kind) == 3) ++report.overlaps;
    all.push_back(f);
  };
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);

  // Particle pairs, through a cell grid one largest diameter wide.
  if (n > 1) {
    CellGrid grid;
    grid.build(p.position, domain, 2.0 * r_max);
    std::vector<std::uint32_t> scratch;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 xi = p.position[i];
      const double ri = p.radius[i];
      grid.for_each_neighbor_cell(grid.cell_of(i), scratch, [&](std::uint32_t cell) {
        for (std::uint32_t j : grid.particles_in(cell)) {
          if (j <= i) continue;
          const double rj = p.radius[j];
          const double touch = ri + rj;
          const double dist2 = norm2(domain.minimum_image(xi - p.position[j]));
          if (dist2 >= touch * touch) continue;
          const double dist = std::sqrt(dist2);
          const double small = std::min(ri, rj);
          const double overlap = touch - dist;
          const double fraction = overlap / small;
          report.deepest = std::max(report.deepest, fraction);
          report.elastic_energy += hertz_energy(materials.pair(p.material[i], p.material[j]).e_star,
                                                ri * rj / touch, overlap);
          if (dist <= kCoincident * small) {
            note({InitialFinding::Kind::kCoincident, i, j, overlap, fraction});
          } else if (fraction > overlap_limit) {
            note({InitialFinding::Kind::kPair, i, j, overlap, fraction});
          }
        }
      });
    }
  }

  // Plane walls: the centre must lie on the particles' side, the overlap within the limit.
  for (std::size_t i = 0; i < n; ++i) {
    const double r = p.radius[i];
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const double gap = walls[w].distance(p.position[i]);
      if (gap >= r) continue;
      if (gap < 0.0) {
        note({InitialFinding::Kind::kBehindWall, i, w, -gap, 1.0 - gap / r});
        continue;
      }
      const double overlap = r - gap, fraction = overlap / r;
      report.deepest = std::max(report.deepest, fraction);
      report.elastic_energy +=
          hertz_energy(materials.pair(p.material[i], walls[w].material).e_star, r, overlap);
      if (fraction > overlap_limit) note({InitialFinding::Kind::kWall, i, w, overlap, fraction});
    }
  }

  // Meshes: the closest triangle of each particle near one, and the inside of solid tools.
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const MeshBody& body = meshes[m];
    if (body.world.empty() || body.local.triangles.empty()) continue;
    Vec3 lo = body.world.front(), hi = lo;
    for (const Vec3& v : body.world) {
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], v[a]);
        hi[a] = std::max(hi[a], v[a]);
      }
    }
    const Vec3 grow{r_max, r_max, r_max};
    std::vector<std::size_t> near;
    for (std::size_t i = 0; i < n; ++i) {
      bool in = true;
      for (int a = 0; a < 3 && in; ++a) {
        in = p.position[i][a] >= lo[a] - r_max && p.position[i][a] <= hi[a] + r_max;
      }
      if (in) near.push_back(i);
    }
    if (near.empty()) continue;
    const bool solid = m < closed.size() && closed[m];
    const TriangleBins bins(body, lo - grow, hi + grow, r_max, false);
    const TriangleBins columns(body, lo - grow, hi + grow, 0.0, true);
    const double scale = norm(hi - lo);
    const int material = body.material;
    for (std::size_t i : near) {
      const Vec3 x = p.position[i];
      const double r = p.radius[i];
      // The ray starts a hair off the centre (an irrational offset) so that it never runs
      // exactly through an edge or a vertex of a regular, generated mesh.
      const Vec3 ray{x.x + 0.7071067811865476e-9 * scale, x.y + 0.5772156649015329e-9 * scale, x.z};
      if (solid && inside_closed(body, columns.at(ray), ray)) {
        note({InitialFinding::Kind::kInsideMesh, i, m, 0.0, 1.0});
        continue;
      }
      double d2 = r * r;
      for (std::uint32_t t : bins.at(x)) {
        const TriangleIndices& tri = body.local.triangles[t];
        const Vec3 q =
            closest_point_on_triangle(x, body.world[tri[0]], body.world[tri[1]], body.world[tri[2]])
                .point;
        d2 = std::min(d2, norm2(x - q));
      }
      if (d2 >= r * r) continue;
      const double overlap = r - std::sqrt(d2), fraction = overlap / r;
      report.deepest = std::max(report.deepest, fraction);
      report.elastic_energy +=
          hertz_energy(materials.pair(p.material[i], material).e_star, r, overlap);
      if (fraction > overlap_limit) note({InitialFinding::Kind::kMesh, i, m, overlap, fraction});
    }
  }

  const std::size_t kept = std::min(all.size(), InitialStateReport::kKept);
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(kept), all.end(),
                    [](const InitialFinding& a, const InitialFinding& b) {
                      if (rank(a.kind) != rank(b.kind)) return rank(a.kind) < rank(b.kind);
                      if (a.fraction != b.fraction) return a.fraction > b.fraction;
                      return a.particle < b.particle;
                    });
  all.resize(kept);
  report.findings = std::move(all);
  return report;
}

}  // namespace clod
