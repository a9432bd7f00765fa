#include "app/validate_kinds.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "holeform/bed_scene.hpp"
#include "holeform/experiment.hpp"
#include "io/scene_builder.hpp"
#include "io/scene_error.hpp"
#include "io/scene_spec.hpp"
#ifdef CLOD_HAVE_CALIBRATE
#include "calibrate/config.hpp"
#endif

namespace clod {

InputFileKind input_file_kind(const std::string& path) {
  std::ifstream in(path);
  if (!in) return InputFileKind::kScene;
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception&) {
    return InputFileKind::kScene;
  }
  if (!root.IsMap()) return InputFileKind::kScene;
  // No scene has these keys (a scene's are simulation:, materials:, ...).
  if (root["factors"]) return InputFileKind::kCalibration;
  if (root["bed"] || root["devices"]) return InputFileKind::kExperiment;
  return InputFileKind::kScene;
}

namespace {

// The bed scene as clod holeform runs it (resized to the experiment's bin), read and built:
// the checks its bed run would make first.
std::size_t check_bed_scene(const HoleformExperiment& x) {
  const SceneSpec bed =
      x.bin.resizes() ? parse_scene(resized_bed_scene(x.bed_scene, x.bin, x.file), x.bed_scene)
                      : load_scene(x.bed_scene);
  (void)build_scene(bed);
  return bed.factories.size();
}

void validate_experiment(const std::string& path, const std::vector<std::string>& sets) {
  const HoleformExperiment x = load_holeform_experiment(path, sets);
  const std::size_t factories = check_bed_scene(x);
  std::string names;
  for (const HoleformDevice& d : x.devices) names += (names.empty() ? "" : ", ") + d.name;
  std::printf(
      "%s: valid hole-forming experiment; %zu devices (%s); bed scene %s (valid, %zu "
      "factories%s)\n",
      path.c_str(), x.devices.size(), names.c_str(), x.bed_scene.c_str(), factories,
      x.bin.resizes() ? ", resized to the bin" : "");
}

void validate_calibration(const std::string& path, const std::vector<std::string>& sets) {
  // clod calibrate takes no --set: its file's set: list is what changes the scene.
  if (!sets.empty()) {
    throw InputError(path +
                     ": --set: a calibration file takes none; write the change in its "
                     "set: list or in its scene");
  }
#ifdef CLOD_HAVE_CALIBRATE
  const calibrate::CalibrationConfig c = calibrate::load_calibration(path);
  // Every point runs the base scene with these overrides: one that cannot be built fails them all.
  std::vector<std::string> overrides = c.set;
  overrides.insert(overrides.end(), c.scale_set.begin(), c.scale_set.end());
  (void)build_scene(load_scene(c.scene, overrides));
  std::string names;
  for (const calibrate::Factor& f : c.factors) names += (names.empty() ? "" : ", ") + f.name;
  std::printf(
      "%s: valid calibration file; %zu factors (%s); base scene %s (valid); screening %d runs, "
      "response surface %s, target %.4g deg\n",
      path.c_str(), c.factors.size(), names.c_str(), c.scene.c_str(), c.screening.runs,
      c.surface.design.c_str(), c.target.angle);
#else
  throw InputError(path +
                   ": a calibration file (factors:), but this clod was built without "
                   "clod calibrate");
#endif
}

}  // namespace

bool validate_other_kind(const std::string& path, const std::vector<std::string>& sets) {
  switch (input_file_kind(path)) {
    case InputFileKind::kCalibration:
      validate_calibration(path, sets);
      return true;
    case InputFileKind::kExperiment:
      validate_experiment(path, sets);
      return true;
    case InputFileKind::kScene:
      break;
  }
  return false;
}

}  // namespace clod
