// The threads' ranges of blocks (ThreadSplit): contiguous, covering every block once, balanced
// by weight at equal speeds, in proportion to the measured speeds otherwise, and steady while
// the balance is within the hysteresis.
#include "solver/thread_split.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

namespace clod {
namespace {

double range_weight(const ThreadSplit& split, const std::vector<double>& weight, std::size_t t) {
  return std::accumulate(weight.begin() + static_cast<std::ptrdiff_t>(split.first(t)),
                         weight.begin() + static_cast<std::ptrdiff_t>(split.end(t)), 0.0);
}

void expect_ranges_cover(const ThreadSplit& split, std::size_t blocks, std::size_t threads) {
  ASSERT_EQ(split.threads(), threads);
  EXPECT_EQ(split.first(0), 0u);
  EXPECT_EQ(split.end(threads - 1), blocks);
  for (std::size_t t = 0; t + 1 < threads; ++t) EXPECT_EQ(split.end(t), split.first(t + 1));
  for (std::size_t t = 0; t < threads; ++t) EXPECT_LE(split.first(t), split.end(t));
}

/// A split of `weight` planned once, its threads timed at `seconds` each, and planned again.
ThreadSplit planned_after(const std::vector<double>& weight, const std::vector<double>& seconds) {
  ThreadSplit split;
  split.plan(weight, seconds.size());
  for (std::size_t t = 0; t < seconds.size(); ++t) split.record(t, seconds[t]);
  split.plan(weight, seconds.size());
  return split;
}

TEST(ThreadSplit, EqualSpeedsSplitTheWeightNotTheBlocks) {
  // A funnel-like list: the top blocks hold falling grains with few pairs, the bottom a pile.
  std::vector<double> weight(20, 100.0);
  for (std::size_t b = 0; b < 5; ++b) weight[b] = 1000.0;
  ThreadSplit split;
  split.plan(weight, 2);
  expect_ranges_cover(split, 20, 2);
  // 5,000 + 1,500 = 6,500 in all: half is 3,250, after three and a bit of the heavy blocks.
  EXPECT_EQ(split.end(0), 3u);
  EXPECT_NEAR(range_weight(split, weight, 0), 3000.0, 1e-9);
  // One thread: everything.
  split.plan(weight, 1);
  expect_ranges_cover(split, 20, 1);
}

TEST(ThreadSplit, AFasterThreadGetsMoreInProportionToItsSpeed) {
  const std::vector<double> weight(60, 1.0);
  ThreadSplit split;
  split.plan(weight, 2);
  EXPECT_EQ(split.end(0), 30u);
  // Thread 0 gets through its 30 blocks in 1 s, thread 1 through its 30 in 2 s: 2:1.
  split.record(0, 1.0);
  split.record(1, 2.0);
  EXPECT_DOUBLE_EQ(split.speed(0), 30.0);
  EXPECT_DOUBLE_EQ(split.speed(1), 15.0);
  split.plan(weight, 2);
  expect_ranges_cover(split, 60, 2);
  EXPECT_EQ(split.end(0), 40u);
  // Three threads at 3:2:1 of the same work (20 blocks each at first).
  const ThreadSplit three = planned_after(weight, {20.0 / 3.0, 20.0 / 2.0, 20.0 / 1.0});
  expect_ranges_cover(three, 60, 3);
  EXPECT_EQ(three.end(0), 30u);
  EXPECT_EQ(three.end(1), 50u);
}

TEST(ThreadSplit, SpeedsAreAveragedOverRecentSteps) {
  const std::vector<double> weight(10, 1.0);
  ThreadSplit split;
  split.plan(weight, 2);
  split.record(0, 1.0);  // 5 blocks a second
  split.plan(weight, 2);
  split.record(0, 0.5);  // 10: a tenth of the way there
  EXPECT_DOUBLE_EQ(split.speed(0), 5.0 + ThreadSplit::kSpeedAveraging * 5.0);
  // Nothing measured, or nothing to measure, changes nothing.
  split.record(0, 0.0);
  split.record(5, 1.0);
  EXPECT_DOUBLE_EQ(split.speed(0), 5.5);
}

TEST(ThreadSplit, ABoundaryStaysWhileTheBalanceIsWithinTheHysteresis) {
  const std::vector<double> weight(100, 1.0);
  ThreadSplit split;
  split.plan(weight, 2);
  ASSERT_EQ(split.end(0), 50u);
  // Thread 1 a little slower: 50 blocks in 1.0 s against 1.025 s wants the boundary at 50.6,
  // nearer to block edge 51 but within 0.75 of a block of where it is: it stays.
  EXPECT_EQ(planned_after(weight, {1.0, 1.025}).end(0), 50u);
  // 10 % slower wants it at 52.4: it moves, to the nearest block edge.
  EXPECT_EQ(planned_after(weight, {1.0, 1.1}).end(0), 52u);
}

TEST(ThreadSplit, FewerBlocksThanThreadsAndEmptyWeights) {
  ThreadSplit split;
  const std::vector<double> two(2, 1.0);
  split.plan(two, 4);
  expect_ranges_cover(split, 2, 4);
  const std::vector<double> none;
  split.plan(none, 2);
  expect_ranges_cover(split, 0, 2);
  const std::vector<double> zero(6, 0.0);
  split.plan(zero, 2);
  expect_ranges_cover(split, 6, 2);
  // A new thread count starts again from equal speeds.
  const std::vector<double> weight(30, 1.0);
  split.plan(weight, 2);
  split.record(0, 1.0);
  split.record(1, 3.0);
  split.plan(weight, 3);
  EXPECT_EQ(split.speed(0), 0.0);
  EXPECT_EQ(split.end(0), 10u);
  EXPECT_EQ(split.end(1), 20u);
}

}  // namespace
}  // namespace clod
