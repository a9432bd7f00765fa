#pragma once
// The mechanism of a scene during `clod run`: builds the MuJoCo model and the coupling from
// the scene's mechanism: section, steps it with the DEM, and writes DIR/mechanism.csv (joint
// positions and rates, and the mean DEM wrench on each bound body, at every exchange). A
// restart continues from the checkpoint's mechanism state, and its mechanism.csv continues the
// interrupted run's: its rows follow the checkpoint's, as particles.csv's frames do.
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "io/scene_spec.hpp"
#include "mbd/coupling.hpp"

namespace clod {

/// Refuses a restart where the scene and the checkpoint disagree on having a mechanism (no
/// --allow-scene-change can make up a MuJoCo state, or use one without its mechanism); throws
/// SceneError naming the checkpoint.
void check_mechanism_restart(bool scene_has_mechanism, bool checkpoint_has_mechanism,
                             const std::string& checkpoint);

class MechanismRun {
 public:
  /// Throws SceneError (naming the scene's mechanism: entry) for a model that does not load or
  /// names that do not exist in it.
  /// `restart` is the checkpoint's mechanism state (the simulation is already restored), or
  /// null for a fresh run. Nothing is written until open_output().
  MechanismRun(const MechanismSpec& spec, const Vec3& gravity, Simulation& simulation,
               const MechanismState* restart = nullptr);
  /// Creates DIR/mechanism.csv; a fresh run writes its first row (t = 0) there.
  void open_output(const std::string& out_dir);
  /// After every DEM step.
  void after_step();
  const MechanismCoupling& coupling() const { return *coupling_; }
  /// For the run's checkpoints.
  MechanismState save() const { return coupling_->save(); }

 private:
  void write_row();
  bool restarted_ = false;
  std::unique_ptr<MechanismCoupling> coupling_;
  std::vector<int> joints_, bodies_;
  std::vector<std::string> body_labels_;
  std::ofstream csv_;
};

}  // namespace clod
