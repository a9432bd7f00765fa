#include "neighbor/pair_history.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace clod {
namespace {

bool same_bits(const ContactHistory& a, const ContactHistory& b) {
  return std::memcmp(&a, &b, sizeof(ContactHistory)) == 0;
}

TEST(PairHistory, EveryFieldReadsBackAsSetAndAClearedEntryIsEmpty) {
  PairHistory h;
  h.resize_for_overwrite(3);
  for (std::size_t k = 0; k < 3; ++k) h.clear(k);
  const ContactHistory spring{{1e-7, -2e-7, 3e-9}, {}, 1.0, std::sqrt(1e-5)};
  const ContactHistory negative_zero_root{{1e-7, 0, 0}, {}, 0.0, -0.0};
  h.set(0, spring);
  h.set(2, negative_zero_root);
  EXPECT_TRUE(same_bits(h.get(0), spring));
  EXPECT_TRUE(same_bits(h.get(2), negative_zero_root));
  EXPECT_TRUE(same_bits(h.get(1), ContactHistory{}));
  EXPECT_TRUE(h.bonded(0));
  EXPECT_FALSE(h.bonded(2));
  EXPECT_FALSE(h.keeps_rolling_springs()) << "no entry had one";
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(h.empty_at(k), is_empty(h.get(k))) << k;
  h.clear(0);
  EXPECT_TRUE(h.empty_at(0));
  EXPECT_TRUE(same_bits(h.get(0), ContactHistory{}));
}

TEST(PairHistory, ARollingSpringSwitchesTheirStorageOnAndTheOthersReadEmpty) {
  PairHistory h;
  h.resize_for_overwrite(4);
  for (std::size_t k = 0; k < 4; ++k) h.set(k, {{1e-8 * static_cast<double>(k), 0, 0}, {}, 1.0});
  const ContactHistory rolling{{0, 0, 0}, {1e-9, -2e-9, 3e-9}, 1.0, 0.02};
  h.set(2, rolling);
  ASSERT_TRUE(h.keeps_rolling_springs());
  EXPECT_TRUE(same_bits(h.get(2), rolling));
  EXPECT_EQ(h.get(1).rolling.x, 0.0);
  EXPECT_EQ(h.get(3).tangential.x, 1e-8 * 3.0) << "entries set before keep their springs";
  // Only the rolling spring is left: the entry is not empty until it goes too.
  h.set(2, {{0, 0, 0}, {1e-9, 0, 0}, 0.0, 0.0});
  EXPECT_FALSE(h.empty_at(2));
  h.clear(2);
  EXPECT_TRUE(h.empty_at(2));
  // Growing keeps the storage on, and a set entry there holds its spring.
  h.resize_for_overwrite(40);
  h.set(39, rolling);
  EXPECT_TRUE(same_bits(h.get(39), rolling));
}

TEST(PairHistory, TheFlagIsStoredAsZeroOrOne) {
  // The law writes only 0 and 1; any other value reads back as bonded (1).
  PairHistory h;
  h.resize_for_overwrite(1);
  h.set(0, {{0, 0, 0}, {}, 0.5, 0.0});
  EXPECT_EQ(h.get(0).bonded, 1.0);
  h.clear(0);
  h.set_acting(0, {1e-7, 0, 0}, 0.03);
  EXPECT_TRUE(h.bonded(0));
  EXPECT_TRUE(same_bits(h.get(0), ContactHistory{{1e-7, 0, 0}, {}, 1.0, 0.03}));
}

TEST(PairHistory, UnpackAndAssignRoundTripTheWholeEntries) {
  std::vector<ContactHistory> entries;
  for (int k = 0; k < 2500; ++k) {
    const double id = k;
    entries.push_back({{1e-9 * id, 0, -1e-9}, {}, k % 3 == 0 ? 1.0 : 0.0, 1e-4 * id});
  }
  entries[1234].rolling = {0, 4e-9, 0};
  PairHistory h;
  h.assign(entries);
  EXPECT_TRUE(h.keeps_rolling_springs());
  const std::vector<ContactHistory> back = h.unpacked();
  ASSERT_EQ(back.size(), entries.size());
  EXPECT_EQ(std::memcmp(back.data(), entries.data(), entries.size() * sizeof(ContactHistory)), 0);
}

TEST(PairHistory, TheHotFieldsTakeHalfAWholeEntry) {
  // The point of the split: two entries' springs to a cache line, none straddling one.
  EXPECT_EQ(sizeof(PairHistory::Spring), sizeof(ContactHistory) / 2);
  EXPECT_EQ(alignof(PairHistory::Spring), 32u);
}

}  // namespace
}  // namespace clod
