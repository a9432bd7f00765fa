#pragma once
// Whether the study's orderings survive the parameters the study does not give (insertion depth,
// tip radius, forward speed, slip, jaw pre-tension): a two-level screening design over them,
// one comparison per design point, and per ordering in how many points it holds and which
// unknown decides it. Plain functions of metrics.json objects and the coded design.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace clod {

/// An unknown of the hole-forming set-up: an experiment key and the two levels it is tried at.
struct SensitivityFactor {
  std::string key;  ///< an experiment key path, e.g. seeder.forward_speed
  double low = 0.0, high = 0.0;
};

/// The unknowns at the ranges a seeder of this kind spans: insertion depth 30-50 mm,
/// tip radius 0.20-0.30 m, forward speed 0.6-1.1 m/s, slip 0-0.1, jaw pre-tension 0.004-0.010
/// N m (around the 0.007 default: between the jaw held shut in the air and the soil's torque).
std::vector<SensitivityFactor> default_sensitivity_factors();

/// Reads "KEY=LOW:HIGH"; throws std::invalid_argument naming the text.
SensitivityFactor parse_sensitivity_factor(const std::string& text);

/// The `--set KEY=VALUE` overrides of one design point (coded levels -1 / +1 per factor).
std::vector<std::string> point_overrides(const std::vector<SensitivityFactor>& factors,
                                         const std::vector<double>& coded);

/// The verdicts: `orderings_by_point[p]` is study_orderings() of design point p (null for a
/// point that failed). Per ordering: holds (points where every pair holds), points (that were
/// measured), margin per point (the smallest pair difference over the larger of the two values;
/// > 0 where the ordering holds), per factor its effect on the margin (mean at high minus mean at
/// low) and where the ordering holds at each level, `decided_by` (the factor of the largest
/// effect, when the ordering holds at some points and not at others) and a `verdict` sentence.
nlohmann::json sensitivity_verdicts(const std::vector<SensitivityFactor>& factors,
                                    const std::vector<std::vector<double>>& coded,
                                    const std::vector<nlohmann::json>& orderings_by_point);

}  // namespace clod
