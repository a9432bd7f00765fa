#include "analysis/bulk_density.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace clod {

double sphere_fraction_below(double centre_z, double radius, double height) {
  const double t = std::clamp(height - (centre_z - radius), 0.0, 2.0 * radius);  // cap height
  return t * t * (3.0 * radius - t) / (4.0 * radius * radius * radius);
}

BulkDensity measure_bulk_density(const std::vector<DensitySphere>& spheres,
                                 const BulkDensityOptions& options) {
  if (spheres.empty()) throw std::invalid_argument("bulk density: the bed has no particles");
  Vec3 lo = spheres.front().centre, hi = lo;
  double floor = INFINITY, diameter = 0.0;
  for (const DensitySphere& s : spheres) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], s.centre[a]);
      hi[a] = std::max(hi[a], s.centre[a]);
    }
    floor = std::min(floor, s.centre.z - s.radius);
    diameter += 2.0 * s.radius;
  }
  diameter /= static_cast<double>(spheres.size());
  BulkDensity r;
  r.floor = options.floor.value_or(floor);
  // Default: 5 mean diameters, or a fifth of the narrower side of a small bed.
  const double margin =
      options.margin.value_or(std::min(5.0 * diameter, 0.2 * std::min(hi.x - lo.x, hi.y - lo.y)));
  r.sample_min = {lo.x + margin, lo.y + margin, r.floor};
  r.sample_max = {hi.x - margin, hi.y - margin, r.floor};
  if (!(r.sample_max.x > r.sample_min.x) || !(r.sample_max.y > r.sample_min.y)) {
    throw std::invalid_argument("bulk density: the bed (" + std::to_string(hi.x - lo.x) + " x " +
                                std::to_string(hi.y - lo.y) + " m) is too small for a margin of " +
                                std::to_string(margin) + " m; give a smaller --margin");
  }
  const auto over_sample = [&](const Vec3& x) {
    return x.x >= r.sample_min.x && x.x <= r.sample_max.x && x.y >= r.sample_min.y &&
           x.y <= r.sample_max.y;
  };

  // The surface: the median top of columns two mean diameters wide over the sample.
  const double column = 2.0 * diameter;
  const int nx = std::max(1, static_cast<int>((r.sample_max.x - r.sample_min.x) / column));
  const int ny = std::max(1, static_cast<int>((r.sample_max.y - r.sample_min.y) / column));
  std::vector<double> top(static_cast<std::size_t>(nx * ny), r.floor);
  for (const DensitySphere& s : spheres) {
    if (!over_sample(s.centre)) continue;
    const int ix = std::min(nx - 1, static_cast<int>((s.centre.x - r.sample_min.x) /
                                                     (r.sample_max.x - r.sample_min.x) * nx));
    const int iy = std::min(ny - 1, static_cast<int>((s.centre.y - r.sample_min.y) /
                                                     (r.sample_max.y - r.sample_min.y) * ny));
    double& t = top[static_cast<std::size_t>(iy * nx + ix)];
    t = std::max(t, s.centre.z + s.radius);
  }
  std::nth_element(top.begin(), top.begin() + static_cast<std::ptrdiff_t>(top.size() / 2),
                   top.end());
  r.surface_height = top[top.size() / 2] - r.floor;
  r.depth = options.depth_fraction * r.surface_height;
  if (!(r.depth > 0.0)) throw std::invalid_argument("bulk density: the bed has no height");
  r.sample_max.z = r.floor + r.depth;

  // Mass and solid volume inside the slab.
  double mass = 0.0, solid = 0.0, weighted = 0.0, total_mass = 0.0;
  for (const DensitySphere& s : spheres) {
    if (!over_sample(s.centre)) continue;
    ++r.spheres;
    const double volume = 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
    const double inside = sphere_fraction_below(s.centre.z, s.radius, r.floor + r.depth) -
                          sphere_fraction_below(s.centre.z, s.radius, r.floor);
    solid += inside * volume;
    mass += inside * volume * s.density;
    weighted += volume * s.density * s.density;
    total_mass += volume * s.density;
  }
  const double slab =
      (r.sample_max.x - r.sample_min.x) * (r.sample_max.y - r.sample_min.y) * r.depth;
  r.bulk_density = mass / slab;
  r.solid_fraction = solid / slab;
  r.particle_density = total_mass > 0.0 ? weighted / total_mass : 0.0;
  return r;
}

}  // namespace clod
