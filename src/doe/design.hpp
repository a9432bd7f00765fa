// A designed experiment: the run table in coded levels.
//
// Designs are generated in standard order (the order of the textbook tables
// and of Design-Expert's "Std" column); `randomized` permutes the runs with a
// seed and keeps each run's standard-order number. Actual levels follow from
// per-factor FactorLevels (see levels.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "doe/levels.hpp"

namespace clod::doe {

enum class PointType { factorial, axial, edge, centre };

const char* point_type_name(PointType t);

struct Design {
  std::string kind;                  // "plackett-burman", "central-composite", ...
  std::vector<std::string> factors;  // column names
  Eigen::MatrixXd coded;             // runs x factors, coded levels
  std::vector<int> standard_order;   // 1-based standard-order number of each run
  std::vector<PointType> point_types;

  int runs() const { return static_cast<int>(coded.rows()); }
  int factor_count() const { return static_cast<int>(coded.cols()); }
};

// X1, X2, ..., Xk.
std::vector<std::string> default_factor_names(int k);

// Checks that `names` has k distinct non-empty entries (or is empty, in which
// case X1..Xk are used) and returns the names to use.
std::vector<std::string> factor_names_or_default(const std::vector<std::string>& names, int k);

// Builds a Design from a coded matrix in standard order.
Design make_design(std::string kind, std::vector<std::string> factors, Eigen::MatrixXd coded,
                   std::vector<PointType> point_types);

// Appends `count` centre points (all factors at coded 0).
Design with_centre_points(Design d, int count);

// Most centre points a design takes: they only estimate the pure error, which a few dozen
// already do; beyond this a count is a typing mistake (and would allocate without bound).
inline constexpr int kMaxCentrePoints = 1000;
// Throws Error unless 0 <= count <= kMaxCentrePoints; `what` names the design.
void check_centre_points(const char* what, int count);

// The same runs in a random order determined by `seed` (std::mt19937_64,
// Fisher-Yates); standard_order and point_types travel with their runs.
Design randomized(const Design& d, std::uint64_t seed);

// Actual levels of every run (runs x factors); `levels` in factor order.
Eigen::MatrixXd actual_levels(const Design& d, const std::vector<FactorLevels>& levels);

}  // namespace clod::doe
