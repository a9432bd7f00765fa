#include "neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "neighbor/regrow.hpp"

namespace clod {

namespace {

/// Writes every partner j > i within range of particle i at out[count...], in stencil order,
/// and advances count. `out` only grows (its size is a capacity; count is the length), so that
/// no element is ever initialised twice.
///
/// The stencil is visited as runs of consecutive cells (nine for a 3 x 3 x 3 block), and within
/// a run the test is branch-free: every candidate is written at the end of the row and kept
/// only if it is a partner. `j > i` is true for about half of the candidates in no pattern a
/// predictor can learn, and the distance test for a few; as branches, and with the overhead of
/// 27 separate cells, they were most of a funnel's rebuild time.
///
/// When the slots are in cell order (the grid's in_slot_order(): a rebuild that has just sorted
/// the particles by the same cells), a run's members are consecutive slots, and every j > i of
/// the run lies after i: the search starts there, and tests about half of the candidates, with
/// the same partners in the same order.
void append_partners(std::size_t i, std::span<const Vec3> positions, std::span<const double> radius,
                     const Domain& domain, double extra_range, const CellGrid& grid,
                     std::vector<std::uint32_t>& scratch, std::vector<std::uint32_t>& out,
                     std::size_t& count) {
  const Vec3 xi = positions[i];
  const double ri = radius[i] + extra_range;
  const auto self = static_cast<std::uint32_t>(i);
  const bool periodic = domain.any_periodic();
  const bool in_slot_order = grid.in_slot_order();
  grid.for_each_neighbor_run(
      grid.cell_of(i), scratch, [&](std::uint32_t first, std::uint32_t last) {
        std::span<const std::uint32_t> members = grid.particles_in(first, last);
        if (in_slot_order && !members.empty() && members.front() <= self) {
          members =
              members.subspan(std::min<std::size_t>(members.size(), self + 1 - members.front()));
        }
        if (count + members.size() > out.size()) out.resize(2 * (count + members.size()));
        std::uint32_t* row = out.data();
        for (const std::uint32_t j : members) {
          const Vec3 d = periodic ? domain.minimum_image(xi - positions[j]) : xi - positions[j];
          const double reach = ri + radius[j];
          row[count] = j;
          count += static_cast<std::size_t>((j > self) & (norm2(d) < reach * reach));
        }
      });
}

/// Calls task(b) for each block b of `blocks` blocks of kRowBlock rows, in parallel: each thread
/// on the blocks that start in its rows when `thread_rows` has one range per thread of the team,
/// otherwise blocks go to threads as they come free. The rows are `rows`; a team only for more
/// than two blocks' worth.
template <class Task>
void for_each_row_block(std::size_t blocks, std::size_t block_rows, std::size_t rows,
                        std::span<const std::size_t> thread_rows, const Task& task) {
  const auto blocks_from = [&](std::size_t row) {
    return std::min(blocks, (std::min(row, rows) + block_rows - 1) / block_rows);
  };
#pragma omp parallel if (rows > 2 * block_rows)
  {
    const auto team = static_cast<std::size_t>(omp_get_num_threads());
    if (team > 1 && thread_rows.size() == team + 1) {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      for (std::size_t b = blocks_from(thread_rows[t]); b < blocks_from(thread_rows[t + 1]); ++b) {
        task(b);
      }
    } else {
#pragma omp for schedule(dynamic, 1)
      for (std::size_t b = 0; b < blocks; ++b) task(b);
    }
  }
}

}  // namespace

void NeighborList::build(std::span<const Vec3> positions, std::span<const double> radius,
                         const Domain& domain, double extra_range, double cell_size,
                         std::span<const std::size_t> old_slot,
                         std::span<const std::size_t> thread_rows) {
  const std::size_t n = positions.size();
  grid_.build(positions, domain, cell_size);

  // One search pass: blocks of rows, each filling its own buffer, then one copy into the CSR
  // arrays. Rows keep stencil order and blocks are fixed, so the list is the same whatever the
  // thread count. (A count pass followed by a fill pass, as before, did every distance test
  // twice.)
  const std::size_t blocks = (n + kRowBlock - 1) / kRowBlock;
  block_partners_.resize(blocks);
  // The previous list stays readable while the new rows are counted into the spare offsets. The
  // buffers keep their capacity from build to build: fresh allocations of this size come
  // straight from the kernel, and their first-touch page faults were a third of a funnel's
  // rebuild.
  std::vector<std::size_t>& offsets = spare_offsets_;
  offsets.resize(n + 1);
  offsets[0] = 0;
  const auto search = [&](std::size_t b) {
    thread_local std::vector<std::uint32_t> scratch;  // the stencil's cells, periodic images
    std::vector<std::uint32_t>& out = block_partners_[b];
    std::size_t count = 0;
    const std::size_t end = std::min(n, (b + 1) * kRowBlock);
    for (std::size_t i = b * kRowBlock; i < end; ++i) {
      const std::size_t before = count;
      append_partners(i, positions, radius, domain, extra_range, grid_, scratch, out, count);
      offsets[i + 1] = count - before;
    }
  };
  for_each_row_block(blocks, kRowBlock, n, thread_rows, search);
  for (std::size_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];

  // The previous list's history, reduced to its non-empty entries (the pairs that touch or
  // have touched), keyed by their old rows. Only these can carry over: every other new pair
  // starts from an empty history anyway. Keeping this small table instead of a whole second
  // copy of the list saves one history entry (64 B) per listed pair, most of which never
  // touch, and the lookups below scan short rows.
  const bool have_old = !partner_.empty() && old_slot.size() == n;
  if (have_old) keep_touched_history();

  regrow(partner_, offsets[n]);
  history_.resize_for_overwrite(offsets[n]);
  const auto fill = [&](std::size_t b) {
    const std::vector<std::uint32_t>& found = block_partners_[b];
    const std::size_t first = offsets[b * kRowBlock];
    const std::size_t end = std::min(n, (b + 1) * kRowBlock);
    // The block's partners are the first (offsets[end] - first) entries of its buffer.
    std::copy_n(found.begin(), offsets[end] - first,
                partner_.begin() + static_cast<std::ptrdiff_t>(first));
    for (std::size_t i = b * kRowBlock; i < end; ++i) {
      const std::size_t oi = have_old ? old_slot[i] : kNewSlot;
      for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
        history_.clear(k);
        if (oi == kNewSlot) continue;
        const std::size_t oj = old_slot[partner_[k]];
        if (oj == kNewSlot) continue;
        const std::size_t lo = std::min(oi, oj), hi = std::max(oi, oj);
        for (std::size_t q = kept_offsets_[lo]; q < kept_offsets_[lo + 1]; ++q) {
          if (kept_partner_[q] == hi) {
            const ContactHistory h = kept_history_.get(q);
            history_.set(k, oi == lo ? h : swapped(h));
            break;
          }
        }
      }
    }
  };
  for_each_row_block(blocks, kRowBlock, n, thread_rows, fill);
  offsets_.swap(offsets);

  build_incoming(n);
  ++builds_;
}

void NeighborList::keep_touched_history() {
  const std::size_t rows = offsets_.size() - 1;
  const std::size_t blocks = (rows + kRowBlock - 1) / kRowBlock;
  // Count per block, then fill each block's part: the table is the same whatever the threads.
  kept_block_start_.assign(blocks + 1, 0);
#pragma omp parallel for schedule(static) if (rows > 2048)
  for (std::size_t b = 0; b < blocks; ++b) {
    std::size_t count = 0;
    const std::size_t end = offsets_[std::min(rows, (b + 1) * kRowBlock)];
    for (std::size_t q = offsets_[b * kRowBlock]; q < end; ++q) {
      count += history_.empty_at(q) ? 0 : 1;
    }
    kept_block_start_[b + 1] = count;
  }
  for (std::size_t b = 0; b < blocks; ++b) kept_block_start_[b + 1] += kept_block_start_[b];
  kept_offsets_.resize(rows + 1);
  regrow(kept_partner_, kept_block_start_[blocks]);
  // Switched on here, before the parallel fill, so that no set() below allocates.
  if (history_.keeps_rolling_springs()) kept_history_.keep_rolling_springs();
  kept_history_.resize_for_overwrite(kept_block_start_[blocks]);
  kept_offsets_[0] = 0;
#pragma omp parallel for schedule(static) if (rows > 2048)
  for (std::size_t b = 0; b < blocks; ++b) {
    std::size_t out = kept_block_start_[b];
    const std::size_t end = std::min(rows, (b + 1) * kRowBlock);
    for (std::size_t i = b * kRowBlock; i < end; ++i) {
      for (std::size_t q = offsets_[i]; q < offsets_[i + 1]; ++q) {
        if (history_.empty_at(q)) continue;
        kept_partner_[out] = partner_[q];
        kept_history_.set(out, history_.get(q));
        ++out;
      }
      kept_offsets_[i + 1] = out;
    }
  }
}

void NeighborList::restore(Saved saved) {
  offsets_ = std::move(saved.offsets);
  partner_ = std::move(saved.partner);
  history_.assign(saved.history);
  builds_ = saved.builds;
  build_incoming(offsets_.empty() ? 0 : offsets_.size() - 1);
}

void NeighborList::build_incoming(std::size_t n) {
  // Transposed index: for each j, slots for the pairs (in ascending pair order) where it is the
  // partner.
  incoming_offsets_.assign(n + 1, 0);
  for (std::uint32_t j : partner_) ++incoming_offsets_[j + 1];
  for (std::size_t j = 0; j < n; ++j) incoming_offsets_[j + 1] += incoming_offsets_[j];
  regrow(incoming_slot_, partner_.size());
  std::vector<std::size_t>& fill = spare_offsets_;  // free until the next build
  fill.assign(incoming_offsets_.begin(), incoming_offsets_.end() - 1);
  for (std::size_t k = 0; k < partner_.size(); ++k) {
    incoming_slot_[k] = static_cast<std::uint32_t>(fill[partner_[k]]++);
  }
}

}  // namespace clod
