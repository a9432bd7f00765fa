#pragma once
// The second particle's share of each pair force, from the pair loop to the reduce.
//
// The pair loop evaluates each listed pair once, in the row of its first particle i, and adds
// i's share to i's row sums; j's share (the force, j's torque and j's dry rolling resistance)
// waits here until the reduce gathers it in j's fixed order. Most listed pairs are in the skin
// and out of range, so shares are stored only for the pairs that act: packed per block of
// kRows rows, with one 4-byte handle per listed pair. (A share per listed pair, as before, was
// 57 bytes for every pair, most of them never read.) Blocks are fixed, so the handles, and the
// results, are the same whatever the thread count. A handle is filed under the pair's slot in
// the list's transposed index (NeighborList::incoming_slot), not under the pair: the reduce
// then reads particle j's handles in sequence, and only the shares themselves are scattered.
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "math/vec3.hpp"

namespace clod {

class PairShares {
 public:
  struct Share {
    Vec3 force;              ///< on i (j gets -force)
    Vec3 torque_j;           ///< on j
    double rolling_j = 0.0;  ///< dry rolling resistance on j (N m)
  };
  static constexpr std::size_t kRows = 256;  ///< rows per block (the pair loop's task)
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  /// Sizes for a list of `rows` rows and `pairs` pairs (slots), every pair without a share.
  void reset(std::size_t rows, std::size_t pairs) {
    if (pairs > handle_.capacity()) {  // release before growing: never hold two at once
      handle_.clear();
      handle_.reserve(pairs + pairs / 4);
    }
    handle_.assign(pairs, kNone);
    const std::size_t blocks = (rows + kRows - 1) / kRows;
    block_.resize(blocks);  // a block's buffer keeps its capacity from step to step
    base_.resize(blocks);
    for (std::size_t b = 0; b < blocks; ++b) base_[b] = block_[b].shares.data();
    unsigned block_bits = 1;
    while (block_bits < 31 && (std::size_t{1} << block_bits) < blocks) ++block_bits;
    local_bits_ = 32 - block_bits;
  }
  std::size_t blocks() const { return block_.size(); }

  /// Empties block b before its rows are evaluated again.
  void begin_block(std::size_t block) { block_[block].shares.clear(); }
  /// The pair of transposed-index slot `slot`, in a row of block `block`, has this share.
  void set(std::size_t slot, std::size_t block, const Share& share) {
    std::vector<Share>& shares = block_[block].shares;
    // The last index is left out so that no handle can equal kNone.
    if (shares.size() + 1 >= std::size_t{1} << local_bits_) too_many_shares(local_bits_);
    handle_[slot] = static_cast<std::uint32_t>(block << local_bits_ | shares.size());
    shares.push_back(share);
    // Written only when the buffer moved (it grows): neighbouring blocks' entries share a cache
    // line, and their blocks may be another thread's.
    if (base_[block] != shares.data()) base_[block] = shares.data();
  }
  /// The pair of slot `slot` does not act this step.
  void clear(std::size_t slot) { handle_[slot] = kNone; }
  /// Its share, or nullptr when it did not act.
  const Share* find(std::size_t slot) const {
    const std::uint32_t h = handle_[slot];
    if (h == kNone) return nullptr;
    return base_[h >> local_bits_] + (h & ((std::uint32_t{1} << local_bits_) - 1));
  }

 private:
  // Out of line, so that set() stays small enough for the pair loop to inline it.
  [[noreturn, gnu::cold, gnu::noinline]] static void too_many_shares(unsigned local_bits) {
    throw std::length_error("more than " + std::to_string((std::size_t{1} << local_bits) - 2) +
                            " acting pairs in " + std::to_string(kRows) +
                            " particles' rows (a share handle has 32 bits)");
  }
  // One block's shares, each on its own cache line: two threads filling neighbouring blocks
  // would otherwise write the same line at every push_back (false sharing).
  struct alignas(64) Block {
    std::vector<Share> shares;
  };
  std::vector<std::uint32_t> handle_;  // per slot: block << local_bits_ | index
  std::vector<Block> block_;           // per block of kRows rows: its acting pairs' shares
  // Each block's first share, 8 B a block: the reduce finds a share through this small array,
  // which stays in the first-level cache, instead of through the vectors' 64-B Block records.
  std::vector<Share*> base_;
  unsigned local_bits_ = 31;
};

}  // namespace clod
