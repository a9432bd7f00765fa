// The pair loop with the batched contact law (src/contact/contact_batch.hpp) against the same
// loop with the scalar law, one pair at a time: a cohesive, frictional, rolling bed falling onto a
// floor, with contacts forming, persisting, sliding and breaking and lists rebuilt, ends in
// bit-identical states. tests/contact/contact_batch_test.cpp checks single contacts.
#include <gtest/gtest.h>

#include <cstring>

#include "solver/pair_batch.hpp"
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
  }
  return out;
}

TEST(PairBatch, TheBatchedLawGivesTheScalarLawsRunBitForBit) {
  std::vector<std::vector<double>> states;
  for (bool batched : {true, false}) {
    auto bed = test::falling_bed(3000, 0.03, 0.05, 11, {0.1, -0.05, -0.5}, batched);
    for (int s = 0; s < 400; ++s) bed->step();
    EXPECT_GT(bed->active_pair_contacts(), 500u);
    EXPECT_GT(bed->neighbors().builds(), 2u);
    states.push_back(state(*bed));
  }
  ASSERT_EQ(states[0].size(), states[1].size());
  EXPECT_EQ(std::memcmp(states[0].data(), states[1].data(), states[0].size() * sizeof(double)), 0);
}

TEST(PairBatch, GrowingKeepsTheLanesAlreadyGathered) {
  // A row longer than the batch's room (a large particle among small ones) grows it in the
  // middle of a batch: every field of every lane gathered so far must survive the new layout.
  PairBatch batch;
  PairParams params;
  const auto value = [](std::size_t field, std::size_t lane) {
    return static_cast<double>(1000 * field + lane);
  };
  batch.reserve_more(10);
  const std::size_t first = batch.capacity();
  for (std::size_t l = 0; l < first; ++l) {
    const std::size_t lane = batch.add(params, 7 * l, static_cast<std::uint32_t>(l), 3);
    for (std::size_t f = 0; f < kBatchFieldCount; ++f)
      batch.set(static_cast<ContactBatchField>(f), lane, value(f, l));
  }
  batch.reserve_more(first + 5);
  ASSERT_GE(batch.capacity(), 2 * first + 5);
  ASSERT_EQ(batch.size(), first);
  for (std::size_t l = 0; l < first; ++l) {
    EXPECT_EQ(batch.pair(l), 7 * l);
    EXPECT_EQ(batch.row(l), l);
    EXPECT_EQ(batch.partner(l), 3u);
    for (std::size_t f = 0; f < kBatchFieldCount; ++f)
      ASSERT_EQ(batch.get(static_cast<ContactBatchField>(f), l), value(f, l))
          << "field " << f << ", lane " << l;
  }
}

}  // namespace
}  // namespace clod
