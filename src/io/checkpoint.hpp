#pragma once
// Checkpoints: the whole evolving state of a simulation in one binary file, written atomically.
// Restarting from one continues the run bit for bit. A checkpoint records the Clod version and
// the file-format version; a checkpoint from another version is refused.
#include <string>

#include "solver/simulation.hpp"

namespace clod {

// 3: payload checksum at the end; 4: the particles' dry rolling resistance.
inline constexpr std::uint32_t kCheckpointFormat = 4;

/// Writes `state` (and the scene digest it belongs to) to `path` atomically.
/// `scene_digest` is the digest of the scene as run; `physics_digest` that of the scene without
/// simulation.end_time and output (what a restart may change).
void write_checkpoint(const std::string& path, const SimulationState& state,
                      const std::string& scene_digest, const std::string& physics_digest);

struct LoadedCheckpoint {
  SimulationState state;
  std::string clod_version;
  std::string scene_digest;
  std::string physics_digest;
};

/// Reads a checkpoint; throws InputError naming the file and the problem.
LoadedCheckpoint read_checkpoint(const std::string& path);

}  // namespace clod
