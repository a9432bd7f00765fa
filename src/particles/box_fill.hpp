#pragma once
// Random sequential placement of non-overlapping spheres in an axis-aligned box.
#include <cstdint>
#include <span>
#include <vector>

#include "math/vec3.hpp"
#include "particles/size_distribution.hpp"

namespace clod {

struct BoxFillRequest {
  Vec3 min, max;          ///< region the sphere centres and surfaces stay inside (m)
  std::size_t count = 0;  ///< how many spheres
  SizeDistribution size;
  std::uint64_t seed = 1;
  int attempts_per_particle = 1000;
  /// Give up at the first sphere that finds no place (the rest are counted as failed): a
  /// caller that treats any failure as an error need not wait for the others to fail too.
  bool stop_at_first_failure = false;
};

struct BoxFillResult {
  std::vector<Vec3> centres;
  std::vector<double> radii;
  /// Spheres that found no free place; the caller decides whether that is an error.
  std::size_t failed = 0;
};

/// Places `count` spheres that overlap neither each other nor the spheres in `existing`
/// (centres and radii of particles already in the scene).
BoxFillResult fill_box(const BoxFillRequest& request, std::span<const Vec3> existing_centres,
                       std::span<const double> existing_radii);

}  // namespace clod
