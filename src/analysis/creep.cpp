#include "analysis/creep.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace clod {

double median_displacement(std::span<const std::int64_t> ids_before,
                           std::span<const Vec3> positions_before,
                           std::span<const std::int64_t> ids_after,
                           std::span<const Vec3> positions_after) {
  std::vector<double> moved;
  moved.reserve(std::min(ids_before.size(), ids_after.size()));
  std::size_t a = 0, b = 0;
  while (a < ids_before.size() && b < ids_after.size()) {
    if (ids_before[a] < ids_after[b]) {
      ++a;
    } else if (ids_after[b] < ids_before[a]) {
      ++b;
    } else {
      moved.push_back(norm(positions_after[b] - positions_before[a]));
      ++a;
      ++b;
    }
  }
  if (moved.empty()) return -1.0;
  const std::size_t mid = moved.size() / 2;
  std::nth_element(moved.begin(), moved.begin() + static_cast<std::ptrdiff_t>(mid), moved.end());
  const double upper = moved[mid];
  if (moved.size() % 2 == 1) return upper;
  const double lower =
      *std::max_element(moved.begin(), moved.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

}  // namespace clod
