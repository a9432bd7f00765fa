#pragma once
// Small scenarios built directly on the engine (no scene files): two spheres, a sphere and a
// wall, with one material pair. Used by the validation tests.
#include <cmath>
#include <memory>
#include <vector>

#include "contact/material_table.hpp"
#include "solver/simulation.hpp"

namespace clod::test {

inline Material soil() {
  return {"soil", 2600.0, 1.0e6, 0.36};
}
inline Material glass() {
  return {"glass", 2500.0, 2.6e10, 0.25};
}
inline Material steel() {
  return {"steel", 7800.0, 7.0e10, 0.30};
}

/// A simulation with materials[0] for particles and (optionally) materials[1] for walls,
/// the same interaction for every pair.
inline std::unique_ptr<Simulation> make_simulation(std::vector<Material> materials,
                                                   const Interaction& interaction,
                                                   std::vector<PlaneWall> walls, double dt,
                                                   Vec3 gravity = {}, Domain domain = {},
                                                   bool batched_pair_law = true) {
  MaterialTable table(materials);
  for (int a = 0; a < table.size(); ++a)
    for (int b = a; b < table.size(); ++b) table.set_interaction(a, b, interaction);
  SimulationSettings settings;
  settings.time_step = dt;
  settings.gravity = gravity;
  settings.batched_pair_law = batched_pair_law;
  return std::make_unique<Simulation>(std::move(table), domain, std::move(walls), settings);
}

inline ParticleSpec sphere(Vec3 x, double r, Vec3 v = {}, Vec3 w = {}, int material = 0) {
  return {x, v, w, r, material, 0};
}

inline double sphere_mass(double density, double r) {
  return density * 4.0 / 3.0 * M_PI * r * r * r;
}

}  // namespace clod::test
