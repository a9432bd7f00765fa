#include "calibrate/config.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "calibrate/config_keys.hpp"
#include "calibrate/scene_keys.hpp"
#include "doe/design.hpp"
#include "doe/plackett_burman.hpp"
#include "io/scene_error.hpp"
#include "io/scene_spec.hpp"
#include "io/yaml_reader.hpp"

namespace fs = std::filesystem;

namespace clod::calibrate {

namespace {

std::vector<std::string> string_list(const YamlReader& r) {
  std::vector<std::string> out;
  if (r.is_scalar()) return {r.node().Scalar()};
  if (!r.is_sequence()) r.fail("expected a list of text entries");
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!r.node()[i].IsScalar()) r.at(i).fail("expected a single text entry");
    out.push_back(r.node()[i].Scalar());
  }
  return out;
}

bool is_name(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

Factor parse_factor(const YamlReader& r, const YAML::Node& scene, const std::string& scene_file) {
  r.allow_only(key_names(factor_keys()));
  Factor f;
  read_keys(r, factor_keys(), f);
  if (!is_name(f.name)) {
    r.fail("name",
           "'" + f.name + "' is not a design column name; use letters, digits and _, e.g. X1");
  }
  if (!r.has("description")) f.description = f.name;
  if (r.has("keys") == r.has("key")) {
    r.fail(
        "give the scene entries the factor sets as keys: [path, ...] (or key: path), e.g. "
        "keys: [interactions.0.static_friction]");
  }
  const YamlReader keys = r.child(r.has("keys") ? "keys" : "key");
  f.keys = string_list(keys);
  if (f.keys.empty()) keys.fail("name at least one scene entry");
  for (std::size_t k = 0; k < f.keys.size(); ++k) {
    const std::string problem = missing_path(scene, f.keys[k]);
    if (!problem.empty()) {
      (keys.is_sequence() ? keys.at(k) : keys)
          .fail("'" + f.keys[k] + "' is not an entry of the scene " + scene_file + ": " + problem +
                "; write the --set path of an entry the scene has (add it to the scene if it is "
                "left at its default there)");
    }
  }
  if (!(f.low < f.high)) {
    r.fail("high", "must exceed low (" + format_value(f.low) +
                       "); give the level at coded -1 as "
                       "low and the one at +1 as high");
  }
  if (!r.has("fixed")) f.fixed = f.mid();
  return f;
}

// The scene must accept a factor's low, high and fixed values (the response-surface designs stay
// within [low, high]), so that no run fails on a value the scene refuses.
void check_values_accepted(const YamlReader& r, const Factor& f, const CalibrationConfig& c) {
  for (const auto& [key, value] :
       {std::pair{"low", f.low}, std::pair{"high", f.high}, std::pair{"fixed", f.fixed}}) {
    std::vector<std::string> sets = c.set;
    for (const std::string& k : f.keys) sets.push_back(k + "=" + format_value(value));
    try {
      (void)load_scene(c.scene, sets);
    } catch (const SceneError& e) {
      r.fail(key, "the scene refuses " + format_value(value) + " for " + f.name + ": " + e.what() +
                      "; choose a value in the entry's range");
    }
  }
}

void parse_screening(const YamlReader& r, CalibrationConfig& c) {
  r.allow_only(key_names(screening_keys()));
  read_keys(r, screening_keys(), c.screening);
  bool known = false;
  for (const int n : doe::plackett_burman_sizes()) known = known || n == c.screening.runs;
  if (!known) r.fail("runs", "Plackett-Burman designs have 8, 12, 16, 20 or 24 runs");
  const int k = static_cast<int>(c.factors.size());
  if (c.screening.runs - 1 - k < 1) {
    r.fail("runs", std::to_string(c.screening.runs) + " runs hold " +
                       std::to_string(c.screening.runs - 1) + " columns: " + std::to_string(k) +
                       " factors leave no dummy column for the error estimate; use more runs (the "
                       "study: 7 factors in 12 runs, 4 dummies)");
  }
  if (c.screening.alpha >= 1.0) r.fail("alpha", "is a significance level, e.g. 0.05");
}

void parse_selection(const YamlReader& r, CalibrationConfig& c) {
  r.allow_only(key_names(selection_keys()));
  const int k = static_cast<int>(c.factors.size());
  read_keys(r, selection_keys(), c.selection);
  if (c.selection.min_factors < 1 || c.selection.min_factors > k) {
    r.fail("min_factors",
           "must lie between 1 and the number of factors (" + std::to_string(k) + ")");
  }
  if (c.selection.max_factors < c.selection.min_factors) {
    r.fail("max_factors",
           "must be at least min_factors (" + std::to_string(c.selection.min_factors) + ")");
  }
  if (r.has("factors")) {
    const YamlReader list = r.child("factors");
    c.selection.factors = string_list(list);
    std::set<std::string> seen;
    for (const std::string& name : c.selection.factors) {
      bool known = false;
      for (const Factor& f : c.factors) known = known || f.name == name;
      if (!known) list.fail("'" + name + "' is not one of the factors: names");
      if (!seen.insert(name).second) list.fail("'" + name + "' is listed twice");
    }
    if (c.selection.factors.empty()) list.fail("name at least one factor, or leave factors: out");
  }
}

void parse_surface(const YamlReader& r, CalibrationConfig& c) {
  // center_points: the American spelling, accepted as well.
  std::vector<std::string> allowed = key_names(surface_keys());
  allowed.emplace_back("center_points");
  r.allow_only(allowed);
  SurfaceConfig& s = c.surface;
  read_keys(r, surface_keys(), s);
  if (s.design == "bbd" && r.has("alpha")) r.fail("alpha", "applies to ccd only");
  if (s.alpha != "rotatable" && s.alpha != "face") {
    std::istringstream in(s.alpha);
    double v = 0.0;
    if (!(in >> v) || !(v > 0.0)) {
      r.fail("alpha",
             "'" + s.alpha + "': give a positive number (the study: 2), rotatable or face");
    }
  }
  const char* centre_key = r.has("center_points") ? "center_points" : "centre_points";
  // -1: the Box-Behnken design's own number of centre points.
  s.centre_points = static_cast<int>(r.integer(centre_key, s.design == "ccd" ? s.centre_points : -1,
                                               -1000, doe::kMaxCentrePoints));
  if (r.has(centre_key) && s.centre_points < 0) r.fail(centre_key, "must not be negative");
  if (s.fraction < 0) r.fail("fraction", "must not be negative");
  if (s.reduce_alpha >= 1.0) r.fail("reduce_alpha", "is a significance level, e.g. 0.05");
  if (s.design == "bbd" && !c.selection.factors.empty() && c.selection.factors.size() < 3) {
    r.fail("design", "Box-Behnken designs need 3 to 7 factors; selection.factors names " +
                         std::to_string(c.selection.factors.size()) + "; use ccd");
  }
}

void parse_target(const YamlReader& r, CalibrationConfig& c) {
  r.allow_only(key_names(target_keys()));
  read_keys(r, target_keys(), c.target);
  if (c.target.angle >= 90.0) r.fail("angle", "is an angle of repose in degrees, below 90");
  if (c.target.solutions < 1) r.fail("solutions", "must be at least 1");
}

void parse_measure(const YamlReader& r, CalibrationConfig& c) {
  r.allow_only(key_names(measure_keys()));
  ReposeOptions& m = c.measure;
  read_keys(r, measure_keys(), m);
  if (m.directions < 4) r.fail("directions", "must be at least 4");
  if (m.apex_fraction > 1.0) r.fail("apex_fraction", "is a fraction of the pile height, at most 1");
  if (m.min_pile_fraction > 1.0)
    r.fail("min_pile_fraction", "is a share of the run's particles, at most 1 (0 = no check)");
}

std::string read_text(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open the " + what + " (check the path)");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CalibrationConfig read_calibration(const std::string& text, const std::string& file,
                                   std::optional<double> scale) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SceneError(located_message(file, e.mark.line + 1, "", "not valid YAML: " + e.msg));
  }
  if (!root.IsMap())
    throw SceneError(file + ": a calibration file is a YAML mapping (scene:, factors:, ...)");
  CalibrationConfig c;
  c.file = file;
  c.text = text;
  const YamlReader top(root, "", file);
  top.allow_only(key_names(calibration_keys()));

  const fs::path scene = top.text("scene");
  c.scene = scene.is_absolute() ? scene.string() : (fs::path(file).parent_path() / scene).string();
  if (!fs::is_regular_file(c.scene)) {
    top.fail("scene",
             "file not found: " + c.scene + "; give the base scene's path relative to " + file);
  }
  if (top.has("set")) {
    const YamlReader set = top.child("set");
    c.set = string_list(set);
    for (std::size_t i = 0; i < c.set.size(); ++i) {
      if (c.set[i].find('=') == std::string::npos || c.set[i].front() == '=') {
        (set.is_sequence() ? set.at(i) : set)
            .fail("'" + c.set[i] + "': expected KEY.PATH=VALUE, e.g. output.vtk=false");
      }
    }
  }
  if (top.has("scale")) {
    const YamlReader s = top.child("scale");
    s.allow_only(key_names(scale_keys()));
    read_keys(s, scale_keys(), c.scale);
    if (c.scale.mass > 1.0)
      s.fail("mass", "is the fraction of the scene's mass to pour, in (0, 1]");
  }
  if (scale) {
    if (!(*scale > 0.0 && *scale <= 1.0)) {
      throw SceneError("--scale " + format_value(*scale) +
                       ": give the fraction of the scene's mass to pour, in (0, 1]");
    }
    c.scale.mass = *scale;
  }
  read_keys(top, calibration_keys(), c);

  c.scene_text = read_text(c.scene, "scene file");
  const SceneSpec base = load_scene(c.scene, c.set);
  c.base_seed = base.simulation.seed;
  const YAML::Node scene_tree = YAML::Load(base.resolved);
  try {
    c.scale_set =
        scale_overrides(scene_tree, c.scale.mass, c.scale.radius, c.scale.surface_energy_factor());
  } catch (const std::invalid_argument& e) {
    top.fail("scale", c.scene + ": " + e.what());
  }

  const YamlReader factors = top.child("factors");
  factors.expect_sequence();
  if (factors.size() < 2) factors.fail("a calibration needs at least two factors");
  std::set<std::string> names, keys;
  for (std::size_t k = 0; k < factors.size(); ++k) {
    const YamlReader r = factors.at(k);
    Factor f = parse_factor(r, scene_tree, c.scene);
    if (!names.insert(f.name).second) r.fail("name", "'" + f.name + "' names two factors");
    for (const std::string& key : f.keys) {
      if (!keys.insert(key).second)
        r.fail("keys", "'" + key + "' is set by two factors; a scene entry belongs to one factor");
    }
    check_values_accepted(r, f, c);
    c.factors.push_back(std::move(f));
  }
  // Optional sections: an absent one reads as an empty mapping (all defaults).
  auto section = [&](const char* key) {
    return top.has(key) ? top.child(key) : YamlReader(YAML::Node(YAML::NodeType::Map), key, file);
  };
  parse_screening(section("screening"), c);
  parse_selection(section("selection"), c);
  parse_surface(section("response_surface"), c);
  parse_target(top.child("target"), c);
  parse_measure(section("measure"), c);
  return c;
}

}  // namespace

CalibrationConfig parse_calibration(const std::string& text, const std::string& file,
                                    std::optional<double> scale) {
  try {
    return read_calibration(text, file, scale);
  } catch (const YAML::Exception& e) {
    throw_yaml_error(e, file);
  }
}

CalibrationConfig load_calibration(const std::string& path, std::optional<double> scale) {
  return parse_calibration(read_text(path, "calibration file"), path, scale);
}

}  // namespace clod::calibrate
