#pragma once
// Which thread works on which particles: one contiguous range of blocks per thread, kept from
// step to step, in the pair loop, the reduce and the integrate pass alike.
//
// The two cores of this machine reach each other's caches only through a link that costs about
// 165 ns a line one way (a ping-pong between them takes 330 ns a round trip). A schedule that
// hands blocks out as threads come free moves each particle's lines from core to core at every
// step: on the full-scale funnel, whose 18,000 particles fit in one core's cache, the integrate
// pass gained nothing from its second thread and the reduce cost a sixth of the pair loop. A
// range that stays with its thread keeps its particles where they were last written; only the
// pairs across a boundary read the other core's lines.
//
// The cores do not run at the same speed from minute to minute (a virtual machine's cores share
// their hosts), and a fixed half each lost a fifth on the 200k bed: the ranges follow the
// speeds measured in the steps before. Each block has a weight (its listed pairs and its
// particles); each thread's speed is the weight it got through per second of its pair loop,
// averaged over recent steps; the ranges split the weight in proportion to the speeds. A
// boundary moves only once the balance it would give is off by more than most of a block, so
// that it does not flip between two blocks at every step. Blocks are the unit of the sums
// (compute_pair_forces), so the ranges move no result: the run is the same whatever the split.
#include <cstddef>
#include <span>
#include <vector>

namespace clod {

class ThreadSplit {
 public:
  /// Ranges of the blocks of `weight` for `threads` threads, from the speeds recorded so far
  /// (equal speeds at first, or when the thread count changes).
  void plan(std::span<const double> weight, std::size_t threads);
  std::size_t threads() const { return bounds_.empty() ? 0 : bounds_.size() - 1; }
  /// Thread t's blocks: first(t) .. end(t) - 1.
  std::size_t first(std::size_t t) const { return bounds_[t]; }
  std::size_t end(std::size_t t) const { return bounds_[t + 1]; }
  /// Thread t spent `seconds` on its range of the last plan.
  void record(std::size_t t, double seconds);
  /// The weight thread t got per second, averaged (0 before any record).
  double speed(std::size_t t) const { return t < speed_.size() ? speed_[t] : 0.0; }

  /// How much of a new speed goes into the average: about the last ten steps count.
  static constexpr double kSpeedAveraging = 0.1;
  /// A boundary moves when the balance it would give is off by more than this share of the
  /// weight of the block next to it.
  static constexpr double kHysteresis = 0.75;

 private:
  std::vector<std::size_t> bounds_;   // threads + 1 block indices, first 0, last the block count
  std::vector<double> range_weight_;  // per thread: the weight of its range in the last plan
  std::vector<double> speed_;         // per thread: weight per second, averaged
  std::vector<double> cumulative_;    // plan()'s scratch: the weight before each block
};

}  // namespace clod
