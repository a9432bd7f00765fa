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
//
// Shares live for part of one step only: from their block's rows to the reduce of the last
// particle they go to. A block whose shares are all read by its own thread soon after (the
// pair loop reduces most blocks on the way) takes a buffer from that thread's pool and gives
// it back once read, so that the same few buffers, in the core's cache, serve the whole step.
// With a buffer of its own per block, every step wrote each block's shares to fresh lines:
// read from memory before the first write, and written back to memory after the last read.
#include <cstdint>
#include <limits>
#include <memory>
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
    own_.resize(blocks);  // a block's buffer keeps its capacity from step to step
    buffer_.resize(blocks);
    base_.resize(blocks);
    for (std::size_t b = 0; b < blocks; ++b) {
      buffer_[b] = &own_[b].shares;
      base_[b] = own_[b].shares.data();
    }
    unsigned block_bits = 1;
    while (block_bits < 31 && (std::size_t{1} << block_bits) < blocks) ++block_bits;
    local_bits_ = 32 - block_bits;
  }
  std::size_t blocks() const { return own_.size(); }

  /// Pools for `threads` threads, every buffer in them free: at the start of a step's pair
  /// loop, before its threads start (the pools keep their buffers from step to step).
  void reclaim(std::size_t threads) {
    if (pool_.size() < threads) pool_.resize(threads);
    for (Pool& pool : pool_) {
      pool.free.clear();
      for (const auto& buffer : pool.owned) pool.free.push_back(buffer.get());
    }
  }
  /// Empties block b's own buffer before its rows are evaluated again.
  void begin_block(std::size_t block) { start(block, &own_[block].shares); }
  /// Block b's rows are evaluated again into a buffer of thread `thread`'s pool, which holds
  /// them until release(b, thread); that thread alone may use its pool.
  void begin_pooled_block(std::size_t block, std::size_t thread) {
    Pool& pool = pool_[thread];
    if (pool.free.empty()) {
      pool.owned.push_back(std::make_unique<std::vector<Share>>());
      pool.free.push_back(pool.owned.back().get());
    }
    std::vector<Share>* buffer = pool.free.back();
    pool.free.pop_back();
    start(block, buffer);
  }
  /// Block b's shares have all been read: its pooled buffer goes back to the pool. (Checked
  /// builds fill it with NaN first, so that a share read after its release spoils the sums.)
  void release(std::size_t block, std::size_t thread) {
    std::vector<Share>* buffer = buffer_[block];
#ifndef NDEBUG
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    for (Share& share : *buffer) share = {{nan, nan, nan}, {nan, nan, nan}, nan};
#endif
    pool_[thread].free.push_back(buffer);
  }
  /// The pair of transposed-index slot `slot`, in a row of block `block`, has this share.
  void set(std::size_t slot, std::size_t block, const Share& share) {
    std::vector<Share>& shares = *buffer_[block];
    // The last index is left out so that no handle can equal kNone.
    if (shares.size() + 1 >= std::size_t{1} << local_bits_) too_many_shares(local_bits_);
    handle_[slot] = static_cast<std::uint32_t>(block << local_bits_ | shares.size());
    shares.push_back(share);
    // Written only when the buffer moved (it grows): neighbouring blocks' entries share a cache
    // line, and their blocks may be another thread's.
    if (base_[block] != shares.data()) base_[block] = shares.data();
  }
  /// The pair of slot `slot` does not act this step.
  void clear(std::size_t slot) {
    handle_[slot] = kNone;
  }
  /// Its share, or nullptr when it did not act.
  const Share* find(std::size_t slot) const {
    const std::uint32_t h = handle_[slot];
    if (h == kNone) return nullptr;
    return base_[h >> local_bits_] + (h & ((std::uint32_t{1} << local_bits_) - 1));
  }

 private:
  void start(std::size_t block, std::vector<Share>* buffer) {
    buffer->clear();
    // Written only when they change: neighbouring blocks' entries share a cache line, and
    // their blocks may be another thread's.
    if (buffer_[block] != buffer) buffer_[block] = buffer;
    if (base_[block] != buffer->data()) base_[block] = buffer->data();
  }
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
  // A thread's buffers: those it made, and those free now. Each pool on lines of its own.
  struct alignas(64) Pool {
    std::vector<std::unique_ptr<std::vector<Share>>> owned;
    std::vector<std::vector<Share>*> free;
  };
  std::vector<std::uint32_t> handle_;        // per slot: block << local_bits_ | index
  std::vector<Block> own_;                   // per block of kRows rows: a buffer of its own
  std::vector<std::vector<Share>*> buffer_;  // per block: the buffer it fills this step
  std::vector<Pool> pool_;                   // per thread
  // Each block's first share, 8 B a block: the reduce finds a share through this small array,
  // which stays in the first-level cache, instead of through the vectors' 64-B Block records.
  std::vector<Share*> base_;
  unsigned local_bits_ = 31;
};

}  // namespace clod
