#include "holeform/bed_scene.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "io/scene_error.hpp"
#include "io/yaml_reader.hpp"

namespace clod {

namespace {

[[noreturn]] void cannot(const std::string& bed_scene, const std::string& experiment_file,
                         const std::string& why) {
  throw SceneError(experiment_file + ": bin: cannot resize the bed scene " + bed_scene + ": " +
                   why + "; resize the bed scene itself and leave bin: out");
}

double coordinate(const YAML::Node& v, int k) {
  return v[static_cast<std::size_t>(k)].as<double>();
}

std::string resize(const std::string& bed_scene, const HoleformBin& bin,
                   const std::string& experiment_file) {
  YAML::Node root = YAML::LoadFile(bed_scene);
  for (const char* key : {"domain", "meshes", "particles"}) {
    if (root[key]) {
      cannot(bed_scene, experiment_file,
             std::string("it has ") + key + ", which this does not know how to stretch");
    }
  }
  YAML::Node box;  // binds to the box wall on first assignment (yaml-cpp's reference semantics)
  bool found = false;
  for (YAML::Node wall : root["walls"]) {
    if (wall["type"] && wall["type"].as<std::string>() == "box") {
      if (found) cannot(bed_scene, experiment_file, "it has more than one box wall");
      box = wall;
      found = true;
    }
  }
  if (!found) cannot(bed_scene, experiment_file, "it has no box wall (the soil bin)");
  const YAML::Node lo = box["min"], hi = box["max"];
  double origin[3], factor[3];
  for (int k = 0; k < 3; ++k) origin[k] = coordinate(lo, k);
  const double length = coordinate(hi, 0) - origin[0], width = coordinate(hi, 1) - origin[1];
  factor[0] = bin.length.value_or(length) / length;
  factor[1] = bin.width.value_or(width) / width;
  factor[2] = bin.depth.value_or(bin.scene_depth) / bin.scene_depth;
  const auto stretch = [&](YAML::Node corner) {
    for (int k = 0; k < 3; ++k) {
      const double v = coordinate(corner, k);
      corner[static_cast<std::size_t>(k)] = origin[k] + (v - origin[k]) * factor[k];
    }
  };
  stretch(box["max"]);
  const double volume = factor[0] * factor[1] * factor[2];
  for (YAML::Node factory : root["factories"]) {
    const YAML::Node region = factory["region"];
    if (!region || !region["box"]) {
      cannot(bed_scene, experiment_file,
             "factory '" + factory["name"].as<std::string>("?") + "' has no box region");
    }
    stretch(region["box"]["min"]);
    stretch(region["box"]["max"]);
    if (factory["count"]) {
      factory["count"] =
          static_cast<long long>(std::llround(factory["count"].as<double>() * volume));
    }
    for (const char* amount : {"mass", "rate"})
      if (factory[amount]) factory[amount] = factory[amount].as<double>() * volume;
  }
  YAML::Emitter e;
  e.SetDoublePrecision(12);
  e << root;
  return "# The bed scene " + bed_scene + " resized to the bin of " + experiment_file +
         " by clod holeform (x" + std::to_string(factor[0]) + " along x, x" +
         std::to_string(factor[1]) + " along y, x" + std::to_string(factor[2]) +
         " in depth; factory amounts x" + std::to_string(volume) + ").\n" + e.c_str() + "\n";
}

}  // namespace

std::string resized_bed_scene(const std::string& bed_scene, const HoleformBin& bin,
                              const std::string& experiment_file) {
  // The bed scene is read here as a plain YAML tree, before Clod's scene reader checks it:
  // yaml-cpp's own errors (a syntax error, "bad conversion") are told with the file and line.
  try {
    return resize(bed_scene, bin, experiment_file);
  } catch (const YAML::Exception& e) {
    throw_yaml_error(e, bed_scene);
  }
}

}  // namespace clod
