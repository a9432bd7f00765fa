#pragma once
// A uniform grid of sphere centres for placing new spheres without overlap (random sequential
// placement: the box fill, the factories). Each cell heads a chain of the spheres in it (one
// head per cell, one link per sphere), so that filling it costs two arrays and no allocation
// per cell: cheap enough to fill anew for every batch a factory inserts, which for a factory
// whose box is full until the soil below settles is every step.
#include <array>
#include <cstdint>
#include <vector>

#include "math/vec3.hpp"

namespace clod {

class PlacementGrid {
 public:
  /// Covers the box [lo, hi] with a margin of one cell on every side. `cell` must be at least
  /// the largest sum of two radii that free() compares (the sphere asked about and any sphere
  /// inserted); the grid coarsens it until it has at most about eight cells per `expected`
  /// sphere, so that a sparse box does not cost a dense array.
  PlacementGrid(const Vec3& lo, const Vec3& hi, double cell, std::size_t expected);

  /// Keeps a sphere. A centre outside the covered box (beyond the margin) is not kept: callers
  /// insert only the spheres that can reach into [lo, hi], which the margin holds.
  void insert(const Vec3& x, double r);

  /// No kept sphere overlaps the sphere (x, r), x in [lo, hi]: the same test, with the same
  /// arithmetic, as comparing against every kept sphere, over the 27 cells around x only.
  bool free(const Vec3& x, double r) const;

  std::size_t size() const { return centres_.size(); }

 private:
  int cell_index(const Vec3& x) const;  // -1 outside the grid

  static constexpr std::uint32_t kEnd = 0xffffffffu;
  double cell_ = 1.0;
  Vec3 origin_;
  std::array<int, 3> dims_{};
  std::vector<std::uint32_t> head_;  // per cell: the last sphere inserted in it, or kEnd
  std::vector<std::uint32_t> next_;  // per sphere: the one inserted in its cell before it
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
};

}  // namespace clod
