#pragma once
// The simulation box: optional bounds, and periodicity per axis.
// Periodic axes wrap positions into [min, max); on bounded non-periodic axes a particle that
// leaves the box is removed and counted as lost (as LIGGGHTS' `thermo_modify lost ignore`).
#include <array>
#include <cmath>

#include "math/vec3.hpp"

namespace clod {

struct Domain {
  bool bounded = false;            ///< false: open space, no wrapping, nothing is lost
  Vec3 min, max;                   ///< m (meaningful when bounded)
  std::array<bool, 3> periodic{};  ///< per axis; needs bounded

  double length(int axis) const { return max[axis] - min[axis]; }
  bool any_periodic() const { return periodic[0] || periodic[1] || periodic[2]; }

  /// Shortest periodic image of a separation vector. Valid when |d| < 1.5 L on periodic axes,
  /// which holds between rebuilds because positions are wrapped at each rebuild.
  CLOD_HD Vec3 minimum_image(Vec3 d) const {
    for (int a = 0; a < 3; ++a) {
      if (!periodic[a]) continue;
      const double length_a = max[a] - min[a];
      if (d[a] > 0.5 * length_a) {
        d[a] -= length_a;
      } else if (d[a] < -0.5 * length_a) {
        d[a] += length_a;
      }
    }
    return d;
  }

  /// Wraps x into the box on periodic axes.
  void wrap(Vec3& x) const {
    for (int a = 0; a < 3; ++a) {
      if (!periodic[a]) continue;
      const double length_a = max[a] - min[a];
      // Many periods away (a particle placed far off) in one step: a length at a time would
      // take forever, or never end once the length is below the position's resolution.
      if (!(std::abs(x[a] - min[a]) <= 4.0 * length_a)) {
        x[a] = min[a] + std::fmod(x[a] - min[a], length_a);
        if (x[a] < min[a]) x[a] += length_a;
      }
      while (x[a] >= max[a]) x[a] -= length_a;
      while (x[a] < min[a]) x[a] += length_a;
    }
  }

  /// True when x is outside the bounds of a bounded, non-periodic axis.
  bool outside(const Vec3& x) const {
    if (!bounded) return false;
    for (int a = 0; a < 3; ++a) {
      if (!periodic[a] && (x[a] < min[a] || x[a] > max[a])) return true;
    }
    return false;
  }
};

}  // namespace clod
