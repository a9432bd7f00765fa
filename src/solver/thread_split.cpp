#include "solver/thread_split.hpp"

#include <algorithm>
#include <cmath>

namespace clod {

void ThreadSplit::plan(std::span<const double> weight, std::size_t threads) {
  const std::size_t blocks = weight.size();
  threads = std::max<std::size_t>(1, threads);
  if (speed_.size() != threads) {
    speed_.assign(threads, 0.0);
    bounds_.clear();
  }
  // A thread not measured yet counts at the speed of the others (all equal at first).
  double measured = 0.0, count = 0.0;
  for (double s : speed_) {
    if (s > 0.0) measured += s, count += 1.0;
  }
  const double fallback = count > 0.0 ? measured / count : 1.0;
  const auto share = [&](std::size_t t) { return speed_[t] > 0.0 ? speed_[t] : fallback; };
  double speeds = 0.0;
  for (std::size_t t = 0; t < threads; ++t) speeds += share(t);
  // cumulative[k]: the weight of blocks 0 .. k - 1. (Scratch kept from step to step, as every
  // buffer here: plan() runs at every step.)
  std::vector<double>& cumulative = cumulative_;
  cumulative.assign(blocks + 1, 0.0);
  for (std::size_t k = 0; k < blocks; ++k) cumulative[k + 1] = cumulative[k] + weight[k];
  const double total = cumulative[blocks];

  // Boundary t goes to the block edge nearest to where the weight before it is the first t
  // threads' share of the total. Each old boundary is read before it is replaced.
  const bool keep_old = bounds_.size() == threads + 1;
  if (!keep_old) bounds_.assign(threads + 1, 0);
  bounds_[0] = 0;
  double wanted = 0.0;
  std::size_t b = 0;
  for (std::size_t t = 1; t < threads; ++t) {
    wanted += total * share(t - 1) / speeds;
    while (b < blocks && cumulative[b] + 0.5 * weight[b] < wanted) ++b;
    std::size_t bound = b;
    if (keep_old && bounds_[t] <= blocks) {
      // The old boundary stays while it is off by less than kHysteresis of a block beside it.
      const std::size_t o = bounds_[t];
      const double block = std::max(o < blocks ? weight[o] : 0.0, o > 0 ? weight[o - 1] : 0.0);
      if (std::fabs(cumulative[o] - wanted) <= kHysteresis * block) bound = o;
    }
    bounds_[t] = std::clamp(bound, bounds_[t - 1], blocks);
  }
  bounds_[threads] = blocks;
  range_weight_.assign(threads, 0.0);
  for (std::size_t t = 0; t < threads; ++t) {
    range_weight_[t] = cumulative[bounds_[t + 1]] - cumulative[bounds_[t]];
  }
}

void ThreadSplit::record(std::size_t t, double seconds) {
  if (t >= range_weight_.size() || !(seconds > 0.0) || !(range_weight_[t] > 0.0)) return;
  const double now = range_weight_[t] / seconds;
  if (!std::isfinite(now)) return;
  speed_[t] = speed_[t] > 0.0 ? speed_[t] + kSpeedAveraging * (now - speed_[t]) : now;
}

}  // namespace clod
