#include "holeform/experiment.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "holeform/duckbill.hpp"
#include "holeform/experiment_keys.hpp"
#include "io/scene_error.hpp"
#include "io/yaml_reader.hpp"

namespace clod {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void read_jaw(const YamlReader& r, JawParams& j) {
  r.allow_only(key_names(jaw_keys()));
  read_keys(r, jaw_keys(), j);
  if (j.opening_limit >= 90.0 * kDeg) r.fail("opening_limit_deg", "must be below 90");
}

void read_seeder(const YamlReader& r, SeederParams& s) {
  r.allow_only(key_names(seeder_keys()));
  read_keys(r, seeder_keys(), s);
  if (s.punches < 1) r.fail("punches", "must be >= 1");
  if (s.insertion_depth >= s.punch_length) {
    r.fail("insertion_depth", "must be less than punch_length (the root stays out of the soil)");
  }
  if (r.has("jaw")) read_jaw(r.child("jaw"), s.jaw);
}

// A punch parameter's value as the YAML gives it: a number, or else a word.
PunchValue punch_value(const YamlReader& entry, const char* key) {
  const YamlReader v = entry.child(key);
  double number = 0.0;
  if (v.is_scalar() && !YAML::convert<double>::decode(v.node(), number)) return v.node().Scalar();
  return v.as_number();
}

// One `devices:` entry: a kind's name (square), a map with a kind and its parameters, or a map
// with an STL file. Relative STL paths are relative to the experiment file.
HoleformDevice read_device(const YamlReader& d, const SeederParams& seeder,
                           const std::filesystem::path& dir) {
  if (d.is_scalar()) {
    const std::string name = d.node().Scalar();
    const std::optional<PunchKind> kind = punch_kind_from_name(name);
    if (!kind || name.rfind("punch-", 0) == 0) {
      d.fail("unknown device '" + name + "'; use square, cone or bionic, or a map such as {name: " +
             name + ", kind: bionic, mapping: stretched} or {name: " + name + ", stl: FILE.stl}");
    }
    HoleformDevice device = generated_device(name, *kind, seeder);
    make_device_mesh(device);
    return device;
  }
  // Every key any entry may have first (this also refuses repeated keys and suggests the
  // closest), then those of this entry's kind.
  d.allow_only({"name", "kind", "stl", "scale", "study", "length", "width", "thickness",
                "tip_length", "tip_width", "tip_thickness", "segments", "stations", "mapping"});
  const std::string name = d.text("name");
  if (!valid_device_name(name)) {
    d.fail("name", "'" + name +
                       "' is not usable as a folder name: use letters, digits, '-', '_' and '.', "
                       "and not bed, blank, figures, sensitivity or replicate-K");
  }
  std::string study;
  if (d.has("study")) {
    study = d.text("study");
    if (!punch_kind_from_name(study) || study.rfind("punch-", 0) == 0)
      d.fail("study", "unknown device '" + study + "'; use square, cone or bionic");
  }
  HoleformDevice device;
  if (d.has("stl")) {
    for (const auto& [key, value] : d.entries()) {
      if (key != "name" && key != "stl" && key != "scale" && key != "study") {
        d.fail(key.c_str(),
               "an STL device takes only name, stl, scale and study; its shape is the file's");
      }
    }
    device.name = name;
    const std::filesystem::path stl = d.text("stl");
    device.stl = (stl.is_absolute() ? stl : dir / stl).lexically_normal().string();
    device.stl_scale = d.positive("scale", device.stl_scale);
  } else {
    const std::string kind_name = d.text("kind", name);
    const std::optional<PunchKind> kind = punch_kind_from_name(kind_name);
    if (!kind || kind_name.rfind("punch-", 0) == 0) {
      d.fail(d.has("kind") ? "kind" : "name",
             "'" + kind_name +
                 "' is not a device kind; give kind: square, cone or bionic, or "
                 "stl: FILE.stl");
    }
    device = generated_device(name, *kind, seeder);
    for (const auto& [key, value] : d.entries()) {
      if (key == "name" || key == "kind" || key == "study") continue;
      try {
        set_punch_parameter(*device.punch, key, punch_value(d, key.c_str()));
      } catch (const std::invalid_argument& e) {
        d.fail(key.c_str(), std::string(e.what()).substr(key.size() + 2));
      }
    }
  }
  if (!study.empty() || !device.punch) device.study = study;
  try {
    make_device_mesh(device);
  } catch (const std::exception& e) {
    if (device.punch) d.fail(e.what());
    d.fail("stl", e.what());
  }
  return device;
}

void read_bin(const YamlReader& r, HoleformBin& b) {
  r.allow_only(key_names(bin_keys()));
  read_keys(r, bin_keys(), b);
}

}  // namespace

const HoleformDevice& find_device(const HoleformExperiment& x, const std::string& name,
                                  const std::string& where) {
  std::string names;
  for (const HoleformDevice& d : x.devices) {
    if (d.name == name) return d;
    names += " " + d.name;
  }
  throw SceneError(where + ": unknown device '" + name + "'; " + x.file + " has:" + names);
}

namespace {

HoleformExperiment read_experiment(const std::string& path,
                                   const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the experiment file (check the path)");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::ParserException& e) {
    throw SceneError(located_message(path, e.mark.line + 1, "", "YAML syntax error: " + e.msg));
  }
  if (!root.IsMap()) throw SceneError(path + ": an experiment is a YAML mapping (bed:, seeder:)");
  for (const std::string& o : overrides) apply_yaml_override(root, o, path);

  HoleformExperiment x;
  x.file = path;
  const YamlReader top(root, "", path);
  top.allow_only(key_names(experiment_keys()));
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  x.bed_scene = (dir / top.text("bed")).lexically_normal().string();
  if (!std::filesystem::exists(x.bed_scene)) {
    top.fail("bed", "no scene file " + x.bed_scene + " (relative to the experiment file)");
  }
  if (top.has("seeder")) read_seeder(top.child("seeder"), x.seeder);
  if (top.has("bin")) read_bin(top.child("bin"), x.bin);
  // After the seeder: generated devices take its punch envelope unless they give their own.
  if (top.has("devices")) {
    const YamlReader d = top.child("devices");
    d.expect_sequence();
    if (d.size() == 0) d.fail("list at least one device");
    for (std::size_t k = 0; k < d.size(); ++k) {
      const YamlReader entry = d.at(k);
      HoleformDevice device = read_device(entry, x.seeder, dir);
      for (const HoleformDevice& other : x.devices)
        if (other.name == device.name) entry.fail("device name '" + device.name + "' given twice");
      const double length = bounding_box(device.mesh).size().z;
      if (x.seeder.insertion_depth >= length) {
        entry.fail("the punch is " + std::to_string(1e3 * length) +
                   " mm long, not longer than seeder.insertion_depth (the root must stay out of "
                   "the soil)");
      }
      x.devices.push_back(std::move(device));
    }
  } else {
    for (PunchKind k : {PunchKind::square, PunchKind::cone, PunchKind::bionic}) {
      HoleformDevice device = generated_device(punch_kind_name(k), k, x.seeder);
      make_device_mesh(device);
      x.devices.push_back(std::move(device));
    }
  }
  if (x.seeder.jaw.model != JawModel::half && x.seeder.jaw.hinge_depth != 0.0) {
    top.fail("seeder",
             "jaw: hinge_depth places the duckbill's hinge (jaw.model: half); the plate "
             "jaw hangs from the root. Set jaw.model: half or leave hinge_depth out");
  }
  // A duckbill jaw needs each punch cut in two closed halves: found now, not after the bed.
  if (x.seeder.jaw.model == JawModel::half) {
    for (const HoleformDevice& device : x.devices) {
      try {
        split_duckbill(device.mesh, seeder_for_device(x.seeder, device));
      } catch (const std::invalid_argument& e) {
        top.fail("seeder", "jaw: device " + device.name + ": " + e.what());
      }
    }
  }
  if (top.has("analysis")) {
    const YamlReader a = top.child("analysis");
    a.allow_only(key_names(analysis_keys()));
    read_keys(a, analysis_keys(), x.analysis);
  }
  if (top.has("output")) {
    const YamlReader o = top.child("output");
    o.allow_only(key_names(holeform_output_keys()));
    read_keys(o, holeform_output_keys(), x.output);
  }
  read_keys(top, experiment_keys(), x);
  return x;
}

}  // namespace

HoleformExperiment load_holeform_experiment(const std::string& path,
                                            const std::vector<std::string>& overrides) {
  try {
    return read_experiment(path, overrides);
  } catch (const YAML::Exception& e) {
    throw_yaml_error(e, path);
  }
}

}  // namespace clod
