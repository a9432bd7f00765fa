#pragma once
// Verlet half list with a skin, in CSR form, and the contact history aligned with its pairs.
// Each pair (i, j) is stored once, in the row of the lower slot i. A transposed index (the
// pairs in which a particle is j) lets forces be gathered per particle in a fixed order, so the
// result does not depend on the number of threads.
#include <cstdint>
#include <span>
#include <vector>

#include "contact/contact_history.hpp"
#include "math/vec3.hpp"
#include "neighbor/cell_grid.hpp"
#include "neighbor/domain.hpp"
#include "neighbor/pair_history.hpp"

namespace clod {

class NeighborList {
 public:
  /// Rebuilds the pairs closer than R_i + R_j + `extra_range`. The simulation passes each
  /// particle's radius plus its share of the skin as R, and the cohesive range as the extra;
  /// `cell_size` must be at least the largest R_i + R_j + extra_range.
  /// `old_slot[k]` is the slot particle k had when the previous list was built (or kNewSlot),
  /// so that contact history follows the particles through reordering and removal.
  /// `thread_rows`, if given, holds threads + 1 ascending rows, the first 0 and the last the
  /// particle count: thread t searches rows thread_rows[t] .. thread_rows[t + 1] - 1, those of
  /// its particles in the pair loop (Simulation's ThreadSplit), so that the rows it writes and
  /// the positions it reads stay in its core's cache. Without, blocks of rows go to threads as
  /// they come free. The list is the same either way.
  void build(std::span<const Vec3> positions, std::span<const double> radius, const Domain& domain,
             double extra_range, double cell_size, std::span<const std::size_t> old_slot,
             std::span<const std::size_t> thread_rows = {});

  static constexpr std::size_t kNewSlot = static_cast<std::size_t>(-1);

  /// The list as stored in a checkpoint: rows, partners, history and the build count.
  struct Saved {
    std::vector<std::size_t> offsets;
    std::vector<std::uint32_t> partner;
    std::vector<ContactHistory> history;
    std::size_t builds = 0;
  };
  /// The same, in place (no copies), valid until the next build; Simulation::save_state copies
  /// it into a Saved.
  struct SavedView {
    const std::vector<std::size_t>& offsets;
    const std::vector<std::uint32_t>& partner;
    const PairHistory& history;
    std::size_t builds = 0;
  };
  SavedView view() const { return {offsets_, partner_, history_, builds_}; }
  /// Restores a saved list exactly (the transposed index is derived from it).
  void restore(Saved saved);

  std::size_t pair_count() const { return partner_.size(); }
  std::size_t row_begin(std::size_t i) const { return offsets_[i]; }
  std::size_t row_end(std::size_t i) const { return offsets_[i + 1]; }
  std::uint32_t partner(std::size_t pair) const { return partner_[pair]; }
  /// Every pair's partner, in list order (partner(k) is partners()[k]).
  const std::uint32_t* partners() const { return partner_.data(); }
  /// The transposed index: the pairs in which particle j is the partner (the second particle)
  /// have the slots incoming_begin(j) .. incoming_end(j) - 1, in ascending pair order, and pair
  /// k has slot incoming_slot(k). The pair loop files j's share of pair k under its slot, so
  /// that the reduce reads j's shares' handles in sequence instead of looking each pair up.
  std::size_t incoming_begin(std::size_t j) const { return incoming_offsets_[j]; }
  std::size_t incoming_end(std::size_t j) const { return incoming_offsets_[j + 1]; }
  std::uint32_t incoming_slot(std::size_t pair) const { return incoming_slot_[pair]; }
  PairHistory& history() { return history_; }
  const PairHistory& history() const { return history_; }
  const CellGrid& grid() const { return grid_; }
  std::size_t builds() const { return builds_; }

 private:
  void build_incoming(std::size_t particles);
  CellGrid grid_;
  std::vector<std::size_t> offsets_{0};
  std::vector<std::uint32_t> partner_;
  PairHistory history_;
  std::vector<std::size_t> incoming_offsets_{0};
  std::vector<std::uint32_t> incoming_slot_;  // per pair: its slot in the transposed index
  std::size_t builds_ = 0;
  static constexpr std::size_t kRowBlock = 1024;            // rows per search task
  std::vector<std::vector<std::uint32_t>> block_partners_;  // search buffers, kept for reuse
  /// Copies the non-empty history entries of the current list into kept_* (by row).
  void keep_touched_history();
  std::vector<std::size_t> spare_offsets_;  // the next build's row offsets (capacity kept)
  // The previous list's non-empty history during a build, in CSR form by its rows.
  std::vector<std::size_t> kept_block_start_;
  std::vector<std::size_t> kept_offsets_;
  std::vector<std::uint32_t> kept_partner_;
  // The same fields as the list's own history (rolling springs kept if it keeps them).
  PairHistory kept_history_;
};

}  // namespace clod
