// Synthetic piles for the repose-angle tests (see synthetic_piles.hpp).
#include "synthetic_piles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <tuple>

namespace clod::test {

namespace {

// Cell grid over the box for the overlap search, rebuilt from all centres at once (counting
// sort into one array: start[c] .. start[c + 1] are the spheres of cell c).
struct Grid {
  double cell, x0, y0;
  std::int64_t nx, ny, nz;
  std::vector<std::size_t> start, order;

  Grid(double half_extent, double height, double r_max)
      : cell(2.0 * r_max),
        x0(-half_extent),
        y0(-half_extent),
        nx(static_cast<std::int64_t>(2.0 * half_extent / cell) + 1),
        ny(nx),
        nz(static_cast<std::int64_t>(height / cell) + 1) {}

  std::int64_t clamp_cell(double v, std::int64_t n) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(v / cell)), 0, n - 1);
  }
  std::size_t cell_of(const Vec3& c) const {
    return static_cast<std::size_t>((clamp_cell(c.z, nz) * ny + clamp_cell(c.y - y0, ny)) * nx +
                                    clamp_cell(c.x - x0, nx));
  }
  void build(const std::vector<PileSphere>& spheres) {
    start.assign(static_cast<std::size_t>(nx * ny * nz) + 1, 0);
    std::vector<std::size_t> home(spheres.size());
    for (std::size_t i = 0; i < spheres.size(); ++i)
      ++start[(home[i] = cell_of(spheres[i].centre)) + 1];
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    order.resize(spheres.size());
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < spheres.size(); ++i) order[fill[home[i]]++] = i;
  }
  template <class F>
  void for_neighbours(const Vec3& c, F&& f) const {
    const std::int64_t i = clamp_cell(c.x - x0, nx), j = clamp_cell(c.y - y0, ny),
                       k = clamp_cell(c.z, nz);
    for (std::int64_t e = std::max<std::int64_t>(0, k - 1); e <= std::min(nz - 1, k + 1); ++e)
      for (std::int64_t b = std::max<std::int64_t>(0, j - 1); b <= std::min(ny - 1, j + 1); ++b)
        for (std::int64_t a = std::max<std::int64_t>(0, i - 1); a <= std::min(nx - 1, i + 1); ++a) {
          const auto cell_index = static_cast<std::size_t>((e * ny + b) * nx + a);
          for (std::size_t n = start[cell_index]; n < start[cell_index + 1]; ++n) f(order[n]);
        }
  }
};

bool under(const Surface& surface, const Vec3& c, double r) {
  return c.z - r >= 0.0 && c.z + r <= surface(c.x, c.y);
}

// A dense random bed filling the box: random centres at 52 % solid with the radii shrunk to
// 60 %, then the radii grown back in steps while overlapping pairs are pushed apart
// (Gauss-Seidel sweeps, each sphere by half the overlap), hard walls all round. In the bulk the
// overlaps end below 3 % of the radius (median 0.2 %). This is close to the inside of a settled
// DEM pile (random close packing is 64 %), unlike random sequential addition, which jams at
// 38 % and leaves a far rougher surface.
std::vector<PileSphere> dense_bed(const PackingSpec& s) {
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double L = s.half_extent, top = s.max_height;
  const double sphere = 4.0 / 3.0 * 3.14159265358979323846 * std::pow(s.radius, 3);
  const auto n = static_cast<std::size_t>(0.52 * 4.0 * L * L * top / sphere);
  std::vector<PileSphere> bed(n);
  std::vector<double> full(n);
  for (std::size_t i = 0; i < n; ++i) {
    full[i] = s.radius * std::cbrt(1.0 - s.volume_spread + 2.0 * s.volume_spread * u(rng));
    bed[i].centre = {(2 * u(rng) - 1) * L, (2 * u(rng) - 1) * L, u(rng) * top};
  }
  const double r_max = s.radius * std::cbrt(1.0 + s.volume_spread);
  Grid grid(L, top, r_max);
  // Spheres in cell order, so that neighbours are close in memory too.
  std::vector<std::size_t> by_cell(n);
  std::iota(by_cell.begin(), by_cell.end(), 0);
  std::sort(by_cell.begin(), by_cell.end(), [&](std::size_t a, std::size_t b) {
    return grid.cell_of(bed[a].centre) < grid.cell_of(bed[b].centre);
  });
  std::vector<PileSphere> sorted(n);
  std::vector<double> sorted_full(n);
  for (std::size_t i = 0; i < n; ++i) {
    sorted[i] = bed[by_cell[i]];
    sorted_full[i] = full[by_cell[i]];
  }
  bed.swap(sorted);
  full.swap(sorted_full);
  constexpr int kGrowthSteps = 6;
  for (int step = 0; step <= kGrowthSteps; ++step) {
    const double scale = 0.6 + 0.4 * step / kGrowthSteps;
    for (std::size_t i = 0; i < n; ++i) bed[i].radius = scale * full[i];
    for (int sweep = 0; sweep < (step < kGrowthSteps ? 5 : 40); ++sweep) {
      grid.build(bed);
      double worst = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        grid.for_neighbours(bed[i].centre, [&](std::size_t j) {
          if (j == i) return;
          const Vec3 d = bed[j].centre - bed[i].centre;
          const double reach = bed[i].radius + bed[j].radius, d2 = norm2(d);
          if (d2 >= reach * reach || d2 == 0.0) return;
          const double dist = std::sqrt(d2), overlap = reach - dist;
          worst = std::max(worst, overlap);
          const Vec3 half = (0.5 * overlap / dist) * d;
          bed[i].centre -= half;
          bed[j].centre += half;
        });
        auto& c = bed[i].centre;
        const double r = bed[i].radius;
        c = {std::clamp(c.x, -L + r, L - r), std::clamp(c.y, -L + r, L - r),
             std::clamp(c.z, r, top - r)};
      }
      if (worst < 0.02 * s.radius) break;
    }
  }
  return bed;
}

}  // namespace

std::vector<PileSphere> random_packing(const Surface& surface, const PackingSpec& s) {
  static std::map<std::tuple<double, double, double, double, unsigned>, std::vector<PileSphere>>
      beds;
  const auto key = std::make_tuple(s.radius, s.volume_spread, s.half_extent, s.max_height, s.seed);
  if (!beds.count(key)) beds[key] = dense_bed(s);
  std::vector<PileSphere> kept;
  for (PileSphere p : beds[key]) {
    p.centre.x += s.cx;
    p.centre.y += s.cy;
    if (under(surface, p.centre, p.radius)) kept.push_back(p);
  }
  return kept;
}

std::vector<PileSphere> lattice_packing(const Surface& surface, const PackingSpec& s,
                                        double rotation_deg) {
  // FCC: cubic cell of side a = 2 sqrt(2) r with four sites; nearest neighbours touch.
  const double r = s.radius, a = 2.0 * std::sqrt(2.0) * r;
  const double c = std::cos(rotation_deg * kDeg), sn = std::sin(rotation_deg * kDeg);
  const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  const auto n = static_cast<int>(1.5 * s.half_extent / a) + 1;
  const auto nz = static_cast<int>(s.max_height / a) + 1;
  std::vector<PileSphere> kept;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = 0; k <= nz; ++k)
        for (const Vec3& b : basis) {
          const double u = (i + b.x) * a, v = (j + b.y) * a;
          const Vec3 p{s.cx + c * u - sn * v, s.cy + sn * u + c * v, r + (k + b.z) * a};
          if (under(surface, p, r)) kept.push_back({p, r});
        }
  return kept;
}

Surface cone(double angle_deg, double height, double cx, double cy) {
  const double t = std::tan(angle_deg * kDeg);
  return [=](double x, double y) { return height - t * std::hypot(x - cx, y - cy); };
}

Surface pyramid(double face_angle_deg, double height) {
  const double t = std::tan(face_angle_deg * kDeg);
  return [=](double x, double y) { return height - t * std::max(std::abs(x), std::abs(y)); };
}

Surface asymmetric_cone(double angle_plus_x_deg, double angle_minus_x_deg, double height) {
  const double tp = std::tan(angle_plus_x_deg * kDeg), tm = std::tan(angle_minus_x_deg * kDeg);
  return [=](double x, double y) { return height - (x >= 0 ? tp : tm) * std::hypot(x, y); };
}

Surface truncated_cone(double angle_deg, double height, double plateau_height) {
  const Surface full = cone(angle_deg, height);
  return [=](double x, double y) { return std::min(plateau_height, full(x, y)); };
}

Surface rounded_cone(double angle_deg, double height, double round_height, double foot_height) {
  const double t = std::tan(angle_deg * kDeg);
  const double rho_cap = round_height / t;  // the cap meets the cone here ...
  const double k = t / (2.0 * rho_cap);     // ... with the same slope
  const double rho_foot = (height - foot_height) / t;
  return [=](double x, double y) {
    const double rho = std::hypot(x, y);
    if (rho < rho_cap) return height - t * rho_cap + k * (rho_cap * rho_cap - rho * rho);
    if (rho < rho_foot) return height - t * rho;
    return foot_height * std::exp(-(rho - rho_foot) * t / foot_height);
  };
}

Surface bumpy_cone(double angle_deg, double height, double amplitude, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  struct Wave {
    double kx, ky, phase;
  };
  std::vector<Wave> waves;
  constexpr int kWaves = 6;
  for (int i = 0; i < kWaves; ++i) {
    const double direction = 2 * 3.14159265358979323846 * u(rng);
    const double wavelength = 0.008 + 0.012 * u(rng);
    const double k = 2 * 3.14159265358979323846 / wavelength;
    waves.push_back(
        {k * std::cos(direction), k * std::sin(direction), 2 * 3.14159265358979323846 * u(rng)});
  }
  const Surface base = cone(angle_deg, height);
  return [=](double x, double y) {
    double bump = 0.0;
    for (const auto& w : waves) bump += std::sin(w.kx * x + w.ky * y + w.phase);
    return base(x, y) + amplitude * bump / std::sqrt(kWaves / 2.0);
  };
}

}  // namespace clod::test
