// PairShares keeps the second particle's share of every acting pair, and nothing for the rest.
#include "solver/pair_shares.hpp"

#include <gtest/gtest.h>

namespace clod {
namespace {

PairShares::Share share(double v) {
  return {{v, 0, 0}, {0, v, 0}, v};
}

TEST(PairShares, EachActingPairFindsItsOwnShareAndTheOthersNone) {
  // 1,000 rows (four blocks), 3,000 pairs; every third pair acts, in the block of its row.
  const std::size_t rows = 1000, pairs = 3000;
  PairShares shares;
  shares.reset(rows, pairs);
  ASSERT_EQ(shares.blocks(), 4u);
  for (std::size_t b = 0; b < shares.blocks(); ++b) shares.begin_block(b);
  for (std::size_t k = 0; k < pairs; ++k) {
    const std::size_t row = k / 3, block = row / PairShares::kRows;
    if (k % 3 == 0) shares.set(k, block, share(static_cast<double>(k)));
  }
  for (std::size_t k = 0; k < pairs; ++k) {
    const PairShares::Share* s = shares.find(k);
    if (k % 3 != 0) {
      EXPECT_EQ(s, nullptr) << k;
      continue;
    }
    ASSERT_NE(s, nullptr) << k;
    EXPECT_EQ(s->force.x, static_cast<double>(k));
    EXPECT_EQ(s->torque_j.y, static_cast<double>(k));
    EXPECT_EQ(s->rolling_j, static_cast<double>(k));
  }
}

TEST(PairShares, AStepStartsFromNothingAndAClearedPairHasNoShare) {
  PairShares shares;
  shares.reset(10, 4);
  shares.begin_block(0);
  shares.set(0, 0, share(1));
  shares.set(1, 0, share(2));
  // The next step: pair 0 stops acting, pair 1 acts again with a new value.
  shares.begin_block(0);
  shares.clear(0);
  shares.set(1, 0, share(5));
  EXPECT_EQ(shares.find(0), nullptr);
  ASSERT_NE(shares.find(1), nullptr);
  EXPECT_EQ(shares.find(1)->rolling_j, 5.0);
  // A new list: every pair starts without a share.
  shares.reset(10, 4);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(shares.find(k), nullptr);
}

TEST(PairShares, HandlesSplitTheirBitsByTheNumberOfBlocks) {
  // 2^20 rows give 4,096 blocks (12 bits), leaving 20 bits for the index within a block: the
  // last block's shares must not collide with the first's, nor with "none".
  const std::size_t rows = std::size_t{1} << 20;
  PairShares shares;
  shares.reset(rows, 4);
  ASSERT_EQ(shares.blocks(), 4096u);
  shares.begin_block(0);
  shares.begin_block(4095);
  shares.set(0, 0, share(1));
  shares.set(1, 4095, share(2));
  shares.set(2, 4095, share(3));
  EXPECT_EQ(shares.find(0)->rolling_j, 1.0);
  EXPECT_EQ(shares.find(1)->rolling_j, 2.0);
  EXPECT_EQ(shares.find(2)->rolling_j, 3.0);
  EXPECT_EQ(shares.find(3), nullptr);
}

TEST(PairShares, APooledBlockGivesItsBufferBackToTheNextBlockOfItsThread) {
  // Three blocks on one thread's pool: block 0 takes a buffer, block 1 a second one while 0
  // still holds its shares; once 0 is released, block 2 gets 0's buffer back (the same memory,
  // which is the point: it is still in the cache), and 1's shares are untouched.
  PairShares shares;
  shares.reset(3 * PairShares::kRows, 6);
  shares.reclaim(2);
  shares.begin_pooled_block(0, 1);
  shares.set(0, 0, share(10));
  shares.set(1, 0, share(11));
  shares.begin_pooled_block(1, 1);
  shares.set(2, 1, share(20));
  const PairShares::Share* first = shares.find(0);
  ASSERT_NE(first, nullptr);
  EXPECT_NE(shares.find(2), first);
  shares.release(0, 1);
  shares.begin_pooled_block(2, 1);
  shares.set(4, 2, share(30));
  EXPECT_EQ(shares.find(4), first);
  EXPECT_EQ(shares.find(4)->rolling_j, 30.0);
  EXPECT_EQ(shares.find(2)->rolling_j, 20.0);
  // Another thread's pool is its own: its first block gets a buffer of its own.
  shares.begin_pooled_block(0, 0);
  shares.set(0, 0, share(40));
  EXPECT_NE(shares.find(0), first);
  EXPECT_NE(shares.find(0), shares.find(2));
  EXPECT_EQ(shares.find(4)->rolling_j, 30.0);
  // A new step: reclaim frees every buffer, and the pool hands them out again.
  shares.reclaim(2);
  shares.begin_pooled_block(0, 1);
  shares.set(0, 0, share(50));
  shares.begin_pooled_block(1, 1);
  shares.set(2, 1, share(60));
  EXPECT_TRUE(shares.find(0) == first || shares.find(2) == first);
  EXPECT_EQ(shares.find(0)->rolling_j, 50.0);
  EXPECT_EQ(shares.find(2)->rolling_j, 60.0);
}

TEST(PairShares, ABlockOfItsOwnAndAPooledOneDoNotShareMemory) {
  PairShares shares;
  shares.reset(2 * PairShares::kRows, 2);
  shares.reclaim(1);
  shares.begin_block(0);
  shares.set(0, 0, share(1));
  shares.begin_pooled_block(1, 0);
  shares.set(1, 1, share(2));
  shares.release(1, 0);
  shares.begin_pooled_block(1, 0);
  shares.set(1, 1, share(3));
  EXPECT_EQ(shares.find(0)->rolling_j, 1.0);
  EXPECT_EQ(shares.find(1)->rolling_j, 3.0);
}

}  // namespace
}  // namespace clod
