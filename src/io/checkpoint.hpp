#pragma once
// Checkpoints: the whole evolving state of a simulation in one binary file, written atomically.
// Restarting from one continues the run bit for bit. A checkpoint records the Clod version and
// the file-format version; a checkpoint from another version is refused.
#include <optional>
#include <string>

#include "mbd/mechanism_state.hpp"
#include "solver/simulation.hpp"

namespace clod {

// 3: payload checksum at the end; 4: the particles' dry rolling resistance; 5: an optional
// mechanism block (MuJoCo's state and the coupling's), so that a mechanism run can restart,
// and mesh contact slots field by field (no padding bytes: equal states, equal files); 6: the
// mesh candidates' own reference positions and skin; 7: each particle's share of the skin
// (its listed radius), which the rebuild criterion reads.
inline constexpr std::uint32_t kCheckpointFormat = 7;

/// Writes `state` (and the scene digest it belongs to) to `path` atomically.
/// `scene_digest` is the digest of the scene as run; `physics_digest` that of the scene without
/// simulation.end_time and output (what a restart may change).
/// `mechanism` is the state of the scene's mechanism run, if it has one.
void write_checkpoint(const std::string& path, const SimulationState& state,
                      const std::string& scene_digest, const std::string& physics_digest,
                      const std::optional<MechanismState>& mechanism = std::nullopt);
/// The same from the live state (Simulation::state_view), byte for byte the same file.
void write_checkpoint(const std::string& path, const SimulationStateView& state,
                      const std::string& scene_digest, const std::string& physics_digest,
                      const std::optional<MechanismState>& mechanism = std::nullopt);

struct LoadedCheckpoint {
  SimulationState state;
  std::string clod_version;
  std::string scene_digest;
  std::string physics_digest;
  std::optional<MechanismState> mechanism;  ///< present when the run had a mechanism
};

/// Reads a checkpoint; throws InputError naming the file and the problem.
LoadedCheckpoint read_checkpoint(const std::string& path);

/// The same from the file's bytes; `path` names them in messages.
LoadedCheckpoint parse_checkpoint(std::string bytes, const std::string& path);

}  // namespace clod
