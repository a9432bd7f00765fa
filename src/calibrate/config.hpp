#pragma once
// The calibration file of `clod calibrate` (docs/calibration.md): the base scene, the factors
// (each sets one or more scene entries through --set), the screening design, how significant
// factors are picked, the response-surface design, the target angle and the measurement.
// load_calibration() validates everything before a single run starts, and every error names the
// file, the line, the key and the fix (SceneError, as for scene files).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/repose_angle.hpp"

namespace clod::calibrate {

struct Factor {
  std::string name;               ///< X1 ... (a column name of the designs)
  std::string description;        ///< "Soil-to-soil static friction coefficient"
  std::vector<std::string> keys;  ///< scene entries it sets, e.g. interactions.0.static_friction
  double low = 0.0, high = 0.0;   ///< actual values at coded -1 and +1 of the screening
  double fixed = 0.0;             ///< value while the factor is not in the response surface
  double mid() const { return 0.5 * (low + high); }
};

struct ScreeningConfig {
  std::string design = "plackett-burman";  ///< the only screening design (alias pb)
  int runs = 12;        ///< Plackett-Burman size; the columns left over are dummy factors
  double alpha = 0.05;  ///< significance level of the screening
};

struct SelectionConfig {
  int min_factors = 2;               ///< fewer significant: add the largest effects
  int max_factors = 5;               ///< more significant: keep the most significant
  std::vector<std::string> factors;  ///< non-empty: these, whatever the screening says
};

struct SurfaceConfig {
  std::string design = "ccd";  ///< ccd (central composite) or bbd (Box-Behnken)
  std::string alpha = "2";     ///< ccd axial distance: a number, rotatable or face
  int centre_points = 6;
  int fraction = 0;    ///< ccd: 2^(k - fraction) factorial core
  bool reduce = true;  ///< backward elimination of the quadratic model
  double reduce_alpha = 0.05;
};

struct TargetConfig {
  double angle = 0.0;       ///< deg, the measured angle of repose to reach
  double tolerance = 0.01;  ///< deg, a solution predicts the target within this
  int solutions = 5;
  std::uint64_t seed = 1;  ///< of the target search's random starts
};

/// Cheaper runs for small machines: a smaller pile (mass) of larger particles (radius), both
/// applied to the scene's factories. 1 and 1 = full scale, the study's test.
struct ScaleConfig {
  double mass = 1.0;    ///< fraction of every factory's mass (or count)
  double radius = 1.0;  ///< factor on every factory's particle radius
  /// true ("bond", the default): every JKR surface energy, the scene's and the factors', is
  /// multiplied by radius^2, so that the pull-off force (~ gamma R) keeps its ratio to the weight
  /// (~ R^3); factor levels stay full-scale values. false ("none"): surface energies as given.
  bool keep_bond_number = true;
  /// The factor on surface energies that follows (1 at full scale or with "none").
  double surface_energy_factor() const { return keep_bond_number ? radius * radius : 1.0; }
};

struct CalibrationConfig {
  std::string file;              ///< the calibration file
  std::string text;              ///< its contents
  std::string scene;             ///< base scene, resolved against the calibration file
  std::vector<std::string> set;  ///< --set overrides applied to every run
  ScaleConfig scale;
  bool vary_seeds = true;  ///< each run its own simulation.seed (replicates differ)
  bool retry = true;       ///< a failed point is run once more, with another seed
  std::vector<Factor> factors;
  ScreeningConfig screening;
  SelectionConfig selection;
  SurfaceConfig surface;
  TargetConfig target;
  ReposeOptions measure;
  std::uint64_t base_seed = 1;         ///< simulation.seed of the base scene
  std::string scene_text;              ///< the base scene file's text (recorded, digested)
  std::vector<std::string> scale_set;  ///< --set overrides that apply scale.mass
};

/// Reads and validates a calibration file; `scale` (from --scale) replaces scale.mass.
/// Throws SceneError naming file, line, key and fix.
CalibrationConfig load_calibration(const std::string& path,
                                   std::optional<double> scale = std::nullopt);

/// The same from text (`file` names it in messages and anchors the scene path).
CalibrationConfig parse_calibration(const std::string& text, const std::string& file,
                                    std::optional<double> scale = std::nullopt);

}  // namespace clod::calibrate
