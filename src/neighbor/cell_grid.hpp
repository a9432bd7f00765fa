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
  /// How cells are numbered, and so the order of sorted(): x fastest and z slowest, or (for a
  /// spatial sort) with the slowest axis the one that has more than twice as many cells as z,
  /// if any. Each slab of cells across the slowest axis then holds few particles, and a
  /// particle's neighbours lie within about two slabs of it in the sorted order: for a long,
  /// flat bed (200,000 particles, 250 x 50 x 21 cells) that is about 1,700 particles instead
  /// of 20,000, so that the pair loop finds its partners, and the reduce the shares of its
  /// particles, in the core's cache. A tall scene (a funnel) keeps z slowest.
  enum class Order { kZSlowest, kLongAxisSlowest };
  /// Bins positions into cells no smaller than `min_cell_size` (m). Periodic axes span the domain;
  /// other axes span the particles' bounding box. Only kZSlowest cells can be searched
  /// (neighbor_cells, for_each_neighbor_run).
  void build(std::span<const Vec3> positions, const Domain& domain, double min_cell_size,
             Order order = Order::kZSlowest);

  std::size_t cell_count() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }
  std::uint32_t cell_of(std::size_t particle) const { return cell_of_[particle]; }
  /// Particles of one cell, in ascending slot order.
  std::span<const std::uint32_t> particles_in(std::uint32_t cell) const {
    return particles_in(cell, cell);
  }
  /// Particles of the consecutive cells first .. last, in ascending cell order and, within a
  /// cell, ascending slot order.
  std::span<const std::uint32_t> particles_in(std::uint32_t first, std::uint32_t last) const {
    return {sorted_.data() + cell_start_[first], sorted_.data() + cell_start_[last + 1]};
  }
  /// All particles ordered by cell (the spatial-sorting order).
  std::span<const std::uint32_t> sorted() const { return sorted_; }
  /// Whether the slots are already in that order (sorted()[k] == k): then the particles of
  /// consecutive cells are consecutive slots.
  bool in_slot_order() const { return in_slot_order_; }
  /// The distinct cells adjacent to (and including) `cell`, periodic images folded.
  void neighbor_cells(std::uint32_t cell, std::vector<std::uint32_t>& out) const;
  /// Calls visit(first, last) for the same cells, in the same (ascending) order, merged into
  /// runs of consecutive cells: along x the three cells of a stencil row are consecutive, so a
  /// search pays its per-cell overhead (two index loads, a loop set-up) nine times instead of
  /// 27. Without a periodic axis the stencil is a clipped 3 x 3 x 3 block, visited without a
  /// list.
  template <class Visit>
  void for_each_neighbor_run(std::uint32_t cell, std::vector<std::uint32_t>& scratch,
                             Visit&& visit) const {
    if (periodic_[0] || periodic_[1] || periodic_[2]) {
      neighbor_cells(cell, scratch);  // sorted and distinct
      std::size_t k = 0;
      while (k < scratch.size()) {
        std::size_t end = k + 1;
        while (end < scratch.size() && scratch[end] == scratch[end - 1] + 1) ++end;
        visit(scratch[k], scratch[end - 1]);
        k = end;
      }
      return;
    }
    const auto nx = static_cast<std::uint32_t>(dims_[0]), ny = static_cast<std::uint32_t>(dims_[1]),
               nz = static_cast<std::uint32_t>(dims_[2]);
    const std::uint32_t cx = cell % nx, cy = (cell / nx) % ny, cz = cell / (nx * ny);
    const std::uint32_t x0 = cx > 0 ? cx - 1 : 0, x1 = cx + 1 < nx ? cx + 1 : cx;
    const std::uint32_t y0 = cy > 0 ? cy - 1 : 0, y1 = cy + 1 < ny ? cy + 1 : cy;
    const std::uint32_t z0 = cz > 0 ? cz - 1 : 0, z1 = cz + 1 < nz ? cz + 1 : cz;
    for (std::uint32_t z = z0; z <= z1; ++z)
      for (std::uint32_t y = y0; y <= y1; ++y) {
        const std::uint32_t row = (z * ny + y) * nx;
        visit(row + x0, row + x1);
      }
  }
  /// Calls visit(c) for the same cells, one at a time.
  template <class Visit>
  void for_each_neighbor_cell(std::uint32_t cell, std::vector<std::uint32_t>& scratch,
                              Visit&& visit) const {
    for_each_neighbor_run(cell, scratch, [&](std::uint32_t first, std::uint32_t last) {
      for (std::uint32_t c = first; c <= last; ++c) visit(c);
    });
  }

 private:
  /// Narrows the open axes of [lo, hi] to leave out a few far particles (see there).
  static void trim_far_tails(std::span<const Vec3> positions, const Domain& domain,
                             double cell_size, Vec3& lo, Vec3& hi);

  std::array<int, 3> dims_{1, 1, 1};
  std::array<int, 3> axes_{0, 1, 2};  // fastest to slowest, for the cell numbers
  std::array<bool, 3> periodic_{};
  Vec3 origin_;
  Vec3 inv_size_;
  std::vector<std::uint32_t> cell_of_, cell_start_, sorted_;
  bool in_slot_order_ = false;
};

}  // namespace clod
