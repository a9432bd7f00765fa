// The list is rebuilt late enough to be cheap and early enough to be right: in a hot, dense gas
// of cohesive soil spheres, and in a resting one that a few fast grains cross, at every step
// every pair within the contact law's range is in the neighbour list (checked by brute force),
// with each particle's share of the adaptive skin and the two-largest-excesses criterion; the
// adaptive skin is at its floor at rest and grows with the speed.
// Likewise every triangle of a moving tool within range of a particle is among its candidates,
// when only the tool's candidates are searched again.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "geometry/closest_point.hpp"
#include "geometry/shapes.hpp"
#include "support/two_body.hpp"

namespace clod {
namespace {

Interaction sticky() {
  Interaction in;
  in.restitution = 0.5;
  in.static_friction = 0.5;
  in.surface_energy = 0.14;
  return in;
}

/// Soil and steel, every pair dry (no cohesion).
MaterialTable dry_soil_and_steel() {
  MaterialTable table({test::soil(), test::steel()});
  Interaction dry;
  dry.restitution = 0.5;
  dry.static_friction = 0.5;
  for (int a = 0; a < 2; ++a)
    for (int b = a; b < 2; ++b) table.set_interaction(a, b, dry);
  return table;
}

std::unique_ptr<Simulation> gas(double speed, std::uint64_t seed) {
  Domain box;
  box.bounded = true;
  box.min = {0, 0, 0};
  box.max = {0.02, 0.02, 0.02};
  box.periodic = {true, true, true};
  auto sim = test::make_simulation({test::soil()}, sticky(), {}, 2e-5, {}, box);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // 400 spheres of 0.8-1.2 mm on a jittered lattice (no initial overlaps), random velocities.
  int placed = 0;
  for (int i = 0; i < 8 && placed < 400; ++i)
    for (int j = 0; j < 8 && placed < 400; ++j)
      for (int k = 0; k < 8 && placed < 400; ++k, ++placed) {
        const Vec3 x{(i + 0.5) * 2.5e-3 + 1e-4 * u(rng), (j + 0.5) * 2.5e-3 + 1e-4 * u(rng),
                     (k + 0.5) * 2.5e-3 + 1e-4 * u(rng)};
        const Vec3 v{speed * (2 * u(rng) - 1), speed * (2 * u(rng) - 1), speed * (2 * u(rng) - 1)};
        sim->add_particle(test::sphere(x, 0.8e-3 + 0.4e-3 * u(rng), v));
      }
  return sim;
}

/// Every (row, partner) pair of the list.
std::set<std::pair<std::uint32_t, std::uint32_t>> listed_pairs(const NeighborList& list,
                                                               std::size_t rows) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k)
      listed.insert({static_cast<std::uint32_t>(i), list.partner(k)});
  return listed;
}

TEST(RebuildCriterion, EveryPairInRangeIsListedAtEveryStep) {
  auto sim = gas(2.0, 5);
  const double gap = sim->materials().max_cohesive_gap(1.2e-3);
  std::size_t checked = 0;
  for (int s = 0; s < 600; ++s) {
    sim->step();
    const Particles& p = sim->particles();
    const NeighborList& list = sim->neighbors();
    const std::set<std::pair<std::uint32_t, std::uint32_t>> listed = listed_pairs(list, p.size());
    for (std::uint32_t i = 0; i < p.size(); ++i)
      for (std::uint32_t j = i + 1; j < p.size(); ++j) {
        const double reach = p.radius[i] + p.radius[j] + gap;
        if (norm2(sim->domain().minimum_image(p.position[i] - p.position[j])) < reach * reach) {
          ASSERT_TRUE(listed.count({i, j})) << "pair " << i << "-" << j << " at step " << s;
          ++checked;
        }
      }
  }
  EXPECT_GT(checked, 10000u) << "the gas should collide often";
  // 2 m/s at 20 us per step: the lists must be rebuilt, but far less often than every step.
  EXPECT_GT(sim->neighbors().builds(), 20u);
  EXPECT_LT(sim->neighbors().builds(), 300u);
}

TEST(RebuildCriterion, AFewFastGrainsLengthenOnlyTheirOwnListsAndMissNoPair) {
  // A resting lattice of 400 cohesive spheres, 16 of them shot through it at 3 m/s: each
  // particle's share of the skin follows its own speed, so the resting ones keep short lists
  // while the fast ones, and those they set moving, reach far. At every step every pair in the
  // law's range is listed (brute force), and right after each rebuild the list is much shorter
  // than one skin for all (the fastest particle's) would have made it.
  auto sim = gas(0.0, 9);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < 400; i += 25) {
    const Vec3 v{u(rng), u(rng), u(rng)};
    sim->particles().velocity[i] = v * (3.0 / norm(v));
  }
  const double gap = sim->materials().max_cohesive_gap(1.2e-3);
  std::size_t checked = 0, rebuilds_seen = 0;
  double shortest_ratio = INFINITY;
  for (int s = 0; s < 600; ++s) {
    const std::size_t builds = sim->neighbors().builds();
    sim->step();
    const Particles& p = sim->particles();
    const NeighborList& list = sim->neighbors();
    const std::set<std::pair<std::uint32_t, std::uint32_t>> listed = listed_pairs(list, p.size());
    std::size_t one_skin = 0;
    const bool rebuilt = list.builds() != builds;
    for (std::uint32_t i = 0; i < p.size(); ++i)
      for (std::uint32_t j = i + 1; j < p.size(); ++j) {
        const double touch = p.radius[i] + p.radius[j];
        const double d2 = norm2(sim->domain().minimum_image(p.position[i] - p.position[j]));
        const double wide = touch + sim->skin() + gap;
        one_skin += rebuilt && d2 < wide * wide ? 1 : 0;
        if (d2 < (touch + gap) * (touch + gap)) {
          ASSERT_TRUE(listed.count({i, j})) << "pair " << i << "-" << j << " at step " << s;
          ++checked;
        }
      }
    if (rebuilt) {
      ++rebuilds_seen;
      // The list is built from the positions after this step's drift, as the count above.
      shortest_ratio = std::min(
          shortest_ratio, static_cast<double>(list.pair_count()) / static_cast<double>(one_skin));
    }
  }
  EXPECT_GT(checked, 2000u) << "the fast grains should collide often";
  EXPECT_GT(rebuilds_seen, 5u);
  // One skin for all lists every lattice neighbour (2.5 mm apart, within 2 mm + 0.8 mm): about
  // three per particle. Resting particles' shares (0.08 mm each) list only the closest few.
  EXPECT_LT(shortest_ratio, 0.5);
}

TEST(RebuildCriterion, AParticleSetMovingFromRestHasItsPartnerListedBeforeItArrives) {
  // Spheres A and B of 1 mm rest 0.3 mm apart; a third, F, flies at 3 m/s far from both. The
  // list is built with F's share of the skin at 0.48 mm (8 steps of 20 us at 3 m/s) and A's
  // and B's at the floor (0.1 mm each), so A-B is not listed. Then A is set moving towards B at
  // 2 m/s, 40 um a step: A's and B's shares together are used up after 5 steps, and the rebuild
  // after the 6th lists A-B, 0.06 mm before they touch. A criterion that counted A's share as
  // the fastest particle's would wait until A and F together had moved the whole skin (after
  // the 10th step), by when A and B overlap unlisted.
  MaterialTable table = dry_soil_and_steel();
  SimulationSettings settings;
  settings.time_step = 2e-5;
  Simulation sim(std::move(table), Domain{}, {}, settings);
  const double r = 1e-3;
  sim.add_particle(test::sphere({0, 0, 0}, r, {}));               // A
  sim.add_particle(test::sphere({2 * r + 0.3e-3, 0, 0}, r, {}));  // B
  sim.add_particle(test::sphere({0, 0.05, 0}, r, {0, 3.0, 0}));   // F
  sim.initialize();
  ASSERT_NEAR(sim.skin(), 0.96e-3, 1e-12);
  ASSERT_EQ(sim.neighbors().pair_count(), 0u);
  sim.particles().velocity[0] = {2.0, 0, 0};
  bool touched = false;
  for (int s = 0; s < 12; ++s) {
    sim.step();
    const Particles& p = sim.particles();
    // A and B may have been reordered by a sort: find them by id.
    std::size_t a = 0, b = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.id[i] == 0) a = i;
      if (p.id[i] == 1) b = i;
    }
    const NeighborList& list = sim.neighbors();
    const std::size_t lo = std::min(a, b), hi = std::max(a, b);
    bool listed = false;
    for (std::size_t k = list.row_begin(lo); k < list.row_end(lo); ++k)
      listed = listed || list.partner(k) == hi;
    if (norm(p.position[a] - p.position[b]) < 2 * r) {
      touched = true;
      ASSERT_TRUE(listed) << "A and B touch unlisted at step " << s;
    }
  }
  EXPECT_TRUE(touched);
}

TEST(RebuildCriterion, EveryTriangleOfAMovingToolInRangeIsACandidateAtEveryStep) {
  // A slow gas (0.1 m/s at most per axis) that a tessellated plate, rising at 1 m/s from 4 mm
  // below, reaches after about 200 steps and then sweeps up: the tool moves far more than the
  // particles, so most searches are of the tool's candidates alone, while the particles' own
  // displacement since the list was built counts too. Soil and steel are cohesive here, so the
  // range reaches beyond contact.
  Domain box;
  box.bounded = true;
  box.min = {-0.005, -0.005, -0.005};
  box.max = {0.025, 0.025, 0.025};
  auto sim = test::make_simulation({test::soil(), test::steel()}, sticky(), {}, 2e-5, {}, box);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 5; ++k) {
        const Vec3 x{(i + 0.5) * 3e-3 + 1e-4 * u(rng), (j + 0.5) * 3e-3 + 1e-4 * u(rng),
                     (k + 0.5) * 3e-3 + 1e-4 * u(rng)};
        const Vec3 v{0.1 * (2 * u(rng) - 1), 0.1 * (2 * u(rng) - 1), 0.1 * (2 * u(rng) - 1)};
        sim->add_particle(test::sphere(x, 0.8e-3 + 0.4e-3 * u(rng), v));
      }
  MeshBody plate;
  plate.name = "plate";
  plate.local = make_plate({0.024, 0.024, 0.002, 12, 12});
  translate(plate.local, {0.009, 0.009, -0.0035});
  plate.material = 1;
  plate.motion.kind = PrescribedMotion::Kind::kTranslation;
  plate.motion.velocity = {0, 0, 1.0};
  sim->add_mesh(plate);
  const double gap = sim->materials().max_cohesive_gap(1.2e-3);
  ASSERT_GT(gap, 0.0);
  std::size_t checked = 0;
  for (int s = 0; s < 400; ++s) {
    sim->step();
    const Particles& p = sim->particles();
    const MeshBody& tool = sim->meshes()[0];
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double reach = p.radius[i] + gap;
      for (std::uint32_t t = 0; t < tool.local.triangles.size(); ++t) {
        const TriangleIndices& tri = tool.local.triangles[t];
        const ClosestPoint cp = closest_point_on_triangle(p.position[i], tool.world[tri[0]],
                                                          tool.world[tri[1]], tool.world[tri[2]]);
        if (norm2(p.position[i] - cp.point) >= reach * reach) continue;
        ASSERT_TRUE(sim->mesh_contacts().is_candidate(i, 0, t))
            << "particle " << i << ", triangle " << t << " at step " << s;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 2000u) << "the plate should sweep up many particles";
  EXPECT_GT(sim->tool_rebuilds(), 20u) << "the tool's candidates alone were searched again";
}

TEST(RebuildCriterion, AToolOnlySearchStaysCompleteWhenTheParticleTurnsBack) {
  // One sphere 0.33 mm above a plate's reach, a fixed 0.4 mm skin. The sphere flies up at 1 m/s
  // and the plate rises after it at 0.5 m/s; after 14 steps (0.42 mm of displacement together)
  // the plate's candidates alone are searched again (one sphere: its list never needs a
  // rebuild), and the plate, 0.47 mm away by then, is no longer among them. Then the sphere
  // turns back, through the list's reference position, and touches the plate 16 steps later.
  // Measured from the list's reference, the sphere's displacement first shrinks, and that
  // criterion would search again only after 22.7 steps, too late. The candidates keep their own
  // reference positions, where they were searched, so it fires after 14, 0.05 mm from contact.
  const double r = 1e-3, v_sphere = 1.0, v_plate = 0.5, dt = 2e-5;
  MaterialTable table = dry_soil_and_steel();
  SimulationSettings settings;
  settings.time_step = dt;
  settings.skin = 0.4e-3;
  Simulation sim(std::move(table), Domain{}, {}, settings);
  sim.add_particle(test::sphere({0, 0, r + 0.33e-3}, r, {0, 0, v_sphere}));
  MeshBody plate;
  plate.name = "plate";
  plate.local = make_plate({0.02, 0.02, 0.002, 4, 4});  // top face z = 0
  plate.material = 1;
  plate.motion.kind = PrescribedMotion::Kind::kTranslation;
  plate.motion.velocity = {0, 0, v_plate};
  sim.add_mesh(plate);
  int turned_at = -1, checked = 0;
  for (int s = 0; s < 60; ++s) {
    sim.step();
    if (turned_at < 0 && sim.tool_rebuilds() == 1) {
      turned_at = s;
      sim.particles().velocity[0] = {0, 0, -v_sphere};
    }
    const Vec3 x = sim.particles().position[0];
    const MeshBody& tool = sim.meshes()[0];
    for (std::uint32_t t = 0; t < tool.local.triangles.size(); ++t) {
      const TriangleIndices& tri = tool.local.triangles[t];
      const ClosestPoint cp =
          closest_point_on_triangle(x, tool.world[tri[0]], tool.world[tri[1]], tool.world[tri[2]]);
      if (norm2(x - cp.point) >= r * r) continue;
      ASSERT_TRUE(sim.mesh_contacts().is_candidate(0, 0, t)) << "triangle " << t << " step " << s;
      ++checked;
    }
    if (checked > 0) break;  // the first contact is the one that matters
  }
  EXPECT_EQ(turned_at, 13) << "the first tool-only search comes after 14 steps";
  EXPECT_GT(checked, 0) << "the sphere reaches the plate";
  EXPECT_EQ(sim.neighbors().builds(), 1u) << "one sphere: its list is never rebuilt";
}

TEST(RebuildCriterion, TheCandidatesOfAStaticSlantedMeshAreExactlyTheTrianglesWithinReach) {
  // A funnel of four long bands: each triangle's box covers much of the cone's inside, where the
  // triangle grid keeps a triangle only in the cells it can reach. Spheres fill the funnel's box
  // on a lattice, inside, outside and across the wall (they only need to be listed, not to
  // move). With a short and a long fixed skin (the grid's cell follows the skin), each sphere's
  // candidates must be exactly the triangles within r + skin of it.
  MaterialTable table = dry_soil_and_steel();
  const double r = 0.6e-3;
  for (const double skin : {0.3e-3, 1.1e-3}) {
    SimulationSettings settings;
    settings.time_step = 1e-6;
    settings.skin = skin;
    Simulation sim(MaterialTable(table), Domain{}, {}, settings);
    for (int i = 0; i < 24; ++i)
      for (int j = 0; j < 24; ++j)
        for (int k = 0; k < 12; ++k) {
          sim.add_particle(test::sphere(
              {-0.0155 + i * 1.35e-3, -0.0155 + j * 1.35e-3, -0.001 + k * 1.9e-3}, r, {}));
        }
    MeshBody funnel;
    funnel.name = "funnel";
    funnel.local = make_funnel({0.030, 0.008, 0.020, 16, 4});
    funnel.material = 1;
    sim.add_mesh(funnel);
    sim.initialize();
    const Particles& p = sim.particles();
    const MeshBody& tool = sim.meshes()[0];
    std::size_t candidates = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::uint32_t t = 0; t < tool.local.triangles.size(); ++t) {
        const TriangleIndices& tri = tool.local.triangles[t];
        const ClosestPoint cp = closest_point_on_triangle(p.position[i], tool.world[tri[0]],
                                                          tool.world[tri[1]], tool.world[tri[2]]);
        const bool within = norm2(p.position[i] - cp.point) < (r + skin) * (r + skin);
        ASSERT_EQ(sim.mesh_contacts().is_candidate(i, 0, t), within)
            << "particle " << i << ", triangle " << t << ", skin " << skin;
        candidates += within ? 1 : 0;
      }
    }
    EXPECT_GT(candidates, 1000u) << "many spheres lie near the wall";
  }
}

TEST(RebuildCriterion, AdaptiveSkinIsAtItsFloorAtRestAndGrowsWithSpeed) {
  auto still = gas(0.0, 1);
  still->step();
  EXPECT_NEAR(still->skin() / 0.8e-3, Simulation::kSkinFloor, 0.05);
  auto fast = gas(1.0, 1);
  fast->step();
  // sqrt(3) m/s at most, 8 steps of 20 us, two particles: about 0.5 mm, below the ceiling.
  EXPECT_GT(fast->skin(), 2.5 * Simulation::kSkinFloor * 0.8e-3);
  EXPECT_LE(fast->skin(), Simulation::kSkinCeiling * 1.2e-3);
}

}  // namespace
}  // namespace clod
