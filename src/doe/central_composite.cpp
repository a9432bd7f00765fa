#include "doe/central_composite.hpp"

#include <cmath>
#include <sstream>

#include "doe/error.hpp"
#include "doe/factorial.hpp"

namespace clod::doe {

Alpha parse_alpha(const std::string& text) {
  if (text == "rotatable") return Alpha::rotatable();
  if (text == "face" || text == "face-centred" || text == "face-centered") return Alpha::face();
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(v > 0.0) || !std::isfinite(v)) {
    throw Error("alpha '" + text + "': use rotatable, face or a positive number such as 1.5");
  }
  return Alpha::of(v);
}

double alpha_value(const Alpha& alpha, int factorial_points) {
  switch (alpha.kind) {
    case Alpha::Kind::rotatable:
      // alpha = F^(1/4)
      return std::pow(static_cast<double>(factorial_points), 0.25);
    case Alpha::Kind::face:
      return 1.0;
    case Alpha::Kind::value:
      if (!(alpha.value > 0.0)) throw Error("central composite: alpha must be positive");
      return alpha.value;
  }
  return 1.0;
}

Design central_composite(int k, const Alpha& alpha, int centre_points, int fraction,
                         const std::vector<std::string>& names) {
  if (k < 2) throw Error("central composite: need at least 2 factors");
  check_centre_points("central composite", centre_points);
  const Design core = fraction == 0 ? full_factorial(k) : fractional_factorial(k, fraction);
  const int f = core.runs();
  const double a = alpha_value(alpha, f);
  Eigen::MatrixXd coded = Eigen::MatrixXd::Zero(f + 2 * k + centre_points, k);
  coded.topRows(f) = core.coded;
  std::vector<PointType> types(static_cast<std::size_t>(f), PointType::factorial);
  for (int j = 0; j < k; ++j) {
    coded(f + 2 * j, j) = -a;
    coded(f + 2 * j + 1, j) = a;
    types.push_back(PointType::axial);
    types.push_back(PointType::axial);
  }
  for (int i = 0; i < centre_points; ++i) types.push_back(PointType::centre);
  return make_design("central-composite", factor_names_or_default(names, k), std::move(coded),
                     std::move(types));
}

}  // namespace clod::doe
