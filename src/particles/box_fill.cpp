#include "particles/box_fill.hpp"

#include <algorithm>
#include <random>

#include "particles/placement_grid.hpp"

namespace clod {

BoxFillResult fill_box(const BoxFillRequest& request, std::span<const Vec3> existing_centres,
                       std::span<const double> existing_radii) {
  BoxFillResult result;
  const double r_max = request.size.max_radius();
  double existing_max = 0.0;
  for (double r : existing_radii) existing_max = std::max(existing_max, r);
  PlacementGrid grid(request.min, request.max, 2.0 * std::max(r_max, existing_max),
                     request.count + existing_centres.size());
  for (std::size_t k = 0; k < existing_centres.size(); ++k) {
    const Vec3& x = existing_centres[k];
    bool near = true;
    for (int a = 0; a < 3; ++a) {
      near = near && x[a] > request.min[a] - 2.0 * existing_max - r_max &&
             x[a] < request.max[a] + 2.0 * existing_max + r_max;
    }
    if (near) grid.insert(x, existing_radii[k]);
  }
  std::mt19937_64 rng(request.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  result.centres.reserve(request.count);
  result.radii.reserve(request.count);
  for (std::size_t n = 0; n < request.count; ++n) {
    const double r = request.size.sample(rng);
    bool placed = false;
    for (int attempt = 0; attempt < request.attempts_per_particle && !placed; ++attempt) {
      Vec3 x;
      for (int a = 0; a < 3; ++a) {
        const double lo = request.min[a] + r, hi = request.max[a] - r;
        x[a] = lo + (hi - lo) * unit(rng);
      }
      if (grid.free(x, r)) {
        grid.insert(x, r);
        result.centres.push_back(x);
        result.radii.push_back(r);
        placed = true;
      }
    }
    if (!placed) {
      ++result.failed;
      if (request.stop_at_first_failure) {
        result.failed = request.count - result.centres.size();
        break;
      }
    }
  }
  return result;
}

}  // namespace clod
