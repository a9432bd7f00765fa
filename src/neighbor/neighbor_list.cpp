#include "neighbor/neighbor_list.hpp"

#include <algorithm>

namespace clod {

namespace {

/// Calls visit(j) for every candidate partner j > i within range of particle i.
template <class Visit>
void for_each_partner(std::size_t i, std::span<const Vec3> positions,
                      std::span<const double> radius, const Domain& domain, double extra_range,
                      const CellGrid& grid, std::vector<std::uint32_t>& cells, Visit&& visit) {
  grid.neighbor_cells(grid.cell_of(i), cells);
  const Vec3 xi = positions[i];
  const double ri = radius[i] + extra_range;
  for (std::uint32_t cell : cells) {
    for (std::uint32_t j : grid.particles_in(cell)) {
      if (j <= i) continue;
      const Vec3 d = domain.minimum_image(xi - positions[j]);
      const double reach = ri + radius[j];
      if (norm2(d) < reach * reach) visit(j);
    }
  }
}

}  // namespace

void NeighborList::build(std::span<const Vec3> positions, std::span<const double> radius,
                         const Domain& domain, double extra_range, double cell_size,
                         std::span<const std::size_t> old_slot) {
  const std::size_t n = positions.size();
  grid_.build(positions, domain, cell_size);

  // Pass 1: count partners per particle; pass 2: fill. Rows stay in stencil order, so the list
  // is the same whatever the thread count.
  std::vector<std::size_t> counts(n + 1, 0);
#pragma omp parallel if (n > 2048)
  {
    std::vector<std::uint32_t> cells;
#pragma omp for schedule(dynamic, 512)
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t c = 0;
      for_each_partner(i, positions, radius, domain, extra_range, grid_, cells,
                       [&](std::uint32_t) { ++c; });
      counts[i + 1] = c;
    }
  }
  std::vector<std::size_t> offsets(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) offsets[i + 1] = offsets[i] + counts[i + 1];
  std::vector<std::uint32_t> partner(offsets[n]);
  std::vector<ContactHistory> history(offsets[n]);

  // Map the previous list's history onto the new pairs.
  const std::vector<std::size_t>& old_offsets = offsets_;
  const std::vector<std::uint32_t>& old_partner = partner_;
  const std::vector<ContactHistory>& old_history = history_;
  const bool have_old = !old_partner.empty() && old_slot.size() == n;
#pragma omp parallel if (n > 2048)
  {
    std::vector<std::uint32_t> cells;
#pragma omp for schedule(dynamic, 512)
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t k = offsets[i];
      for_each_partner(i, positions, radius, domain, extra_range, grid_, cells,
                       [&](std::uint32_t j) {
                         partner[k] = j;
                         if (have_old) {
                           const std::size_t oi = old_slot[i], oj = old_slot[j];
                           if (oi != kNewSlot && oj != kNewSlot) {
                             const std::size_t lo = std::min(oi, oj), hi = std::max(oi, oj);
                             for (std::size_t q = old_offsets[lo]; q < old_offsets[lo + 1]; ++q) {
                               if (old_partner[q] == hi) {
                                 history[k] = oi == lo ? old_history[q] : swapped(old_history[q]);
                                 break;
                               }
                             }
                           }
                         }
                         ++k;
                       });
    }
  }
  offsets_.swap(offsets);
  partner_.swap(partner);
  history_.swap(history);

  build_incoming(n);
  ++builds_;
}

void NeighborList::restore(Saved saved) {
  offsets_ = std::move(saved.offsets);
  partner_ = std::move(saved.partner);
  history_ = std::move(saved.history);
  builds_ = saved.builds;
  build_incoming(offsets_.empty() ? 0 : offsets_.size() - 1);
}

void NeighborList::build_incoming(std::size_t n) {
  // Transposed index: for each j, the pairs (in ascending pair order) where it is the partner.
  incoming_offsets_.assign(n + 1, 0);
  for (std::uint32_t j : partner_) ++incoming_offsets_[j + 1];
  for (std::size_t j = 0; j < n; ++j) incoming_offsets_[j + 1] += incoming_offsets_[j];
  incoming_pair_.resize(partner_.size());
  std::vector<std::size_t> fill(incoming_offsets_.begin(), incoming_offsets_.end() - 1);
  for (std::size_t k = 0; k < partner_.size(); ++k) {
    incoming_pair_[fill[partner_[k]]++] = static_cast<std::uint32_t>(k);
  }
}

}  // namespace clod
