#pragma once
// What a calibration needs to know about its base scene's YAML: whether a factor's dotted key
// path (the --set syntax, list entries by index) names an entry the scene has, and which
// overrides shrink the poured mass by the scale factor.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace clod::calibrate {

/// "" when `path` (e.g. interactions.0.static_friction) names an entry of `root`; otherwise
/// what is wrong, e.g. "interactions.0 has no 'static_frictio' (its keys: materials, ...)".
std::string missing_path(const YAML::Node& root, const std::string& path);

/// --set overrides that multiply every factory's mass (or count, rounded, at least 1) by `mass`
/// and the lengths of its particle radius by `radius` (a number; the nominal radius of
/// volume_factor; min/max of uniform; mean, std, min, max of normal; mean, min, max of
/// lognormal; the class diameters of sieve). Empty for 1 and 1; throws std::invalid_argument
/// when the scene has no factory to scale.
std::vector<std::string> scale_overrides(const YAML::Node& root, double mass, double radius,
                                         double surface_energy = 1.0);

/// A number as --set writes it: the shortest text that reads back to the same double.
std::string format_value(double v);

}  // namespace clod::calibrate
