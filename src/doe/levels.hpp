// Coded and actual factor levels.
//
// A factor is defined by its centre c and step s (the actual change per coded
// unit), so that
//   actual = c + s * coded,        coded = (actual - c) / s.
// A (low, high) definition maps coded -1 -> low and +1 -> high:
//   c = (low + high) / 2,  s = (high - low) / 2,
// which is Design-Expert's convention; axial points of a central composite
// design (coded +-alpha) then lie outside [low, high].
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace clod::doe {

struct FactorLevels {
  std::string name;
  double centre = 0.0;
  double step = 1.0;

  static FactorLevels from_low_high(std::string name, double low, double high);
  static FactorLevels from_centre_step(std::string name, double centre, double step);

  double to_actual(double coded) const { return centre + step * coded; }
  double to_coded(double actual) const { return (actual - centre) / step; }
};

// Identity levels (actual == coded) for each name.
std::vector<FactorLevels> identity_levels(const std::vector<std::string>& names);

// Parses a comma separated list of level definitions:
//   name:low:high      coded -1 -> low, +1 -> high
//   name@centre:step   coded 0 -> centre, one coded unit = step
// e.g. "X2:0.3:0.5,X3@0.2:0.075". Throws clod::doe::Error naming the bad item.
std::vector<FactorLevels> parse_levels(std::string_view spec);

// Levels for `names` in that order: taken from `given` where a definition with
// that name exists, identity otherwise. Throws if `given` names a factor that
// is not in `names`.
std::vector<FactorLevels> levels_for(const std::vector<std::string>& names,
                                     const std::vector<FactorLevels>& given);

// Infers the linear coded -> actual map of one factor from paired columns by
// least squares (actual = c + s coded). Throws if the pairs are not exactly
// linear (relative residual > 1e-6) or the coded column is constant.
FactorLevels infer_levels(std::string name, const Eigen::VectorXd& coded,
                          const Eigen::VectorXd& actual);

// Converts a coded point (one value per factor) to actual units.
Eigen::VectorXd to_actual(const std::vector<FactorLevels>& levels, const Eigen::VectorXd& coded);

// Converts a runs x factors matrix of coded levels to actual levels.
Eigen::MatrixXd to_actual(const std::vector<FactorLevels>& levels, const Eigen::MatrixXd& coded);

}  // namespace clod::doe
