#include "calibrate/scene_keys.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace clod::calibrate {

namespace {

bool is_index(const std::string& part) {
  return !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
}

std::string keys_of(const YAML::Node& map) {
  std::string out;
  for (const auto& entry : map) out += (out.empty() ? "" : ", ") + entry.first.as<std::string>();
  return out;
}

}  // namespace

std::string missing_path(const YAML::Node& root, const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  if (parts.empty()) return "the key path is empty";
  YAML::Node node = root;
  std::string here;
  for (const std::string& part : parts) {
    const std::string where = here.empty() ? std::string("the scene") : here;
    if (part.empty()) return "'" + path + "' has an empty part (two dots in a row?)";
    if (node.IsSequence()) {
      if (!is_index(part)) {
        return where + " is a list; index its entries by number, e.g. " + here + ".0";
      }
      // from_chars, not std::stoul, which throws its own name for 99999999999999999999.
      std::size_t i = SIZE_MAX;
      std::from_chars(part.data(), part.data() + part.size(), i);
      if (i >= node.size()) {
        return where + " has " + std::to_string(node.size()) + " entries (0 to " +
               std::to_string(node.size() - 1) + "), not " + part;
      }
      node.reset(node[i]);
    } else if (node.IsMap()) {
      if (!node[part].IsDefined()) {
        return where + " has no '" + part + "' (its keys: " + keys_of(node) + ")";
      }
      node.reset(node[part]);
    } else {
      return where + " is a single value, it has no '" + part + "'";
    }
    here += (here.empty() ? "" : ".") + part;
  }
  if (!node.IsScalar()) return path + " is not a single value (a factor sets a number)";
  return "";
}

namespace {

// The entries of a factory's radius that are lengths (a volume factor's min and max are not).
void scale_radius(const YAML::Node& radius, const std::string& prefix, double factor,
                  std::vector<std::string>& out) {
  if (radius.IsScalar()) {
    out.push_back(prefix + "=" + format_value(radius.as<double>() * factor));
    return;
  }
  const std::string kind =
      radius["distribution"].IsDefined() ? radius["distribution"].Scalar() : "";
  std::vector<const char*> lengths;
  if (kind == "volume_factor") lengths = {"nominal"};
  if (kind == "uniform") lengths = {"min", "max"};
  if (kind == "normal") lengths = {"mean", "std", "min", "max"};
  if (kind == "lognormal") lengths = {"mean", "min", "max"};
  if (kind == "sieve") {
    const YAML::Node classes = radius["classes"];
    for (std::size_t c = 0; classes.IsSequence() && c < classes.size(); ++c) {
      for (const char* key : {"min_diameter", "max_diameter"}) {
        out.push_back(prefix + ".classes." + std::to_string(c) + "." + key + "=" +
                      format_value(classes[c][key].as<double>() * factor));
      }
    }
    return;
  }
  if (lengths.empty()) {
    throw std::invalid_argument("scale.radius: cannot scale a radius of distribution '" + kind +
                                "'");
  }
  for (const char* key : lengths) {
    if (radius[key].IsDefined()) {
      out.push_back(prefix + "." + key + "=" + format_value(radius[key].as<double>() * factor));
    }
  }
}

}  // namespace

std::vector<std::string> scale_overrides(const YAML::Node& root, double mass, double radius,
                                         double surface_energy) {
  std::vector<std::string> out;
  if (mass == 1.0 && radius == 1.0) return out;
  const YAML::Node interactions = root["interactions"];
  for (std::size_t k = 0;
       surface_energy != 1.0 && interactions.IsSequence() && k < interactions.size(); ++k) {
    const YAML::Node gamma = interactions[k]["surface_energy"];
    if (gamma.IsDefined() && gamma.as<double>() > 0.0) {
      out.push_back("interactions." + std::to_string(k) +
                    ".surface_energy=" + format_value(gamma.as<double>() * surface_energy));
    }
  }
  const YAML::Node factories = root["factories"];
  bool scaled = false;
  for (std::size_t k = 0; factories.IsSequence() && k < factories.size(); ++k) {
    const YAML::Node f = factories[k];
    const std::string prefix = "factories." + std::to_string(k) + ".";
    if (mass != 1.0 && f["mass"].IsDefined()) {
      out.push_back(prefix + "mass=" + format_value(f["mass"].as<double>() * mass));
    } else if (mass != 1.0 && f["count"].IsDefined()) {
      const double n = std::max(1.0, std::round(f["count"].as<double>() * mass));
      out.push_back(prefix + "count=" + format_value(n));
    }
    if (radius != 1.0 && f["radius"].IsDefined())
      scale_radius(f["radius"], prefix + "radius", radius, out);
    scaled = true;
  }
  if (!scaled) {
    throw std::invalid_argument(
        "the scene has no factory to scale (scale: applies to factories' mass, count and radius); "
        "remove scale: (or --scale) or pour the particles with a factory");
  }
  return out;
}

std::string format_value(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

}  // namespace clod::calibrate
