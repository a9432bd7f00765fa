#include "doe/design.hpp"

#include <set>
#include <sstream>

#include "doe/error.hpp"
#include "doe/random.hpp"

namespace clod::doe {

const char* point_type_name(PointType t) {
  switch (t) {
    case PointType::factorial:
      return "factorial";
    case PointType::axial:
      return "axial";
    case PointType::edge:
      return "edge";
    case PointType::centre:
      return "centre";
  }
  return "?";
}

std::vector<std::string> default_factor_names(int k) {
  std::vector<std::string> out;
  for (int i = 1; i <= k; ++i) out.push_back("X" + std::to_string(i));
  return out;
}

std::vector<std::string> factor_names_or_default(const std::vector<std::string>& names, int k) {
  if (names.empty()) return default_factor_names(k);
  if (static_cast<int>(names.size()) != k) {
    std::ostringstream msg;
    msg << names.size() << " factor names given for a design with " << k << " factors";
    throw Error(msg.str());
  }
  std::set<std::string> seen;
  for (const auto& n : names) {
    if (n.empty()) throw Error("factor names must not be empty");
    if (!seen.insert(n).second) throw Error("factor name '" + n + "' is given twice");
  }
  return names;
}

Design make_design(std::string kind, std::vector<std::string> factors, Eigen::MatrixXd coded,
                   std::vector<PointType> point_types) {
  Design d;
  d.kind = std::move(kind);
  d.factors = std::move(factors);
  d.coded = std::move(coded);
  d.point_types = std::move(point_types);
  d.standard_order.resize(static_cast<std::size_t>(d.coded.rows()));
  for (std::size_t i = 0; i < d.standard_order.size(); ++i) {
    d.standard_order[i] = static_cast<int>(i) + 1;
  }
  return d;
}

void check_centre_points(const char* what, int count) {
  if (count < 0 || count > kMaxCentrePoints) {
    throw Error(std::string(what) + ": centre points must be 0 to " +
                std::to_string(kMaxCentrePoints) + ", not " + std::to_string(count));
  }
}

Design with_centre_points(Design d, int count) {
  check_centre_points("design", count);
  const Eigen::Index n = d.coded.rows();
  Eigen::MatrixXd coded = Eigen::MatrixXd::Zero(n + count, d.coded.cols());
  coded.topRows(n) = d.coded;
  d.coded = std::move(coded);
  for (int i = 0; i < count; ++i) {
    d.point_types.push_back(PointType::centre);
    d.standard_order.push_back(static_cast<int>(n) + i + 1);
  }
  return d;
}

Design randomized(const Design& d, std::uint64_t seed) {
  const std::vector<int> perm = random_permutation(d.runs(), seed);
  Design out = d;
  for (int i = 0; i < d.runs(); ++i) {
    out.coded.row(i) = d.coded.row(perm[i]);
    out.standard_order[i] = d.standard_order[perm[i]];
    out.point_types[i] = d.point_types[perm[i]];
  }
  return out;
}

Eigen::MatrixXd actual_levels(const Design& d, const std::vector<FactorLevels>& levels) {
  return to_actual(levels, d.coded);
}

}  // namespace clod::doe
