// The batched law (src/contact/contact_batch.hpp) against the scalar evaluate_contact, lane by
// lane, over contacts of every kind the soil model meets: apart, in the cohesive gap, pressed,
// sticking and sliding, fresh and persisting, spinning and not, with each friction and rolling
// load and with and without gap friction. The pair loop files the batch's results in place of
// the scalar law's, so they must be the same numbers.
#include "contact/contact_batch.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "contact/material_table.hpp"

namespace clod {
namespace {

const Material kSoil{"soil", 2600.0, 2.72e6, 0.36};  // E from G = 1 MPa, nu = 0.36

PairParams soil_pair(FrictionLoad load, FrictionLoad rolling_load, bool stick, bool gap_friction,
                     double mu_r) {
  Interaction in;
  in.restitution = 0.4;
  in.static_friction = 0.5;
  in.rolling_friction = mu_r;
  in.rolling = RollingModel::kConstantTorqueEdem;
  in.cohesion = CohesionModel::kJkr;
  in.surface_energy = 0.14;
  in.friction_load = load;
  in.rolling_load = rolling_load;
  in.rolling_stick = stick;
  in.gap_friction = gap_friction;
  return make_pair_params(kSoil, kSoil, in);
}

struct Lane {
  Vec3 d, dv, wi, wj;
  double ri, rj, mi, mj;
  ContactHistory history;
};

// What the pair loop hands the scalar law for this lane (Simulation::file_pair_batch).
ContactInput scalar_input(const Lane& lane) {
  const double touch = lane.ri + lane.rj;
  const double dist = std::sqrt(norm2(lane.d));
  ContactInput c;
  c.overlap = touch - dist;
  c.normal = lane.d * (1.0 / dist);
  c.r_eff = lane.ri * lane.rj / touch;
  c.m_eff = lane.mi * lane.mj / (lane.mi + lane.mj);
  c.arm_i = lane.ri - 0.5 * c.overlap;
  c.arm_j = lane.rj - 0.5 * c.overlap;
  c.omega_i = lane.wi;
  c.omega_j = lane.wj;
  c.v_rel = lane.dv - cross(c.arm_i * c.omega_i + c.arm_j * c.omega_j, c.normal);
  return c;
}

// Contacts of 0.5 mm soil spheres from 40 % apart (in the gap and beyond) to 2 % pressed, each
// with a history from one scalar step at a nearby overlap, so that most persist.
std::vector<Lane> soil_contacts(const PairParams& p, std::size_t count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double gap = -jkr_critical_overlap(2.5e-4, p.e_star, p.surface_energy);
  std::vector<Lane> lanes;
  for (std::size_t k = 0; k < count; ++k) {
    Lane lane;
    lane.ri = 5e-4 * (1.0 + 0.2 * unit(rng));
    lane.rj = 5e-4 * (1.0 + 0.2 * unit(rng));
    lane.mi = 2600.0 * 4.0 / 3.0 * M_PI * lane.ri * lane.ri * lane.ri;
    lane.mj = 2600.0 * 4.0 / 3.0 * M_PI * lane.rj * lane.rj * lane.rj;
    // One in six beyond the cohesive range, the others from the end of the range to 2 % of the
    // radius.
    const double u = 0.5 * (unit(rng) + 1.0);
    const double overlap = k % 6 == 0 ? -gap * (1.01 + 0.4 * u) : u * (1e-5 + gap) - gap;
    const Vec3 axis = normalized_or_zero(Vec3{unit(rng), unit(rng), unit(rng)});
    lane.d = (lane.ri + lane.rj - overlap) * axis;
    const double speed = k % 3 == 0 ? 0.0 : 0.05 * unit(rng);  // some at rest
    lane.dv = speed * Vec3{unit(rng), unit(rng), unit(rng)};
    lane.wi = k % 5 == 0 ? Vec3{} : 20.0 * Vec3{unit(rng), unit(rng), unit(rng)};
    lane.wj = k % 7 == 0 ? Vec3{} : 20.0 * Vec3{unit(rng), unit(rng), unit(rng)};
    if (k % 4 != 0) {  // a previous step, slightly shallower, leaves a root and a spring
      Lane before = lane;
      before.d = (lane.ri + lane.rj - overlap * (1.0 - 1e-3) + 1e-9) * axis;
      before.dv = lane.dv + Vec3{0.01 * unit(rng), 0.0, 0.0};
      ContactHistory h;
      h.tangential = 2e-5 * Vec3{unit(rng), unit(rng), unit(rng)};  // some beyond the limit
      evaluate_contact(p, scalar_input(before), h, 1e-6);
      lane.history = h;
    }
    lanes.push_back(lane);
  }
  return lanes;
}

void expect_batch_matches_scalar(const PairParams& p, unsigned seed) {
  const std::vector<Lane> lanes = soil_contacts(p, 200, seed);
  const std::size_t capacity = lanes.size() + 3;  // not a multiple of the vector width
  std::vector<double> data(kBatchFieldCount * capacity, 0.0);
  std::vector<std::uint8_t> state(capacity, 99);
  const auto set = [&](ContactBatchField f, std::size_t l, double v) {
    data[f * capacity + l] = v;
  };
  const auto get = [&](ContactBatchField f, std::size_t l) { return data[f * capacity + l]; };
  for (std::size_t l = 0; l < lanes.size(); ++l) {
    const Lane& lane = lanes[l];
    const double in[] = {lane.d.x,
                         lane.d.y,
                         lane.d.z,
                         norm2(lane.d),
                         lane.ri,
                         lane.rj,
                         lane.mi,
                         lane.mj,
                         lane.dv.x,
                         lane.dv.y,
                         lane.dv.z,
                         lane.wi.x,
                         lane.wi.y,
                         lane.wi.z,
                         lane.wj.x,
                         lane.wj.y,
                         lane.wj.z,
                         lane.history.tangential.x,
                         lane.history.tangential.y,
                         lane.history.tangential.z,
                         lane.history.jkr_root};
    for (std::size_t f = 0; f <= kBatchRoot; ++f) set(static_cast<ContactBatchField>(f), l, in[f]);
  }
  const double dt = 1e-6;
  evaluate_contact_batch(p, data.data(), state.data(), capacity, lanes.size(), dt);

  std::size_t acts = 0, idle = 0, scalar = 0, slides = 0;
  for (std::size_t l = 0; l < lanes.size(); ++l) {
    SCOPED_TRACE("lane " + std::to_string(l));
    ContactHistory h = lanes[l].history;
    const ContactOutput out = evaluate_contact(p, scalar_input(lanes[l]), h, dt);
    ASSERT_LE(state[l], kBatchScalar);
    if (state[l] == kBatchIdle) {
      ++idle;
      EXPECT_FALSE(out.active);
      continue;
    }
    ASSERT_TRUE(out.active);
    if (state[l] == kBatchScalar) {
      ++scalar;
      continue;  // left to the scalar law, which the pair loop then calls
    }
    ++acts;
    // Sliding: the spring the scalar law leaves is shorter than the one it started from.
    if (norm(h.tangential) < 0.99 * norm(lanes[l].history.tangential)) ++slides;
    // The same operations in the same order: the same doubles.
    EXPECT_EQ(get(kBatchFx, l), out.force.x);
    EXPECT_EQ(get(kBatchFy, l), out.force.y);
    EXPECT_EQ(get(kBatchFz, l), out.force.z);
    EXPECT_EQ(get(kBatchTix, l), out.torque_i.x);
    EXPECT_EQ(get(kBatchTiy, l), out.torque_i.y);
    EXPECT_EQ(get(kBatchTiz, l), out.torque_i.z);
    EXPECT_EQ(get(kBatchTjx, l), out.torque_j.x);
    EXPECT_EQ(get(kBatchTjy, l), out.torque_j.y);
    EXPECT_EQ(get(kBatchTjz, l), out.torque_j.z);
    EXPECT_EQ(get(kBatchRollingI, l), out.rolling_i);
    EXPECT_EQ(get(kBatchRollingJ, l), out.rolling_j);
    EXPECT_EQ(get(kBatchNewXix, l), h.tangential.x);
    EXPECT_EQ(get(kBatchNewXiy, l), h.tangential.y);
    EXPECT_EQ(get(kBatchNewXiz, l), h.tangential.z);
    EXPECT_EQ(get(kBatchNewRoot, l), h.jkr_root);
  }
  // The sample covers every case, and the batch takes the persisting contacts itself.
  EXPECT_GT(idle, 10u);
  EXPECT_GT(scalar, 10u);
  EXPECT_GT(acts, 80u);
  EXPECT_GT(slides, 0u);
}

TEST(ContactBatch, MatchesTheScalarLawWithEdemLoadsAndExplicitRolling) {
  expect_batch_matches_scalar(
      soil_pair(FrictionLoad::kEdem, FrictionLoad::kEdem, false, true, 0.26), 1);
}

TEST(ContactBatch, MatchesTheScalarLawWithLammpsFrictionAndNetRollingLoadThatSticks) {
  expect_batch_matches_scalar(
      soil_pair(FrictionLoad::kLammps, FrictionLoad::kNet, true, true, 0.26), 2);
}

TEST(ContactBatch, MatchesTheScalarLawWithoutGapFriction) {
  expect_batch_matches_scalar(
      soil_pair(FrictionLoad::kNet, FrictionLoad::kLammps, false, false, 0.26), 3);
}

TEST(ContactBatch, MatchesTheScalarLawWithoutRollingFriction) {
  expect_batch_matches_scalar(soil_pair(FrictionLoad::kEdem, FrictionLoad::kEdem, false, true, 0.0),
                              4);
}

TEST(ContactBatch, LeavesOtherModelsToTheScalarLaw) {
  PairParams p = soil_pair(FrictionLoad::kEdem, FrictionLoad::kEdem, false, true, 0.26);
  EXPECT_TRUE(batch_law_covers(p));
  p.cohesion = CohesionModel::kNone;
  EXPECT_FALSE(batch_law_covers(p));
  p.cohesion = CohesionModel::kJkrHysteretic;
  EXPECT_FALSE(batch_law_covers(p));
  p.cohesion = CohesionModel::kJkr;
  p.rolling = RollingModel::kEpsd;
  EXPECT_FALSE(batch_law_covers(p));
  p.rolling_friction = 0.0;  // EPSD without its torque is what the batch computes
  EXPECT_TRUE(batch_law_covers(p));
}

}  // namespace
}  // namespace clod
