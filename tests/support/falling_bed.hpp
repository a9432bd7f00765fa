#pragma once
// A cohesive, frictional, rolling granular bed falling onto a floor in a laterally periodic box:
// contact history matters in it. Used where a test needs a real many-body state (determinism
// across threads, checkpoints).
#include <memory>

#include "particles/box_fill.hpp"
#include "support/two_body.hpp"

namespace clod::test {

/// `count` spheres of radius 0.8-1.2 mm placed at random (seed `seed`) in a `width` x `width`
/// x `depth` box above a soil floor, falling at `velocity`; `batched_pair_law` as in
/// SimulationSettings.
inline std::unique_ptr<Simulation> falling_bed(std::size_t count, double width, double depth,
                                               std::uint64_t seed, Vec3 velocity,
                                               bool batched_pair_law = true) {
  Interaction in;
  in.restitution = 0.4;
  in.static_friction = 0.5;
  in.rolling_friction = 0.2;
  in.surface_energy = 0.14;
  Domain d;
  d.bounded = true;
  d.min = {0, 0, -0.01};
  d.max = {width, width, 0.2};
  d.periodic = {true, true, false};
  std::vector<PlaneWall> walls{{{0, 0, 0}, {0, 0, 1}, 0, 0, {}}};
  auto sim = make_simulation({soil()}, in, walls, 2e-5, {0, 0, -9.81}, d, batched_pair_law);
  BoxFillRequest fill;
  fill.min = {0, 0, 0};
  fill.max = {width, width, depth};
  fill.count = count;
  fill.size = SizeDistribution::uniform(0.8e-3, 1.2e-3);
  fill.seed = seed;
  const BoxFillResult placed = fill_box(fill, {}, {});
  for (std::size_t k = 0; k < placed.centres.size(); ++k) {
    sim->add_particle(sphere(placed.centres[k], placed.radii[k], velocity));
  }
  return sim;
}

}  // namespace clod::test
