#pragma once
// Wall-clock time spent per phase of the step, reported in run.json.
#include <chrono>

namespace clod {

struct PhaseTimers {
  double neighbor = 0.0;     ///< rebuild checks, sorting, list builds (s)
  double pair_forces = 0.0;  ///< particle-particle contact law (s)
  double reduce = 0.0;       ///< per-particle sums, wall contacts and the closing half kick (s)
  double integrate = 0.0;    ///< opening half kick, drift and the displacement check (s)
  double output = 0.0;       ///< writers (s)
  double insert = 0.0;       ///< factories placing new particles (s)
};

/// Adds the lifetime of the scope to one PhaseTimers field.
class ScopedPhase {
 public:
  explicit ScopedPhase(double& slot) : slot_(slot), start_(std::chrono::steady_clock::now()) {}
  ~ScopedPhase() {
    slot_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  double& slot_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace clod
