#include "particles/placement_grid.hpp"

#include <cmath>

namespace clod {

PlacementGrid::PlacementGrid(const Vec3& lo, const Vec3& hi, double cell, std::size_t expected)
    : cell_(cell) {
  const auto fit = [&] {
    for (int a = 0; a < 3; ++a) {
      dims_[a] = static_cast<int>(std::ceil((hi[a] - lo[a]) / cell_)) + 3;
    }
  };
  fit();
  while (static_cast<double>(dims_[0]) * dims_[1] * dims_[2] >
         8.0 * static_cast<double>(expected) + 4096.0) {
    cell_ *= 1.5;
    fit();
  }
  for (int a = 0; a < 3; ++a) origin_[a] = lo[a] - cell_;
  head_.assign(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2], kEnd);
  next_.reserve(expected);
  centres_.reserve(expected);
  radii_.reserve(expected);
}

int PlacementGrid::cell_index(const Vec3& x) const {
  int c[3];
  for (int a = 0; a < 3; ++a) {
    c[a] = static_cast<int>(std::floor((x[a] - origin_[a]) / cell_));
    if (c[a] < 0 || c[a] >= dims_[a]) return -1;
  }
  return (c[2] * dims_[1] + c[1]) * dims_[0] + c[0];
}

void PlacementGrid::insert(const Vec3& x, double r) {
  const int c = cell_index(x);
  if (c < 0) return;
  const auto k = static_cast<std::uint32_t>(centres_.size());
  next_.push_back(head_[static_cast<std::size_t>(c)]);
  head_[static_cast<std::size_t>(c)] = k;
  centres_.push_back(x);
  radii_.push_back(r);
}

bool PlacementGrid::free(const Vec3& x, double r) const {
  int base[3];
  for (int a = 0; a < 3; ++a) base[a] = static_cast<int>(std::floor((x[a] - origin_[a]) / cell_));
  for (int dz = -1; dz <= 1; ++dz) {
    const int cz = base[2] + dz;
    if (cz < 0 || cz >= dims_[2]) continue;
    for (int dy = -1; dy <= 1; ++dy) {
      const int cy = base[1] + dy;
      if (cy < 0 || cy >= dims_[1]) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        const int cx = base[0] + dx;
        if (cx < 0 || cx >= dims_[0]) continue;
        for (std::uint32_t k =
                 head_[static_cast<std::size_t>((cz * dims_[1] + cy) * dims_[0] + cx)];
             k != kEnd; k = next_[k]) {
          const double reach = r + radii_[k];
          if (norm2(x - centres_[k]) < reach * reach) return false;
        }
      }
    }
  }
  return true;
}

}  // namespace clod
