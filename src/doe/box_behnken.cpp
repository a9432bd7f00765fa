#include "doe/box_behnken.hpp"

#include <sstream>

#include "doe/error.hpp"

namespace clod::doe {

int box_behnken_default_centre_points(int k) {
  return k <= 4 ? 3 : 6;
}

std::vector<std::vector<int>> box_behnken_blocks(int k) {
  if (k >= 3 && k <= 5) {
    std::vector<std::vector<int>> pairs;
    for (int a = 0; a < k; ++a) {
      for (int b = a + 1; b < k; ++b) pairs.push_back({a, b});
    }
    return pairs;
  }
  if (k == 6) return {{0, 1, 3}, {1, 2, 4}, {2, 3, 5}, {0, 3, 4}, {1, 4, 5}, {0, 2, 5}};
  if (k == 7) {
    return {{3, 4, 5}, {0, 5, 6}, {1, 4, 6}, {0, 1, 3}, {2, 3, 6}, {0, 2, 4}, {1, 2, 5}};
  }
  std::ostringstream msg;
  msg << "Box-Behnken: designs are available for 3 to 7 factors, not " << k
      << "; use a central composite design instead";
  throw Error(msg.str());
}

Design box_behnken(int k, int centre_points, const std::vector<std::string>& names) {
  const auto blocks = box_behnken_blocks(k);
  if (centre_points < 0) centre_points = box_behnken_default_centre_points(k);
  check_centre_points("Box-Behnken", centre_points);
  int edge_runs = 0;
  for (const auto& b : blocks) edge_runs += 1 << b.size();
  Eigen::MatrixXd coded = Eigen::MatrixXd::Zero(edge_runs + centre_points, k);
  std::vector<PointType> types;
  int row = 0;
  for (const auto& b : blocks) {
    const int m = static_cast<int>(b.size());
    for (int i = 0; i < (1 << m); ++i, ++row) {
      // First factor of the block alternates fastest (standard order).
      for (int j = 0; j < m; ++j)
        coded(row, b[static_cast<std::size_t>(j)]) = ((i >> j) & 1) ? 1.0 : -1.0;
      types.push_back(PointType::edge);
    }
  }
  for (int i = 0; i < centre_points; ++i) types.push_back(PointType::centre);
  return make_design("box-behnken", factor_names_or_default(names, k), std::move(coded),
                     std::move(types));
}

}  // namespace clod::doe
