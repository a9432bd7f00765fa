#include "neighbor/neighbor_list.hpp"

#include <algorithm>

namespace clod {

namespace {

/// Calls visit(j) for every candidate partner j > i within range of particle i.
template <class Visit>
void for_each_partner(std::size_t i, std::span<const Vec3> positions,
                      std::span<const double> radius, const Domain& domain, double extra_range,
                      const CellGrid& grid, std::vector<std::uint32_t>& scratch, Visit&& visit) {
  const Vec3 xi = positions[i];
  const double ri = radius[i] + extra_range;
  grid.for_each_neighbor_cell(grid.cell_of(i), scratch, [&](std::uint32_t cell) {
    for (std::uint32_t j : grid.particles_in(cell)) {
      if (j <= i) continue;
      const Vec3 d = domain.minimum_image(xi - positions[j]);
      const double reach = ri + radius[j];
      if (norm2(d) < reach * reach) visit(j);
    }
  });
}

}  // namespace

void NeighborList::build(std::span<const Vec3> positions, std::span<const double> radius,
                         const Domain& domain, double extra_range, double cell_size,
                         std::span<const std::size_t> old_slot) {
  const std::size_t n = positions.size();
  grid_.build(positions, domain, cell_size);

  // One search pass: blocks of rows, each filling its own buffer, then one copy into the CSR
  // arrays. Rows keep stencil order and blocks are fixed, so the list is the same whatever the
  // thread count. (A count pass followed by a fill pass, as before, did every distance test
  // twice.)
  const std::size_t blocks = (n + kRowBlock - 1) / kRowBlock;
  block_partners_.resize(blocks);
  // The previous list stays readable while the new one is written into the spare buffers, which
  // keep their capacity from build to build: fresh allocations of this size come straight from
  // the kernel, and their first-touch page faults were a third of a funnel's rebuild.
  std::vector<std::size_t>& offsets = spare_offsets_;
  offsets.resize(n + 1);
  offsets[0] = 0;
#pragma omp parallel if (n > 2048)
  {
    std::vector<std::uint32_t> scratch;
#pragma omp for schedule(dynamic, 1)
    for (std::size_t b = 0; b < blocks; ++b) {
      std::vector<std::uint32_t>& out = block_partners_[b];
      out.clear();
      const std::size_t end = std::min(n, (b + 1) * kRowBlock);
      for (std::size_t i = b * kRowBlock; i < end; ++i) {
        const std::size_t before = out.size();
        for_each_partner(i, positions, radius, domain, extra_range, grid_, scratch,
                         [&](std::uint32_t j) { out.push_back(j); });
        offsets[i + 1] = out.size() - before;
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
  std::vector<std::uint32_t>& partner = spare_partner_;
  std::vector<ContactHistory>& history = spare_history_;
  partner.resize(offsets[n]);
  history.resize(offsets[n]);

  // Copy the partners and map the previous list's history onto the new pairs (every entry is
  // written: the old history, or none).
  const std::vector<std::size_t>& old_offsets = offsets_;
  const std::vector<std::uint32_t>& old_partner = partner_;
  const std::vector<ContactHistory>& old_history = history_;
  const bool have_old = !old_partner.empty() && old_slot.size() == n;
#pragma omp parallel for schedule(dynamic, 1) if (n > 2048)
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::vector<std::uint32_t>& found = block_partners_[b];
    const std::size_t first = offsets[b * kRowBlock];
    std::copy(found.begin(), found.end(), partner.begin() + static_cast<std::ptrdiff_t>(first));
    const std::size_t end = std::min(n, (b + 1) * kRowBlock);
    for (std::size_t i = b * kRowBlock; i < end; ++i) {
      const std::size_t oi = have_old ? old_slot[i] : kNewSlot;
      for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
        history[k] = ContactHistory{};
        if (oi == kNewSlot) continue;
        const std::size_t oj = old_slot[partner[k]];
        if (oj == kNewSlot) continue;
        const std::size_t lo = std::min(oi, oj), hi = std::max(oi, oj);
        for (std::size_t q = old_offsets[lo]; q < old_offsets[lo + 1]; ++q) {
          if (old_partner[q] == hi) {
            history[k] = oi == lo ? old_history[q] : swapped(old_history[q]);
            break;
          }
        }
      }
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
  std::vector<std::size_t>& fill = spare_offsets_;  // free until the next build
  fill.assign(incoming_offsets_.begin(), incoming_offsets_.end() - 1);
  for (std::size_t k = 0; k < partner_.size(); ++k) {
    incoming_pair_[fill[partner_[k]]++] = static_cast<std::uint32_t>(k);
  }
}

}  // namespace clod
