#include "particles/box_fill.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace clod {

namespace {

/// Dense grid over the fill box (plus a margin), cells at least one largest diameter wide.
class PlacementGrid {
 public:
  PlacementGrid(const Vec3& lo, const Vec3& hi, double cell, std::size_t expected) {
    cell_ = cell;
    for (int a = 0; a < 3; ++a) {
      origin_[a] = lo[a] - cell;
      dims_[a] = static_cast<int>(std::ceil((hi[a] - lo[a]) / cell)) + 3;
    }
    // Coarsen until the grid is at most a few cells per expected sphere.
    while (static_cast<double>(dims_[0]) * dims_[1] * dims_[2] > 8.0 * expected + 4096.0) {
      cell_ *= 1.5;
      for (int a = 0; a < 3; ++a)
        dims_[a] = static_cast<int>(std::ceil((hi[a] - lo[a]) / cell_)) + 3;
    }
    cells_.resize(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2]);
  }

  void insert(const Vec3& x, double r) {
    const int c = index(x);
    if (c < 0) return;
    cells_[static_cast<std::size_t>(c)].push_back(static_cast<std::uint32_t>(centres_.size()));
    centres_.push_back(x);
    radii_.push_back(r);
  }

  bool free(const Vec3& x, double r) const {
    int base[3];
    for (int a = 0; a < 3; ++a) base[a] = static_cast<int>(std::floor((x[a] - origin_[a]) / cell_));
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int cx = base[0] + dx, cy = base[1] + dy, cz = base[2] + dz;
          if (cx < 0 || cy < 0 || cz < 0 || cx >= dims_[0] || cy >= dims_[1] || cz >= dims_[2])
            continue;
          for (std::uint32_t k :
               cells_[static_cast<std::size_t>((cz * dims_[1] + cy) * dims_[0] + cx)]) {
            const double reach = r + radii_[k];
            if (norm2(x - centres_[k]) < reach * reach) return false;
          }
        }
    return true;
  }

 private:
  int index(const Vec3& x) const {
    int c[3];
    for (int a = 0; a < 3; ++a) {
      c[a] = static_cast<int>(std::floor((x[a] - origin_[a]) / cell_));
      if (c[a] < 0 || c[a] >= dims_[a]) return -1;
    }
    return (c[2] * dims_[1] + c[1]) * dims_[0] + c[0];
  }

  double cell_ = 1.0;
  Vec3 origin_;
  std::array<int, 3> dims_{};
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
};

}  // namespace

BoxFillResult fill_box(const BoxFillRequest& request, std::span<const Vec3> existing_centres,
                       std::span<const double> existing_radii) {
  BoxFillResult result;
  const double r_max = request.size.max_radius();
  double existing_max = 0.0;
  for (double r : existing_radii) existing_max = std::max(existing_max, r);
  PlacementGrid grid(request.min, request.max, 2.0 * std::max(r_max, existing_max),
                     request.count + existing_centres.size());
  for (std::size_t k = 0; k < existing_centres.size(); ++k) {
    const Vec3& x = existing_centres[k];
    bool near = true;
    for (int a = 0; a < 3; ++a) {
      near = near && x[a] > request.min[a] - 2.0 * existing_max - r_max &&
             x[a] < request.max[a] + 2.0 * existing_max + r_max;
    }
    if (near) grid.insert(x, existing_radii[k]);
  }
  std::mt19937_64 rng(request.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  result.centres.reserve(request.count);
  result.radii.reserve(request.count);
  for (std::size_t n = 0; n < request.count; ++n) {
    const double r = request.size.sample(rng);
    bool placed = false;
    for (int attempt = 0; attempt < request.attempts_per_particle && !placed; ++attempt) {
      Vec3 x;
      for (int a = 0; a < 3; ++a) {
        const double lo = request.min[a] + r, hi = request.max[a] - r;
        x[a] = lo + (hi - lo) * unit(rng);
      }
      if (grid.free(x, r)) {
        grid.insert(x, r);
        result.centres.push_back(x);
        result.radii.push_back(r);
        placed = true;
      }
    }
    if (!placed) {
      ++result.failed;
      if (request.stop_at_first_failure) {
        result.failed = request.count - result.centres.size();
        break;
      }
    }
  }
  return result;
}

}  // namespace clod
