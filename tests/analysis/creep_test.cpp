// median_displacement: particles matched by id across a reorder, the median of odd and even
// counts, particles that left or joined in between, and nothing in common.
#include <gtest/gtest.h>

#include <vector>

#include "analysis/creep.hpp"

namespace clod {
namespace {

TEST(MedianDisplacement, MatchesParticlesByIdAndTakesTheMedian) {
  // Ids 1..5 before; after, id 3 is gone and id 9 is new. Moves: 1 -> 0.1, 2 -> 0.4, 4 -> 0.2,
  // 5 -> 10 (one flung particle does not move the median).
  const std::vector<std::int64_t> before_ids{1, 2, 3, 4, 5};
  const std::vector<Vec3> before{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  const std::vector<std::int64_t> after_ids{1, 2, 4, 5, 9};
  const std::vector<Vec3> after{{0, 0.1, 0}, {1, 0, 0.4}, {3.2, 0, 0}, {14, 0, 0}, {7, 7, 7}};
  // Four matched: 0.1, 0.2, 0.4, 10 -> median (0.2 + 0.4) / 2.
  EXPECT_NEAR(median_displacement(before_ids, before, after_ids, after), 0.3, 1e-12);
  // Three matched (drop id 5 after): 0.1, 0.2, 0.4 -> 0.2.
  const std::vector<std::int64_t> fewer_ids{1, 2, 4};
  const std::vector<Vec3> fewer{{0, 0.1, 0}, {1, 0, 0.4}, {3.2, 0, 0}};
  EXPECT_NEAR(median_displacement(before_ids, before, fewer_ids, fewer), 0.2, 1e-12);
}

TEST(MedianDisplacement, NothingInCommonIsMinusOne) {
  const std::vector<std::int64_t> a{1, 2}, b{3, 4};
  const std::vector<Vec3> x{{0, 0, 0}, {1, 1, 1}};
  EXPECT_EQ(median_displacement(a, x, b, x), -1.0);
  EXPECT_EQ(median_displacement({}, {}, {}, {}), -1.0);
}

}  // namespace
}  // namespace clod
