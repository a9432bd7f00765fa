#pragma once
// Uniform cell grid, rebuilt with the neighbour list: particles counting-sorted by cell.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "math/vec3.hpp"
#include "neighbor/domain.hpp"

namespace clod {

class CellGrid {
 public:
  /// Bins positions into cells no smaller than `min_cell_size` (m). Periodic axes span the domain;
  /// other axes span the particles' bounding box.
  void build(std::span<const Vec3> positions, const Domain& domain, double min_cell_size);

  std::size_t cell_count() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }
  std::uint32_t cell_of(std::size_t particle) const { return cell_of_[particle]; }
  /// Particles of one cell, in ascending slot order.
  std::span<const std::uint32_t> particles_in(std::uint32_t cell) const {
    return {sorted_.data() + cell_start_[cell], sorted_.data() + cell_start_[cell + 1]};
  }
  /// All particles ordered by cell (the spatial-sorting order).
  std::span<const std::uint32_t> sorted() const { return sorted_; }
  /// The distinct cells adjacent to (and including) `cell`, periodic images folded.
  void neighbor_cells(std::uint32_t cell, std::vector<std::uint32_t>& out) const;

 private:
  std::array<int, 3> dims_{1, 1, 1};
  std::array<bool, 3> periodic_{};
  Vec3 origin_;
  Vec3 inv_size_;
  std::vector<std::uint32_t> cell_of_, cell_start_, sorted_;
};

}  // namespace clod
