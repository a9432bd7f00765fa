// Results do not depend on the thread count: a cohesive, frictional, rolling granular flow run
// with 1, 2 and 3 threads ends in bit-identical states (forces are computed per pair and
// gathered per particle in a fixed order; wall sums go over fixed blocks).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "support/falling_bed.hpp"

namespace clod {
namespace {

std::unique_ptr<Simulation> falling_bed() {
  return test::falling_bed(4000, 0.03, 0.06, 5, {0.1, -0.05, -0.5});
}

std::vector<double> state(const Simulation& sim) {
  std::vector<double> out;
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (const Vec3* v : {&p.position[i], &p.velocity[i], &p.angular_velocity[i]}) {
      out.insert(out.end(), {v->x, v->y, v->z});
    }
    out.push_back(static_cast<double>(p.id[i]));
  }
  return out;
}

/// Runs the falling bed of `count` particles in a `width`² x `depth` box for 400 steps on 1, 2
/// and 3 threads, and expects bit-identical states, with contacts and rebuilds along the way.
void expect_same_state_on_one_two_and_three_threads(std::size_t count, double width, double depth) {
  const int saved = omp_get_max_threads();
  std::vector<std::vector<double>> states;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    auto sim = test::falling_bed(count, width, depth, 5, {0.1, -0.05, -0.5});
    for (int s = 0; s < 400; ++s) sim->step();
    EXPECT_GT(sim->active_pair_contacts(), 500u);
    EXPECT_GT(sim->neighbors().builds(), 2u);
    states.push_back(state(*sim));
  }
  omp_set_num_threads(saved);
  for (std::size_t k : {1u, 2u}) {
    ASSERT_EQ(states[0].size(), states[k].size());
    EXPECT_EQ(std::memcmp(states[0].data(), states[k].data(), states[0].size() * sizeof(double)), 0)
        << "on " << k + 1 << " threads";
  }
}

TEST(Determinism, OneTwoAndThreeThreadsGiveBitIdenticalStates) {
  expect_same_state_on_one_two_and_three_threads(4000, 0.03, 0.06);
}

TEST(Determinism, RangesOfBlocksPerThreadGiveTheSameStateAsOneThread) {
  // The pair loop gives each thread a range of consecutive 1,024-particle blocks (four 256-row
  // pair blocks each; ThreadSplit) and reduces a block inside the loop once every row with a
  // partner in it is done: on 1 thread always, on more only when those rows lie in the same
  // range. This bed (10 blocks) takes both paths on 2 and 3 threads, whose ranges move with the
  // threads' measured speeds. A loop that reduced blocks too early, before another thread's rows
  // had read their velocities, failed these tests in each of three tries.
  expect_same_state_on_one_two_and_three_threads(10000, 0.04, 0.08);
}

TEST(Determinism, SameSeedSameRun) {
  auto a = falling_bed();
  auto b = falling_bed();
  for (int s = 0; s < 100; ++s) {
    a->step();
    b->step();
  }
  EXPECT_EQ(state(*a), state(*b));
}

}  // namespace
}  // namespace clod
