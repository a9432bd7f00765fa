// The Verlet list finds exactly the pairs within range (periodic images included), and
// contact history follows particles through reordering.
#include "neighbor/neighbor_list.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <numeric>
#include <random>
#include <set>

namespace clod {
namespace {

struct Cloud {
  std::vector<Vec3> x;
  std::vector<double> r;
};

Cloud random_cloud(std::size_t n, const Domain& d, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.x.push_back({d.min.x + u(rng) * d.length(0), d.min.y + u(rng) * d.length(1),
                   d.min.z + u(rng) * d.length(2)});
    c.r.push_back(0.8e-3 + 0.4e-3 * u(rng));
  }
  return c;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> brute_force(const Cloud& c, const Domain& d,
                                                              double extra) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t i = 0; i < c.x.size(); ++i)
    for (std::uint32_t j = i + 1; j < c.x.size(); ++j) {
      const double reach = c.r[i] + c.r[j] + extra;
      if (norm2(d.minimum_image(c.x[i] - c.x[j])) < reach * reach) pairs.insert({i, j});
    }
  return pairs;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> listed(const NeighborList& list, std::size_t n) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k)
      pairs.insert({static_cast<std::uint32_t>(i), list.partner(k)});
  return pairs;
}

/// Each row is in stencil order: ascending cell, then ascending slot within a cell.
void expect_rows_in_stencil_order(const NeighborList& list, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = list.row_begin(i); k + 1 < list.row_end(i); ++k) {
      const std::uint32_t a = list.partner(k), b = list.partner(k + 1);
      const auto key = [&](std::uint32_t j) { return std::pair{list.grid().cell_of(j), j}; };
      EXPECT_LT(key(a), key(b)) << "row " << i;
    }
  }
}

/// The box of the brute-force suite, 20 x 12 x 15 mm, periodic along the given axes.
Domain box_of_the_suite(std::array<bool, 3> periodic) {
  Domain d;
  d.bounded = true;
  d.min = {0, 0, 0};
  d.max = {0.02, 0.012, 0.015};
  d.periodic = periodic;
  return d;
}

class NeighborListVsBruteForce : public ::testing::TestWithParam<std::array<bool, 3>> {};

TEST_P(NeighborListVsBruteForce, FindsExactlyThePairsInRange) {
  const Domain d = box_of_the_suite(GetParam());
  const Cloud c = random_cloud(3000, d, 7);
  const double extra = 0.3e-3;
  NeighborList list;
  list.build(c.x, c.r, d, extra, 2 * 1.2e-3 + extra, {});
  const auto expected = brute_force(c, d, extra);
  EXPECT_EQ(listed(list, c.x.size()), expected);
  EXPECT_GT(expected.size(), 1000u);
  // The transposed index gives every pair its own slot, in its partner's range, in ascending
  // pair order within that range.
  std::vector<std::size_t> slot_pair(list.pair_count(), NeighborList::kNewSlot);
  for (std::size_t k = 0; k < list.pair_count(); ++k) {
    const std::size_t slot = list.incoming_slot(k), j = list.partner(k);
    ASSERT_LT(slot, list.pair_count());
    EXPECT_EQ(slot_pair[slot], NeighborList::kNewSlot) << "slot " << slot << " given twice";
    slot_pair[slot] = k;
    EXPECT_GE(slot, list.incoming_begin(j));
    EXPECT_LT(slot, list.incoming_end(j));
  }
  for (std::size_t j = 0; j < c.x.size(); ++j) {
    for (std::size_t slot = list.incoming_begin(j); slot + 1 < list.incoming_end(j); ++slot)
      EXPECT_LT(slot_pair[slot], slot_pair[slot + 1]);
  }
  EXPECT_EQ(list.incoming_end(c.x.size() - 1), list.pair_count());
  // Each row is in stencil order: ascending cell, then ascending slot within a cell. The sums
  // over a row, and so every result, depend on that order; a search that visits the cells in
  // runs or skips some of them must give the same rows as one that visits each cell.
  expect_rows_in_stencil_order(list, c.x.size());
}

TEST_P(NeighborListVsBruteForce, SlotsInCellOrderGiveTheSameRows) {
  // A rebuild that has just sorted the particles by the search's own cells finds each row's
  // partners from the particle on (half of the stencil's candidates): the same pairs, in the
  // same stencil order, as the whole stencil.
  const Domain d = box_of_the_suite(GetParam());
  const Cloud c = random_cloud(3000, d, 11);
  const double extra = 0.3e-3, cell = 2 * 1.2e-3 + extra;
  CellGrid order;
  order.build(c.x, d, cell);
  Cloud sorted;
  for (const std::uint32_t k : order.sorted()) {
    sorted.x.push_back(c.x[k]);
    sorted.r.push_back(c.r[k]);
  }
  NeighborList list;
  list.build(sorted.x, sorted.r, d, extra, cell, {});
  ASSERT_TRUE(list.grid().in_slot_order());
  const auto expected = brute_force(sorted, d, extra);
  EXPECT_EQ(listed(list, sorted.x.size()), expected);
  EXPECT_GT(expected.size(), 1000u);
  expect_rows_in_stencil_order(list, sorted.x.size());
  // The unsorted cloud is not in slot order, and searches the whole stencil.
  NeighborList unsorted;
  unsorted.build(c.x, c.r, d, extra, cell, {});
  EXPECT_FALSE(unsorted.grid().in_slot_order());
}

INSTANTIATE_TEST_SUITE_P(Periodicity, NeighborListVsBruteForce,
                         ::testing::Values(std::array<bool, 3>{false, false, false},
                                           std::array<bool, 3>{true, true, false},
                                           std::array<bool, 3>{true, true, true}));

TEST(NeighborList, ThinPeriodicBoxWithFewCellsHasNoDuplicatePairs) {
  Domain d;
  d.bounded = true;
  d.min = {0, 0, 0};
  d.max = {0.006, 0.006, 0.05};  // two cells across x and y
  d.periodic = {true, true, false};
  const Cloud c = random_cloud(300, d, 3);
  NeighborList list;
  list.build(c.x, c.r, d, 0.2e-3, 2.6e-3, {});
  EXPECT_EQ(listed(list, c.x.size()).size(), list.pair_count());
  EXPECT_EQ(listed(list, c.x.size()), brute_force(c, d, 0.2e-3));
}

// A dense cloud and a few far strays, some of them in touching pairs, one pair straddling the
// cloud's edge: the grid spans the cloud (its cell count that of the cloud's box, not of the
// strays' 0.6 m), the strays are binned in its border cells, and the list is still exactly the
// pairs in range. Two clusters far apart are not strays: each holds more than 1/256 of the
// particles, so the grid spans both (with larger cells) and again finds every pair.
TEST(NeighborList, FarStraysAreBinnedAtTheBorderAndKeepTheirPairs) {
  Domain d;  // unbounded, open
  Domain core;
  core.min = {0, 0, 0};
  core.max = {0.02, 0.012, 0.015};
  Cloud c = random_cloud(4000, core, 11);
  const double extra = 0.3e-3, cell = 2 * 1.2e-3 + extra;
  const std::array<Vec3, 8> far{Vec3{0.3, 0.006, 0.007}, Vec3{-0.3, 0.006, 0.007},
                                Vec3{0.01, 0.25, 0.007}, Vec3{0.01, -0.28, 0.007},
                                Vec3{0.01, 0.006, 0.31}, Vec3{0.01, 0.006, -0.29},
                                Vec3{0.3, 0.25, 0.31},   Vec3{0.3, 0.0061, 0.0072}};
  for (const Vec3& x : far) {  // a touching pair at each place
    c.x.push_back(x);
    c.x.push_back(x + Vec3{1.9e-3, 0.3e-3, -0.2e-3});
    c.r.push_back(1.0e-3);
    c.r.push_back(1.0e-3);
  }
  // A pair straddling the cloud's +x face: one inside the box, one 1.5 mm beyond it.
  c.x.push_back({0.0199, 0.003, 0.003});
  c.x.push_back({0.0215, 0.003, 0.003});
  c.r.push_back(1.0e-3);
  c.r.push_back(1.0e-3);
  NeighborList list;
  list.build(c.x, c.r, d, extra, cell, {});
  const auto expected = brute_force(c, d, extra);
  EXPECT_EQ(listed(list, c.x.size()), expected);
  for (std::size_t k = 0; k < far.size(); ++k) {
    const auto i = static_cast<std::uint32_t>(4000 + 2 * k);
    EXPECT_TRUE(expected.contains({i, i + 1})) << "stray pair " << k;
  }
  // The cloud's box in cells of `cell`, with a margin of two per axis for the strays' tails.
  EXPECT_LT(list.grid().cell_count(), 11u * 7u * 9u * 8u);

  // Two clusters of 2,000, 0.4 m apart: no trimming, every pair found.
  Cloud two = random_cloud(2000, core, 12);
  const Cloud other = random_cloud(2000, core, 13);
  for (std::size_t i = 0; i < other.x.size(); ++i) {
    two.x.push_back(other.x[i] + Vec3{0.4, 0.0, 0.1});
    two.r.push_back(other.r[i]);
  }
  list.build(two.x, two.r, d, extra, cell, {});
  EXPECT_EQ(listed(list, two.x.size()), brute_force(two, d, extra));
}

TEST(NeighborList, HistoryFollowsParticlesThroughReordering) {
  Domain d;
  const Cloud c = random_cloud(500, {true, {0, 0, 0}, {0.01, 0.01, 0.01}, {}}, 11);
  NeighborList list;
  list.build(c.x, c.r, d, 0.2e-3, 2.6e-3, {});
  // Label every pair's history with the pair's identity (slot i, slot j).
  for (std::size_t i = 0; i < c.x.size(); ++i)
    for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k)
      list.history().set(
          k, {{static_cast<double>(i), static_cast<double>(list.partner(k)), 0}, {}, 1.0});
  // Reverse the slots: new slot s holds old slot n-1-s, so every pair's orientation flips.
  const std::size_t n = c.x.size();
  std::vector<std::size_t> old_slot(n);
  Cloud reversed;
  for (std::size_t s = 0; s < n; ++s) {
    old_slot[s] = n - 1 - s;
    reversed.x.push_back(c.x[n - 1 - s]);
    reversed.r.push_back(c.r[n - 1 - s]);
  }
  list.build(reversed.x, reversed.r, d, 0.2e-3, 2.6e-3, old_slot);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k) {
      const ContactHistory h = list.history().get(k);
      const double oi = static_cast<double>(old_slot[i]),
                   oj = static_cast<double>(old_slot[list.partner(k)]);
      // Stored as (lower old slot, higher old slot), seen now from the other side: negated.
      EXPECT_EQ(h.tangential.x, -std::min(oi, oj));
      EXPECT_EQ(h.tangential.y, -std::max(oi, oj));
      EXPECT_EQ(h.bonded, 1.0);
      ++checked;
    }
  EXPECT_GT(checked, 100u);
}

TEST(NeighborList, TouchedPairsKeepTheirHistoryAndTheRestStartEmpty) {
  // Only non-empty histories are carried to the next build. Mark every third pair (by its
  // particles' identities), drop every tenth particle and renumber the rest: the marked pairs
  // of surviving particles keep their marks, seen from the right side; no other pair has one.
  Domain d;
  const Cloud c = random_cloud(600, {true, {0, 0, 0}, {0.01, 0.01, 0.01}, {}}, 17);
  const std::size_t n = c.x.size();
  NeighborList list;
  list.build(c.x, c.r, d, 0.2e-3, 2.6e-3, {});
  auto marked = [](std::size_t a, std::size_t b) { return (a * 7 + b * 13) % 3 == 0; };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k) {
      const std::size_t j = list.partner(k);
      if (marked(std::min(i, j), std::max(i, j)))
        list.history().set(k,
                           {{static_cast<double>(i) + 1, static_cast<double>(j) + 1, 0}, {}, 1.0});
    }
  std::vector<std::size_t> old_slot;
  Cloud kept;
  for (std::size_t s = 0; s < n; ++s) {
    if (s % 10 == 3) continue;
    old_slot.push_back(s);
    kept.x.push_back(c.x[s]);
    kept.r.push_back(c.r[s]);
  }
  std::reverse(old_slot.begin(), old_slot.end());
  std::reverse(kept.x.begin(), kept.x.end());
  std::reverse(kept.r.begin(), kept.r.end());
  list.build(kept.x, kept.r, d, 0.2e-3, 2.6e-3, old_slot);
  std::size_t carried = 0, empty = 0;
  for (std::size_t i = 0; i < kept.x.size(); ++i)
    for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k) {
      const std::size_t oi = old_slot[i], oj = old_slot[list.partner(k)];
      const ContactHistory h = list.history().get(k);
      if (!marked(std::min(oi, oj), std::max(oi, oj))) {
        EXPECT_TRUE(is_empty(h)) << oi << " " << oj;
        ++empty;
        continue;
      }
      // Written from the lower old slot's side as (lo + 1, hi + 1); seen from oi's side now.
      const double sign = oi < oj ? 1.0 : -1.0;
      EXPECT_EQ(h.tangential.x, sign * static_cast<double>(std::min(oi, oj) + 1));
      EXPECT_EQ(h.tangential.y, sign * static_cast<double>(std::max(oi, oj) + 1));
      EXPECT_EQ(h.bonded, 1.0);
      ++carried;
    }
  EXPECT_GT(carried, 100u);
  EXPECT_GT(empty, 200u);
}

TEST(NeighborList, RowsGivenToThreadsGiveTheSameListAndHistory) {
  // Simulation gives each thread the rows of its particles in the pair loop; blocks handed out
  // as threads come free are the reference. The rows, their order and the carried history must
  // be the same whatever the split, the thread count, and a split that does not fall on a block.
  const int saved = omp_get_max_threads();
  const Domain d{true, {0, 0, 0}, {0.03, 0.02, 0.02}, {true, false, false}};
  const Cloud c = random_cloud(6000, d, 23);
  const std::size_t n = c.x.size();
  std::vector<std::size_t> reversed(n);
  std::iota(reversed.rbegin(), reversed.rend(), std::size_t{0});
  Cloud flipped{{c.x.rbegin(), c.x.rend()}, {c.r.rbegin(), c.r.rend()}};
  // Built, marked, rebuilt from the reversed order (so that the history must be looked up).
  const auto build_twice = [&](int threads, const std::vector<std::size_t>& rows) {
    omp_set_num_threads(threads);
    auto list = std::make_unique<NeighborList>();
    list->build(c.x, c.r, d, 0.3e-3, 2.7e-3, {}, rows);
    for (std::size_t k = 0; k < list->pair_count(); k += 3) {
      list->history().set(k, {{static_cast<double>(k), 1, 2}, {}, 1.0});
    }
    list->build(flipped.x, flipped.r, d, 0.3e-3, 2.7e-3, reversed, rows);
    return list;
  };
  const auto reference = build_twice(2, {});
  EXPECT_EQ(listed(*reference, n), brute_force(flipped, d, 0.3e-3));
  std::size_t carried = 0;
  for (std::size_t k = 0; k < reference->pair_count(); ++k) {
    carried += is_empty(reference->history().get(k)) ? 0 : 1;
  }
  EXPECT_GT(carried, 1000u);
  const std::vector<std::vector<std::size_t>> splits = {
      {0, 2048, n}, {0, 1500, n}, {0, n - 200, n}, {0, 0, n}, {0, 1024, 4096, n}};
  for (const std::vector<std::size_t>& rows : splits) {
    for (int threads : {2, 3}) {
      const auto list = build_twice(threads, rows);
      ASSERT_EQ(list->pair_count(), reference->pair_count());
      bool same = true;
      for (std::size_t i = 0; i <= n && same; ++i) {
        same = i == n || list->row_begin(i) == reference->row_begin(i);
      }
      for (std::size_t k = 0; k < list->pair_count() && same; ++k) {
        const ContactHistory a = list->history().get(k), b = reference->history().get(k);
        same = list->partner(k) == reference->partner(k) &&
               std::memcmp(&a, &b, sizeof(ContactHistory)) == 0;
      }
      EXPECT_TRUE(same) << rows.size() - 1 << " ranges on " << threads << " threads, the first "
                        << rows[1] << " rows";
    }
  }
  omp_set_num_threads(saved);
}

// The rebuild carries the touched histories over in PairHistory's form, which keeps rolling
// springs only once one is set; either way every field must come back bit for bit. `odd` is
// what one entry gets that the soil's models never write.
enum class OddEntry { kNone, kRollingSpring, kNegativeZeroRoot };

class NeighborListKeptHistory : public ::testing::TestWithParam<OddEntry> {};

TEST_P(NeighborListKeptHistory, EveryFieldSurvivesARebuildExactly) {
  Domain d;
  const Cloud c = random_cloud(400, {true, {0, 0, 0}, {0.01, 0.01, 0.01}, {}}, 23);
  const std::size_t n = c.x.size();
  NeighborList list;
  list.build(c.x, c.r, d, 0.2e-3, 2.6e-3, {});
  std::vector<ContactHistory> written;
  for (std::size_t k = 0; k < list.pair_count(); ++k) {
    const double id = static_cast<double>(k);
    ContactHistory h;
    switch (k % 4) {
      case 0:
        h = {{1e-7 * id, -2e-7, 3e-9}, {}, 1.0, std::sqrt(1e-5 + 1e-9 * id)};
        break;
      case 1:
        h = {{0, 0, 0}, {}, 1.0, 0.0};
        break;  // bonded, zero root
      case 2:
        h = {{-3e-8, 0, 1e-7 * id}, {}, 0.0, 0.0};
        break;  // a spring, not bonded
      default:
        h = {{0, 0, 0}, {}, 0.0, 0.01 + 1e-6 * id};
        break;  // a root, not bonded
    }
    written.push_back(h);
  }
  ContactHistory& odd = written[written.size() / 2];
  switch (GetParam()) {
    case OddEntry::kNone:
      break;
    case OddEntry::kRollingSpring:
      odd.rolling = {1e-9, -2e-9, 3e-9};
      break;
    case OddEntry::kNegativeZeroRoot:
      odd = {{1e-7, 0, 0}, {}, 0.0, -0.0};
      break;
  }
  for (std::size_t k = 0; k < written.size(); ++k) list.history().set(k, written[k]);
  std::vector<std::size_t> same_slot(n);
  for (std::size_t s = 0; s < n; ++s) same_slot[s] = s;
  list.build(c.x, c.r, d, 0.2e-3, 2.6e-3, same_slot);
  ASSERT_EQ(list.pair_count(), written.size());
  EXPECT_EQ(list.history().keeps_rolling_springs(), GetParam() == OddEntry::kRollingSpring);
  for (std::size_t k = 0; k < written.size(); ++k) {
    const ContactHistory h = list.history().get(k);
    ASSERT_EQ(std::memcmp(&h, &written[k], sizeof(ContactHistory)), 0) << "pair " << k;
  }
}

std::string odd_entry_name(const ::testing::TestParamInfo<OddEntry>& param) {
  constexpr std::array<const char*, 3> kNames{"Compact", "RollingSpring", "NegativeZeroRoot"};
  return kNames[static_cast<std::size_t>(param.param)];
}

INSTANTIATE_TEST_SUITE_P(Forms, NeighborListKeptHistory,
                         ::testing::Values(OddEntry::kNone, OddEntry::kRollingSpring,
                                           OddEntry::kNegativeZeroRoot),
                         odd_entry_name);

}  // namespace
}  // namespace clod
