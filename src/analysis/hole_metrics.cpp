#include "analysis/hole_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace clod {

namespace {

double mean_diameter(const std::vector<BedParticle>& bed) {
  if (bed.empty()) throw std::invalid_argument("hole metrics: the bed has no particles");
  double sum = 0.0;
  for (const BedParticle& p : bed) sum += p.radius;
  return 2.0 * sum / static_cast<double>(bed.size());
}

using Cell = std::pair<long, long>;
Cell cell_of(double a, double b, double size) {
  return {static_cast<long>(std::floor(a / size)), static_cast<long>(std::floor(b / size))};
}

/// Highest particle top in each x-y cell.
std::map<Cell, double> top_heights(const std::vector<BedParticle>& bed, double cell) {
  std::map<Cell, double> top;
  for (const BedParticle& p : bed) {
    const Cell c = cell_of(p.position.x, p.position.y, cell);
    const double z = p.position.z + p.radius;
    auto [it, inserted] = top.emplace(c, z);
    if (!inserted) it->second = std::max(it->second, z);
  }
  return top;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(mid), v.end());
  return v[mid];
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const std::size_t k = static_cast<std::size_t>(at);
  const double f = at - static_cast<double>(k);
  return k + 1 < v.size() ? v[k] * (1.0 - f) + v[k + 1] * f : v[k];
}

ZoneExtent extent(const std::vector<std::pair<double, double>>& points, double cell) {
  ZoneExtent z;
  if (points.empty()) return z;
  std::set<Cell> cells;
  z.min_a = z.min_b = 1e300;
  z.max_a = z.max_b = -1e300;
  for (const auto& [a, b] : points) {
    cells.insert(cell_of(a, b, cell));
    z.min_a = std::min(z.min_a, a);
    z.max_a = std::max(z.max_a, a);
    z.min_b = std::min(z.min_b, b);
    z.max_b = std::max(z.max_b, b);
  }
  z.length = z.max_a - z.min_a;
  z.width_or_depth = z.max_b - z.min_b;
  z.area = static_cast<double>(cells.size()) * cell * cell;
  return z;
}

}  // namespace

Crossing find_crossings(const std::vector<double>& t, const std::vector<double>& v,
                        double threshold) {
  Crossing c;
  for (std::size_t k = 1; k < t.size() && k < v.size(); ++k) {
    const double a = v[k - 1] - threshold, b = v[k] - threshold;
    const auto at = [&] { return t[k - 1] + (t[k] - t[k - 1]) * a / (a - b); };
    if (!c.up && a <= 0.0 && b > 0.0) {
      c.up = at();
    } else if (c.up && !c.down && a > 0.0 && b <= 0.0) {
      c.down = at();
      break;
    }
  }
  return c;
}

PeakValue find_peak(const std::vector<double>& t, const std::vector<double>& v) {
  PeakValue p{-1e300, 0.0};
  for (std::size_t k = 0; k < t.size() && k < v.size(); ++k) {
    if (v[k] > p.value) p = {v[k], t[k]};
  }
  if (t.empty()) p.value = 0.0;
  return p;
}

double bed_surface_height(const std::vector<BedParticle>& bed) {
  const double d = mean_diameter(bed);
  std::vector<double> tops;
  for (const auto& [cell, z] : top_heights(bed, 2.0 * d)) tops.push_back(z);
  return median(tops);
}

DisturbanceMetrics measure_disturbance(const std::vector<BedParticle>& before,
                                       const std::vector<BedParticle>& after, double threshold) {
  DisturbanceMetrics m;
  m.threshold = threshold;
  const double d = mean_diameter(before);
  const double surface = bed_surface_height(before);
  std::unordered_map<std::int64_t, std::size_t> index;
  for (std::size_t k = 0; k < before.size(); ++k) index.emplace(before[k].id, k);

  // Interface between the lower and middle layers: halfway between the top of the lower
  // layer's particles and the bottom of the middle layer's (robust percentiles).
  std::vector<double> lower_z, middle_z;
  for (const BedParticle& p : before) {
    if (p.tag == 0) lower_z.push_back(p.position.z);
    if (p.tag == 1) middle_z.push_back(p.position.z);
  }
  m.lower_layer_top = lower_z.empty() || middle_z.empty()
                          ? 0.0
                          : 0.5 * (percentile(lower_z, 0.95) + percentile(middle_z, 0.05));

  std::vector<std::pair<double, double>> top, side;
  for (const BedParticle& p : after) {
    const auto it = index.find(p.id);
    if (it == index.end()) continue;
    const BedParticle& q = before[it->second];
    if (norm(p.position - q.position) > threshold) {
      ++m.displaced;
      m.ids.push_back(p.id);
      top.emplace_back(q.position.x, q.position.y);
      side.emplace_back(q.position.x, q.position.z - q.radius);
    }
    const bool started_above = q.position.z >= m.lower_layer_top;
    const bool ended_below = p.position.z < m.lower_layer_top;
    if (!middle_z.empty() && started_above && ended_below) {
      if (q.tag == 2) ++m.upper_into_lower;
      if (q.tag == 1) ++m.middle_into_lower;
    }
  }
  m.top = extent(top, d);
  m.side = extent(side, d);
  // Side view: depth below the original surface of the deepest displaced particle's bottom.
  m.side.width_or_depth = side.empty() ? 0.0 : surface - m.side.min_b;
  return m;
}

SurfaceMetrics measure_surface(const std::vector<BedParticle>& before,
                               const std::vector<BedParticle>& after_all, const Vec3& hole_centre,
                               double rest_speed) {
  // Moving particles wholly above the original surface: stuck to the tool or in flight.
  const double original = bed_surface_height(before);
  std::vector<BedParticle> after;
  for (const BedParticle& p : after_all) {
    if (norm(p.velocity) <= rest_speed || p.position.z - p.radius <= original) after.push_back(p);
  }
  SurfaceMetrics s;
  const double d = mean_diameter(before);
  const double cell = 2.0 * d;
  const auto top_before = top_heights(before, cell);
  std::vector<double> tops;
  for (const auto& [c, z] : top_before) tops.push_back(z);
  s.surface = median(tops);
  auto top_after = top_heights(after, cell);
  // A cell of the bed that lost all its particles is a hole down to the bin floor.
  double floor_z = 1e300;
  for (const BedParticle& p : before) floor_z = std::min(floor_z, p.position.z - p.radius);
  for (const auto& [c, z] : top_before) top_after.emplace(c, floor_z);

  const auto low = [&](const Cell& c) {
    const auto it = top_after.find(c);
    return it != top_after.end() && it->second < s.surface - d;
  };
  // The hole: the connected patch of low cells nearest to the hole centre.
  Cell start = cell_of(hole_centre.x, hole_centre.y, cell);
  bool found = low(start);
  for (long r = 1; r <= 3 && !found; ++r) {
    for (long i = -r; i <= r && !found; ++i)
      for (long j = -r; j <= r && !found; ++j) {
        const Cell c{start.first + i, start.second + j};
        if (low(c)) {
          start = c;
          found = true;
        }
      }
  }
  if (!found) return s;
  std::set<Cell> hole{start};
  std::vector<Cell> todo{start};
  while (!todo.empty()) {
    const Cell c = todo.back();
    todo.pop_back();
    for (const Cell& n : {Cell{c.first + 1, c.second}, Cell{c.first - 1, c.second},
                          Cell{c.first, c.second + 1}, Cell{c.first, c.second - 1}}) {
      if (!hole.count(n) && low(n)) {
        hole.insert(n);
        todo.push_back(n);
      }
    }
  }
  long i0 = start.first, i1 = start.first, j0 = start.second, j1 = start.second;
  double deepest = s.surface;
  for (const Cell& c : hole) {
    i0 = std::min(i0, c.first);
    i1 = std::max(i1, c.first);
    j0 = std::min(j0, c.second);
    j1 = std::max(j1, c.second);
    deepest = std::min(deepest, top_after.at(c));
  }
  s.hole_length = static_cast<double>(i1 - i0 + 1) * cell;
  s.hole_width = static_cast<double>(j1 - j0 + 1) * cell;
  s.hole_depth = s.surface - deepest;
  s.hole_min_x = static_cast<double>(i0) * cell;
  s.hole_max_x = static_cast<double>(i1 + 1) * cell;
  s.hole_min_y = static_cast<double>(j0) * cell;
  s.hole_max_y = static_cast<double>(j1 + 1) * cell;

  // The ridge: behind the hole (-x), within its width, up to three hole lengths away.
  const long reach = 3 * (i1 - i0 + 1);
  bool in_ridge = true;
  for (long i = i0 - 1; i >= i0 - reach; --i) {
    double rise = -1e300;
    for (long j = j0; j <= j1; ++j) {
      const auto it = top_after.find({i, j});
      if (it != top_after.end()) rise = std::max(rise, it->second - s.surface);
    }
    if (rise == -1e300) break;
    s.ridge_height = std::max(s.ridge_height, rise);
    if (in_ridge && rise > 0.5 * d) {
      s.ridge_length += cell;
    } else if (s.ridge_length > 0.0) {
      in_ridge = false;
    }
  }
  return s;
}

double max_speed(const std::vector<BedParticle>& particles) {
  double v = 0.0;
  for (const BedParticle& p : particles) v = std::max(v, norm(p.velocity));
  return v;
}

SpeedSplit speeds_by_surface(const std::vector<BedParticle>& particles, double surface) {
  SpeedSplit s;
  for (const BedParticle& p : particles) {
    const double v = norm(p.velocity);
    if (p.position.z - p.radius > surface) {
      s.above_surface = std::max(s.above_surface, v);
      ++s.above_count;
    } else {
      s.in_bed = std::max(s.in_bed, v);
    }
  }
  return s;
}

BedExtent bed_extent(const std::vector<BedParticle>& bed) {
  BedExtent e{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}};
  for (const BedParticle& p : bed) {
    const Vec3 r{p.radius, p.radius, p.radius};
    const Vec3 lo = p.position - r, hi = p.position + r;
    e.min = {std::min(e.min.x, lo.x), std::min(e.min.y, lo.y), std::min(e.min.z, lo.z)};
    e.max = {std::max(e.max.x, hi.x), std::max(e.max.y, hi.y), std::max(e.max.z, hi.z)};
  }
  return e;
}

std::vector<std::string> boundaries_reached(const ZoneBox& zone, const BedExtent& bed,
                                            double margin) {
  std::vector<std::string> reached;
  if (zone.max_x < zone.min_x) return reached;  // an empty zone
  if (zone.min_z <= bed.min.z + margin) reached.emplace_back("floor");
  if (zone.min_x <= bed.min.x + margin) reached.emplace_back("end wall -x");
  if (zone.max_x >= bed.max.x - margin) reached.emplace_back("end wall +x");
  if (zone.min_y <= bed.min.y + margin) reached.emplace_back("side wall -y");
  if (zone.max_y >= bed.max.y - margin) reached.emplace_back("side wall +y");
  return reached;
}

ZoneBox disturbed_box(const DisturbanceMetrics& d) {
  if (d.displaced == 0) return {0.0, -1.0, 0.0, -1.0, 0.0};
  return {d.top.min_a, d.top.max_a, d.top.min_b, d.top.max_b, d.side.min_b};
}

ZoneBox hole_box(const SurfaceMetrics& s) {
  if (s.hole_length <= 0.0) return {0.0, -1.0, 0.0, -1.0, 0.0};
  return {s.hole_min_x, s.hole_max_x, s.hole_min_y, s.hole_max_y, s.surface - s.hole_depth};
}

BedCreep measure_creep(const std::vector<BedParticle>& before,
                       const std::vector<BedParticle>& after, double threshold) {
  std::unordered_map<std::int64_t, std::size_t> index;
  for (std::size_t k = 0; k < before.size(); ++k) index.emplace(before[k].id, k);
  std::vector<double> moved;
  for (const BedParticle& p : after) {
    const auto it = index.find(p.id);
    if (it != index.end()) moved.push_back(norm(p.position - before[it->second].position));
  }
  BedCreep c;
  if (moved.empty()) return c;
  std::size_t over = 0;
  for (const double m : moved) over += m > threshold ? 1 : 0;
  c.fraction_over = static_cast<double>(over) / static_cast<double>(moved.size());
  c.median = percentile(moved, 0.5);
  c.p90 = percentile(moved, 0.9);
  return c;
}

}  // namespace clod
