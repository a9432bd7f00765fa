#pragma once
// Turns a validated SceneSpec into a ready Simulation: material indices, pair table, walls,
// particles (explicit, from CSV, generated in boxes) and the time step.
#include <memory>
#include <string>
#include <vector>

#include "io/scene_spec.hpp"
#include "solver/simulation.hpp"

namespace clod {

struct BuiltScene {
  std::unique_ptr<Simulation> simulation;
  std::vector<std::string> material_names;
  std::vector<std::string> wall_names;  ///< one per scene wall entry (group)
  std::vector<std::string> mesh_names;  ///< one per scene mesh entry
  double rayleigh_time = 0.0;           ///< s, smallest over the particles
  double time_step = 0.0;               ///< s, as used
  double end_time = 0.0;                ///< s
};

/// Throws SceneError (naming the scene file, line and key) for anything inconsistent.
BuiltScene build_scene(const SceneSpec& scene);

}  // namespace clod
