#pragma once
// The creep check of `clod run` (simulation.stop.creep): at every stop check it keeps a
// snapshot of the particles (ids and positions) and measures the median displacement since the
// previous one (analysis/creep.hpp). A run counts as settled only while that displacement,
// divided by the time between the checks, stays below the scene's speed.
#include <cstdint>
#include <vector>

#include "math/vec3.hpp"
#include "solver/simulation.hpp"

namespace clod {

class CreepMonitor {
 public:
  /// Snapshot now; returns the median speed (m/s) since the last snapshot, or -1 at the first.
  double check(const Simulation& sim);
  /// The last value check() returned.
  double last_speed() const { return last_speed_; }

 private:
  std::vector<std::int64_t> ids_;
  std::vector<Vec3> positions_;
  double time_ = 0.0;
  double last_speed_ = -1.0;
};

}  // namespace clod
