// Angle of repose from particle positions: the method is described in repose_angle.hpp and
// docs/repose.md; this file follows its numbered steps.
#include "analysis/repose_angle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>

namespace clod {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}

// Union-find with path halving; the group of each sphere is its root.
struct DisjointSets {
  std::vector<std::size_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellKeyHash {
  std::size_t operator()(const CellKey& k) const {
    const auto h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull ^
                   static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full ^
                   static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

void check_options(const ReposeOptions& o) {
  if (o.directions < 4) {
    throw ReposeError("directions: " + std::to_string(o.directions) +
                      ": measure in at least 4 azimuthal directions (the study uses 4)");
  }
  // Each direction is a pass over the pile; beyond 0.1 degree apart the strips (1.5 mean
  // diameters wide) only measure the same particles again.
  if (o.directions > kMaxDirections) {
    throw ReposeError("directions: " + std::to_string(o.directions) + ": at most " +
                      std::to_string(kMaxDirections) + " (0.1 degree apart)");
  }
  if (!(o.fit_low >= 0.0 && o.fit_high <= 1.0 && o.fit_high - o.fit_low >= 0.1)) {
    throw ReposeError(
        format("fit range %g..%g: give fractions of the pile height with 0 <= low, high <= 1 and "
               "high - low >= 0.1 (default 0.2..0.8)",
               o.fit_low, o.fit_high));
  }
  if (o.min_fit_points < 3) throw ReposeError("min_fit_points: a line fit needs at least 3");
  if (!(o.apex_fraction > 0.0 && o.apex_fraction <= 1.0)) {
    throw ReposeError(format("apex fraction %g: must be in (0, 1]", o.apex_fraction));
  }
  for (const double v : {o.bin_width, o.strip_half_width, o.link_gap}) {
    if (!(v >= 0.0 && std::isfinite(v))) {
      throw ReposeError(
          format("bin width, strip half-width and link gap must be finite and >= 0 (0 = default), "
                 "got %g",
                 v));
    }
  }
  if (!(o.min_pile_fraction >= 0.0 && o.min_pile_fraction <= 1.0)) {
    throw ReposeError(
        format("minimum pile fraction %g: must be in [0, 1] (0 = no check)", o.min_pile_fraction));
  }
  if (!std::isfinite(o.first_azimuth_deg) || (o.plate_z && !std::isfinite(*o.plate_z)) ||
      (o.axis && !(std::isfinite(o.axis->x) && std::isfinite(o.axis->y)))) {
    throw ReposeError("first azimuth, plate height and axis must be finite numbers");
  }
}

struct LineFit {
  double a = 0.0, b = 0.0;  // h = a + b r
  double rms = 0.0;
  double se_b = 0.0;  // standard error of b
};

LineFit fit_line(const std::vector<ProfilePoint>& p, const std::vector<char>& use) {
  double n = 0, sr = 0, sh = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!use[i]) continue;
    n += 1;
    sr += p[i].r;
    sh += p[i].h;
  }
  const double rbar = sr / n, hbar = sh / n;
  double srr = 0, srh = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!use[i]) continue;
    srr += (p[i].r - rbar) * (p[i].r - rbar);
    srh += (p[i].r - rbar) * (p[i].h - hbar);
  }
  LineFit f;
  f.b = srr > 0 ? srh / srr : 0.0;
  f.a = hbar - f.b * rbar;
  double sse = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!use[i]) continue;
    const double e = p[i].h - (f.a + f.b * p[i].r);
    sse += e * e;
  }
  f.rms = std::sqrt(sse / n);
  f.se_b = (n > 2 && srr > 0) ? std::sqrt(sse / (n - 2) / srr) : 0.0;
  return f;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Steps 4-5: the cut through the axis along (c, s) and its highest particle top per radial
// bin. A particle beside the cut plane is placed at its horizontal distance from the axis,
// which maps it exactly onto the profile of an axisymmetric pile.
DirectionResult build_profile(const std::vector<PileSphere>& spheres,
                              const std::vector<std::size_t>& pile, double x0, double y0,
                              double plate_z, double azimuth, double bin, double half_width) {
  DirectionResult d;
  d.azimuth_deg = azimuth / kDegree;
  const double c = std::cos(azimuth), s = std::sin(azimuth);
  std::vector<ProfilePoint> bins;
  std::vector<char> filled;
  for (const std::size_t i : pile) {
    const PileSphere& p = spheres[i];
    const double dx = p.centre.x - x0, dy = p.centre.y - y0;
    const double along = dx * c + dy * s;
    const double across = -dx * s + dy * c;
    if (along < 0.0 || std::abs(across) > half_width) continue;
    const double r = std::hypot(along, across);
    d.extent = std::max(d.extent, r + p.radius);
    const auto k = static_cast<std::size_t>(r / bin);
    if (k >= bins.size()) {
      bins.resize(k + 1);
      filled.resize(k + 1, 0);
    }
    const double top = p.centre.z + p.radius - plate_z;
    if (!filled[k] || top > bins[k].h) bins[k] = {r, top, false};
    filled[k] = 1;
  }
  for (std::size_t k = 0; k < bins.size(); ++k) {
    if (filled[k]) d.profile.push_back(bins[k]);
  }
  return d;
}

// Theil-Sen line: the median of the pairwise slopes and of the intercepts they leave. Robust
// to the few deep holes of a rough profile, so it starts the least-squares rounds on the flank
// and not on a line pulled towards them.
LineFit theil_sen(const std::vector<ProfilePoint>& p, const std::vector<char>& use, double bin) {
  std::vector<double> slopes;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (use[i] && use[j] && p[j].r - p[i].r > 0.5 * bin)
        slopes.push_back((p[j].h - p[i].h) / (p[j].r - p[i].r));
    }
  }
  LineFit f;
  f.b = median(slopes);
  std::vector<double> intercepts;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (use[i]) intercepts.push_back(p[i].h - f.b * p[i].r);
  }
  f.a = median(intercepts);
  return f;
}

// Step 6: the flank line, iterated to a fixed set of points.
void fit_flank(DirectionResult& d, int number, double height, double diameter, double bin,
               const ReposeOptions& o) {
  auto& p = d.profile;
  const double lo = o.fit_low * height, hi = o.fit_high * height;
  const std::string where =
      "direction " + std::to_string(number) + format(" (azimuth %.1f deg)", d.azimuth_deg);
  std::vector<char> use(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) use[i] = p[i].h >= lo && p[i].h <= hi;
  auto check_count = [&] {
    const auto n = static_cast<std::size_t>(std::count(use.begin(), use.end(), 1));
    if (n < o.min_fit_points) {
      throw ReposeError(where + ": " + std::to_string(n) +
                        " profile point(s) on the flank between " +
                        format("%.0f %% and %.0f %% of the pile height (%.2f mm)", 100 * o.fit_low,
                               100 * o.fit_high, 1e3 * height) +
                        ", need " + std::to_string(o.min_fit_points) +
                        ": the surface is flat or steps down at once (a flat layer, not a pile?)");
    }
  };
  LineFit f;
  for (int iteration = 0; iteration < 50; ++iteration) {
    check_count();
    f = iteration == 0 ? theil_sen(p, use, bin) : fit_line(p, use);
    if (!(f.b < 0.0)) {
      throw ReposeError(where + format(": the surface profile does not descend from the axis "
                                       "(fitted slope %+.3f): flat or no flank",
                                       f.b));
    }
    // The line's radii between the height limits: the flank window for the next round.
    const double r_top = (f.a - hi) / -f.b, r_toe = (f.a - lo) / -f.b;
    if (r_toe > d.extent + 2.0 * bin) {
      throw ReposeError(
          where +
          format(": the surface profile is flat: the fitted line (%.1f "
                 "deg) reaches %.0f %% of the pile height only at r = ",
                 std::atan(-f.b) / kDegree, 100 * o.fit_low) +
          format("%.1f mm, beyond the pile's edge at %.1f mm", 1e3 * r_toe, 1e3 * d.extent));
    }
    std::vector<double> residuals;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p[i].r >= r_top && p[i].r <= r_toe)
        residuals.push_back(std::abs(p[i].h - (f.a + f.b * p[i].r)));
    }
    const double limit = std::max(3.0 * 1.4826 * median(residuals), 0.5 * diameter);
    std::vector<char> next(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      next[i] =
          p[i].r >= r_top && p[i].r <= r_toe && std::abs(p[i].h - (f.a + f.b * p[i].r)) <= limit;
    }
    if (next == use) break;
    use = std::move(next);
  }
  // Least squares on the final points (the rounds may have stopped on the Theil-Sen start).
  check_count();
  f = fit_line(p, use);
  if (!(f.b < 0.0)) {
    throw ReposeError(where + format(": the surface profile does not descend from the axis "
                                     "(fitted slope %+.3f): flat or no flank",
                                     f.b));
  }
  d.slope = f.b;
  d.intercept = f.a;
  d.rms = f.rms;
  d.angle_deg = std::atan(-f.b) / kDegree;
  d.angle_se_deg = f.se_b / (1.0 + f.b * f.b) / kDegree;
  d.r_min = std::numeric_limits<double>::infinity();
  d.r_max = -d.r_min;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p[i].used = use[i] != 0;
    if (!p[i].used) continue;
    ++d.points_used;
    d.r_min = std::min(d.r_min, p[i].r);
    d.r_max = std::max(d.r_max, p[i].r);
  }
}

}  // namespace

AngleSummary summarize_angles(const std::vector<double>& angles) {
  if (angles.empty()) throw ReposeError("no angles to summarise");
  AngleSummary s;
  s.mean = std::accumulate(angles.begin(), angles.end(), 0.0) / static_cast<double>(angles.size());
  double ss = 0.0;
  for (const double a : angles) ss += (a - s.mean) * (a - s.mean);
  s.spread = std::sqrt(ss / static_cast<double>(angles.size()));
  s.min = *std::min_element(angles.begin(), angles.end());
  s.max = *std::max_element(angles.begin(), angles.end());
  return s;
}

std::vector<std::size_t> largest_connected_group(const std::vector<PileSphere>& spheres,
                                                 double link_gap) {
  if (spheres.empty()) return {};
  double r_max = 0.0;
  for (const auto& p : spheres) r_max = std::max(r_max, p.radius);
  // Two linked spheres are at most 2 r_max + gap apart: with cells that size they lie in the
  // same or neighbouring cells.
  const double cell = 2.0 * r_max + link_gap;
  std::unordered_map<CellKey, std::vector<std::size_t>, CellKeyHash> grid;
  auto key_of = [&](const Vec3& x) {
    return CellKey{static_cast<std::int64_t>(std::floor(x.x / cell)),
                   static_cast<std::int64_t>(std::floor(x.y / cell)),
                   static_cast<std::int64_t>(std::floor(x.z / cell))};
  };
  for (std::size_t i = 0; i < spheres.size(); ++i) grid[key_of(spheres[i].centre)].push_back(i);
  DisjointSets sets(spheres.size());
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const CellKey k = key_of(spheres[i].centre);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({k.x + dx, k.y + dy, k.z + dz});
          if (it == grid.end()) continue;
          for (const std::size_t j : it->second) {
            if (j <= i) continue;
            const double reach = spheres[i].radius + spheres[j].radius + link_gap;
            if (norm2(spheres[i].centre - spheres[j].centre) <= reach * reach) sets.join(i, j);
          }
        }
      }
    }
  }
  std::vector<std::size_t> size(spheres.size(), 0);
  for (std::size_t i = 0; i < spheres.size(); ++i) ++size[sets.find(i)];
  const std::size_t root =
      static_cast<std::size_t>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<std::size_t> group;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    if (sets.find(i) == root) group.push_back(i);
  }
  return group;
}

ReposeResult measure_repose_angle(const std::vector<PileSphere>& spheres, const ReposeOptions& o) {
  check_options(o);
  if (spheres.size() < o.min_particles) {
    throw ReposeError("no pile: " + std::to_string(spheres.size()) +
                      " particle(s), need at least " + std::to_string(o.min_particles));
  }
  double diameter_sum = 0.0;
  for (const auto& p : spheres) {
    if (!(p.radius > 0.0 && std::isfinite(p.radius) && std::isfinite(p.centre.x) &&
          std::isfinite(p.centre.y) && std::isfinite(p.centre.z))) {
      throw ReposeError("particle positions and radii must be finite, radii positive");
    }
    diameter_sum += 2.0 * p.radius;
  }
  // Step 1: the pile.
  ReposeResult r;
  const double all_diameter = diameter_sum / static_cast<double>(spheres.size());
  r.pile = largest_connected_group(spheres, o.link_gap > 0 ? o.link_gap : 0.5 * all_diameter);
  if (r.pile.size() < o.min_particles) {
    throw ReposeError("no pile: the largest group of touching particles has " +
                      std::to_string(r.pile.size()) + " of " + std::to_string(spheres.size()) +
                      " particles, need at least " + std::to_string(o.min_particles));
  }
  const double pile_share =
      static_cast<double>(r.pile.size()) / static_cast<double>(spheres.size());
  if (pile_share < o.min_pile_fraction) {
    throw ReposeError("no pile of the whole pour: the largest group of touching particles holds " +
                      std::to_string(r.pile.size()) + " of the " + std::to_string(spheres.size()) +
                      format(" particles (%.0f %%), less than the minimum pile fraction %g: the "
                             "pour did not end up in one pile (soil held up on the funnel's "
                             "walls, or scattered)",
                             100.0 * pile_share, o.min_pile_fraction));
  }
  diameter_sum = 0.0;
  double bottom = std::numeric_limits<double>::infinity();
  double top = -bottom;
  for (const std::size_t i : r.pile) {
    diameter_sum += 2.0 * spheres[i].radius;
    bottom = std::min(bottom, spheres[i].centre.z - spheres[i].radius);
    top = std::max(top, spheres[i].centre.z + spheres[i].radius);
  }
  r.mean_diameter = diameter_sum / static_cast<double>(r.pile.size());
  r.bin_width = o.bin_width > 0 ? o.bin_width : r.mean_diameter;
  // A profile has one bin per bin width out to the pile's edge: far below a particle the bins
  // are empty, and their number grows without bound (a bin width of 1e-12 m asks for 10^10).
  if (r.bin_width < 0.01 * r.mean_diameter) {
    throw ReposeError(
        format("bin width %g m: at least a hundredth of the mean particle diameter "
               "(%g m); the default is one diameter",
               r.bin_width, r.mean_diameter));
  }
  r.strip_half_width = o.strip_half_width > 0 ? o.strip_half_width : 1.5 * r.mean_diameter;

  // Step 2: plate and height.
  r.plate_z = o.plate_z.value_or(bottom);
  r.pile_height = top - r.plate_z;
  if (r.pile_height < o.min_height_diameters * r.mean_diameter) {
    throw ReposeError(
        format("no pile: the particles form a flat layer, %.2f mm = %.1f mean "
               "diameters high above the plate (need at least %.1f)",
               1e3 * r.pile_height, r.pile_height / r.mean_diameter, o.min_height_diameters));
  }

  // Step 3: the axis.
  if (o.axis) {
    r.axis = {o.axis->x, o.axis->y, r.plate_z};
  } else {
    const double above = r.plate_z + (1.0 - o.apex_fraction) * r.pile_height;
    double sx = 0, sy = 0, n = 0;
    for (const std::size_t i : r.pile) {
      if (spheres[i].centre.z + spheres[i].radius < above) continue;
      sx += spheres[i].centre.x;
      sy += spheres[i].centre.y;
      n += 1;
    }
    r.axis = {sx / n, sy / n, r.plate_z};  // n >= 1: the highest particle qualifies
  }

  // Steps 4-7: per direction, then the summary.
  std::vector<double> angles;
  for (int k = 0; k < o.directions; ++k) {
    const double azimuth = (o.first_azimuth_deg + 360.0 * k / o.directions) * kDegree;
    DirectionResult d = build_profile(spheres, r.pile, r.axis.x, r.axis.y, r.plate_z, azimuth,
                                      r.bin_width, r.strip_half_width);
    fit_flank(d, k + 1, r.pile_height, r.mean_diameter, r.bin_width, o);
    angles.push_back(d.angle_deg);
    r.pile_radius += d.extent / o.directions;
    r.directions.push_back(std::move(d));
  }
  r.summary = summarize_angles(angles);
  return r;
}

}  // namespace clod
