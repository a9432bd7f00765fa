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

}  // namespace
}  // namespace clod
