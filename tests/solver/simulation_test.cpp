// Simulation bookkeeping: periodic images, lost particles, NaN detection, late insertion,
// free fall under gravity (velocity Verlet is exact for constant acceleration), and the walls
// each particle checks between rebuilds.
#include "solver/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "support/two_body.hpp"

namespace clod {
namespace {

Interaction frictionless(double e) {
  Interaction in;
  in.restitution = e;
  in.static_friction = 0.0;
  return in;
}

Domain periodic_x(double length) {
  Domain d;
  d.bounded = true;
  d.min = {0, -0.05, -0.05};
  d.max = {length, 0.05, 0.05};
  d.periodic = {true, false, false};
  return d;
}

/// Relative velocity after a head-on collision of two spheres placed around x = centre.
double rebound(double centre, double length) {
  auto sim =
      test::make_simulation({test::glass()}, frictionless(0.5), {}, 2e-8, {}, periodic_x(length));
  const double r = 5e-3;
  Vec3 a{centre - r - 5e-7, 0, 0}, b{centre + r + 5e-7, 0, 0};
  sim->domain().wrap(a);
  sim->domain().wrap(b);
  sim->add_particle(test::sphere(a, r, {0.5, 0, 0}));
  sim->add_particle(test::sphere(b, r, {-0.5, 0, 0}));
  for (int s = 0; s < 3000; ++s) sim->step();
  const Particles& p = sim->particles();
  const std::size_t first = p.id[0] == 0 ? 0 : 1;
  return p.velocity[1 - first].x - p.velocity[first].x;
}

TEST(Simulation, CollisionAcrossThePeriodicBoundaryEqualsOneInside) {
  const double inside = rebound(0.05, 0.1);
  const double across = rebound(0.0, 0.1);  // the pair straddles x = 0 = x = L
  EXPECT_NEAR(inside, 0.5, 0.01);
  EXPECT_NEAR(across, inside, 1e-5);  // round-off of positions near L vs L/2
}

TEST(Simulation, ParticlesLeavingTheDomainAreCountedAndRemoved) {
  Domain d;
  d.bounded = true;
  d.min = {-0.01, -0.01, -0.01};
  d.max = {0.01, 0.01, 0.01};
  auto sim = test::make_simulation({test::glass()}, frictionless(0.5), {}, 1e-6, {}, d);
  sim->add_particle(test::sphere({0, 0, 0}, 1e-3, {10.0, 0, 0}));
  sim->add_particle(test::sphere({0, 0.005, 0}, 1e-3));
  for (int s = 0; s < 2000; ++s) sim->step();
  EXPECT_EQ(sim->lost_particles(), 1u);
  EXPECT_EQ(sim->particles().size(), 1u);
  EXPECT_EQ(sim->particles().id[0], 1);
}

TEST(Simulation, NanInTheStateStopsTheRunWithAClearMessage) {
  auto sim = test::make_simulation({test::glass()}, frictionless(0.5), {}, 1e-6);
  sim->add_particle(test::sphere({0, 0, 0}, 1e-3));
  sim->step();
  sim->particles().velocity[0].x = std::numeric_limits<double>::quiet_NaN();
  try {
    sim->step();
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("time_step"), std::string::npos);
  }
}

TEST(Simulation, ParticleAddedDuringTheRunJoinsTheContactSearch) {
  std::vector<PlaneWall> walls{{{0, 0, 0}, {0, 0, 1}, 0, 0, {}}};
  auto sim = test::make_simulation({test::glass()}, frictionless(0.1), walls, 1e-6, {0, 0, -9.81});
  sim->add_particle(test::sphere({0, 0, 1e-3}, 1e-3));
  for (int s = 0; s < 1000; ++s) sim->step();
  sim->add_particle(test::sphere({0, 0, 3.2e-3}, 1e-3));  // drops onto the first
  for (int s = 0; s < 200000; ++s) sim->step();
  EXPECT_EQ(sim->active_pair_contacts(), 1u);
  const Particles& p = sim->particles();
  const double top = std::max(p.position[0].z, p.position[1].z);
  EXPECT_LT(top, 3.0e-3) << "rests on the first sphere, not inside it or above";
  EXPECT_GT(top, 2.99e-3);
}

/// One sphere of radius 1 mm, `gap` above a floor, moving at `vz`, with a fixed skin.
std::unique_ptr<Simulation> sphere_over_floor(const Interaction& in, double gap, double vz,
                                              double skin) {
  MaterialTable table({test::glass()});
  table.set_interaction(0, 0, in);
  SimulationSettings settings;
  settings.time_step = 1e-7;
  settings.skin = skin;
  std::vector<PlaneWall> floor{{{0, 0, 0}, {0, 0, 1}, 0, 0, {}}};
  auto sim = std::make_unique<Simulation>(std::move(table), Domain{}, std::move(floor), settings);
  sim->add_particle(test::sphere({0, 0, 1e-3 + gap}, 1e-3, {0, 0, vz}));
  return sim;
}

TEST(Simulation, AWallFartherThanTheContactRangeButWithinTheSkinIsStillFound) {
  // The list is built once with the sphere 3 mm above the floor and a 4 mm skin, so it is not
  // rebuilt before the sphere lands: the floor must be among its walls from the start.
  auto lasting = sphere_over_floor(frictionless(0.5), 3e-3, -2.0, 4e-3);
  auto fresh = sphere_over_floor(frictionless(0.5), 3e-3, -2.0, 5e-5);  // rebuilt every ~250 steps
  for (int s = 0; s < 25000; ++s) {
    lasting->step();
    fresh->step();
  }
  EXPECT_EQ(lasting->neighbors().builds(), 1u);
  EXPECT_GT(fresh->neighbors().builds(), 50u);
  EXPECT_NEAR(lasting->particles().velocity[0].z, 1.0, 0.02) << "bounced with e = 0.5";
  // Which walls a particle checks changes nothing in what it feels.
  EXPECT_EQ(lasting->particles().velocity[0].z, fresh->particles().velocity[0].z);
  EXPECT_EQ(lasting->particles().position[0].z, fresh->particles().position[0].z);
}

TEST(Simulation, ASphereInAWallsCohesiveGapIsPulledInWhateverTheSkin) {
  // Classic JKR attracts from beyond touching: a sphere at rest halfway into the floor's
  // cohesive gap, with a skin far smaller than that gap, must still feel the floor.
  Interaction in = frictionless(0.5);
  in.surface_energy = 0.5;
  MaterialTable table({test::glass()});
  table.set_interaction(0, 0, in);
  const double gap = 0.5 * table.max_cohesive_gap(1e-3);
  ASSERT_GT(gap, 1e-9);
  auto sim = sphere_over_floor(in, gap, 0.0, 1e-3 * gap);
  sim->step();
  EXPECT_LT(sim->particles().force[0].z, 0.0) << "attracted to the floor";
  EXPECT_EQ(sim->active_wall_contacts(), 1u);
}

/// Whether every listed pair farther apart than `beyond` (out of contact, and out of a cohesive
/// range) has an empty history.
bool separated_pairs_have_no_history(const Simulation& sim, double beyond = 0.0) {
  const Particles& p = sim.particles();
  const NeighborList& list = sim.neighbors();
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k) {
      const std::uint32_t j = list.partner(k);
      const double gap = norm(p.position[i] - p.position[j]) - p.radius[i] - p.radius[j];
      if (gap > beyond && !list.history().empty_at(k)) return false;
    }
  }
  return true;
}

TEST(Simulation, APairThatSeparatesLeavesNoHistoryBehindWhetherOrNotTheListWasRebuilt) {
  // An oblique frictional collision stores a tangential spring. At every step after the spheres
  // part, the still listed pair's history must be empty: with a list never rebuilt, and with
  // one rebuilt at about every step, whose pairs enter the new list with their history carried
  // over (a skin about the gap the spheres open in one step keeps them listed then). Without
  // cohesion the pair runs the scalar law; with classic JKR, the batched law, which files its
  // results into the history apart from the scalar law, and the spheres part beyond the neck's
  // range (about 10 nm here; 1 um is taken as out of it).
  for (const auto& [surface_energy, skin] :
       {std::pair{0.0, 5e-3}, std::pair{0.0, 5e-8}, std::pair{0.05, 5e-3}, std::pair{0.05, 5e-8}}) {
    SCOPED_TRACE("surface energy " + std::to_string(surface_energy));
    Interaction in = frictionless(0.5);
    in.static_friction = 0.5;
    in.surface_energy = surface_energy;
    MaterialTable table({test::glass()});
    table.set_interaction(0, 0, in);
    SimulationSettings settings;
    settings.time_step = 1e-7;
    settings.skin = skin;
    Simulation sim(std::move(table), Domain{}, {}, settings);
    sim.add_particle(test::sphere({0, 0, 0}, 1e-3, {0.5, 0.2, 0}));
    sim.add_particle(test::sphere({2.05e-3, 1e-3, 0}, 1e-3, {-0.5, -0.2, 0}));
    bool touched = false, clean = true;
    for (int s = 0; s < 20000; ++s) {
      sim.step();
      touched = touched || sim.active_pair_contacts() == 1;
      clean = clean && separated_pairs_have_no_history(sim, surface_energy > 0.0 ? 1e-6 : 0.0);
    }
    EXPECT_TRUE(touched) << "skin " << skin;
    EXPECT_TRUE(clean) << "skin " << skin;
    EXPECT_EQ(sim.active_pair_contacts(), 0u) << "skin " << skin;
    if (skin > 1e-3) {
      EXPECT_EQ(sim.neighbors().builds(), 1u);
    } else {
      EXPECT_GT(sim.neighbors().builds(), 10000u);
    }
  }
}

TEST(Simulation, EachPairTakesTheInteractionOfItsOwnTwoMaterials) {
  // Three pairs at rest, far apart, each overlapping by delta: soil-soil, soil-glass and
  // glass-glass. Each presses with Hertz's 4/3 E* sqrt(R*) delta^1.5 of its own two materials
  // (E* from 2 to 5,000 times soil's), whichever of its particles heads the pair's row: a pair
  // loop that took one material for all, or the row's for both, would give another E*.
  const Material soil = test::soil(), glass = test::glass();
  // Elastic (e = 1): no damping of the tiny speeds that the first half kick gives.
  auto sim = test::make_simulation({soil, glass}, frictionless(1.0), {}, 1e-9);
  const double r = 1e-3, delta = 1e-6;
  const int kinds[3][2] = {{0, 0}, {0, 1}, {1, 1}};
  for (int pair = 0; pair < 3; ++pair) {
    const double x = 0.01 * pair;
    sim->add_particle(test::sphere({x, 0, 0}, r, {}, {}, kinds[pair][0]));
    sim->add_particle(test::sphere({x + 2 * r - delta, 0, 0}, r, {}, {}, kinds[pair][1]));
  }
  sim->step();
  const Particles& p = sim->particles();
  ASSERT_EQ(p.size(), 6u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto id = static_cast<int>(p.id[i]);
    const int pair = id / 2;
    const Material& a = kinds[pair][0] == 0 ? soil : glass;
    const Material& b = kinds[pair][1] == 0 ? soil : glass;
    const double expected =
        4.0 / 3.0 * effective_youngs_modulus(a, b) * std::sqrt(0.5 * r) * std::pow(delta, 1.5);
    EXPECT_NEAR(norm(p.force[i]), expected, 1e-6 * expected) << "particle " << id;
    EXPECT_NEAR(p.force[i].x, id % 2 == 0 ? -expected : expected, 1e-6 * expected);
  }
}

TEST(Simulation, FreeFallIsExact) {
  auto sim = test::make_simulation({test::glass()}, frictionless(0.5), {}, 1e-4, {0, 0, -9.81});
  sim->add_particle(test::sphere({0, 0, 0}, 1e-3, {1.0, 0, 2.0}));
  for (int s = 0; s < 1000; ++s) sim->step();
  const double t = sim->time();
  EXPECT_NEAR(sim->particles().position[0].z, 2.0 * t - 0.5 * 9.81 * t * t, 1e-10);
  EXPECT_NEAR(sim->particles().position[0].x, t, 1e-12);
  EXPECT_NEAR(sim->particles().velocity[0].z, 2.0 - 9.81 * t, 1e-10);
}

}  // namespace
}  // namespace clod
