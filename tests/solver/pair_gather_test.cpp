// The pair loop's vector gather (src/solver/pair_gather.hpp) against the scalar gather, one pair
// at a time: both fill the batch's lanes for the same law, so a cohesive, frictional, rolling bed
// falling onto a floor in a laterally periodic box (minimum images, contacts forming, persisting
// and breaking, lists rebuilt, blocks whose pairs do not fill whole groups of eight) ends in
// bit-identical states, on one thread and on two.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "solver/pair_gather.hpp"
#include "support/falling_bed.hpp"

namespace clod {
namespace {

std::vector<double> state(const Simulation& sim) {
  std::vector<double> out;
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (const Vec3* v :
         {&p.position[i], &p.velocity[i], &p.angular_velocity[i], &p.force[i], &p.torque[i]}) {
      out.insert(out.end(), {v->x, v->y, v->z});
    }
    out.push_back(p.rolling_resistance[i]);
  }
  return out;
}

std::vector<double> run(bool vector_gather, int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  auto bed = test::falling_bed(3000, 0.03, 0.05, 17, {0.1, -0.05, -0.5}, true, vector_gather);
  for (int s = 0; s < 400; ++s) bed->step();
  omp_set_num_threads(before);
  EXPECT_EQ(bed->used_vector_gather(), vector_gather);
  EXPECT_GT(bed->active_pair_contacts(), 500u);
  EXPECT_GT(bed->neighbors().builds(), 2u);
  return state(*bed);
}

TEST(PairGather, EightPairsAtATimeGiveTheScalarGathersRunBitForBit) {
  if (!pair_gather_available()) GTEST_SKIP() << "this CPU has no AVX-512: the scalar gather runs";
  const std::vector<double> scalar = run(false, 1);
  for (int threads : {1, 2}) {
    const std::vector<double> vector = run(true, threads);
    ASSERT_EQ(vector.size(), scalar.size());
    EXPECT_EQ(std::memcmp(vector.data(), scalar.data(), scalar.size() * sizeof(double)), 0)
        << threads << " thread(s)";
  }
}

TEST(PairGather, SeveralMaterialsTakeTheScalarGather) {
  // The vector gather takes one pair's parameters for all lanes: with two particle materials
  // the pair loop must not use it.
  Interaction in;
  in.surface_energy = 0.14;
  auto sim = test::make_simulation({test::soil(), test::steel()}, in, {}, 1e-6);
  sim->add_particle(test::sphere({0, 0, 0}, 1e-3, {}, {}, 0));
  sim->add_particle(test::sphere({1.9e-3, 0, 0}, 1e-3, {}, {}, 1));
  sim->step();
  EXPECT_FALSE(sim->used_vector_gather());
  EXPECT_GT(sim->active_pair_contacts(), 0u);
}

}  // namespace
}  // namespace clod
