#pragma once
// Particle size distributions, sampled with a caller-owned random engine (reproducible runs).
#include <random>
#include <vector>

namespace clod {

struct SizeDistribution {
  enum class Kind {
    kConstant,       ///< every particle has `radius`
    kUniformRadius,  ///< radius uniform in [min, max]
    kVolumeFactor,   ///< EDEM "random" size: volume uniform in [min, max] x the nominal sphere's
    kNormal,         ///< radius normal(mean, std), truncated to [min, max]
    kLogNormal,      ///< ln radius normal(ln mean - std^2/2, std) (mean radius = mean), truncated
  };
  Kind kind = Kind::kConstant;
  double radius = 0.0;  ///< nominal radius (m): constant value, or the volume-factor reference
  double min = 0.0;     ///< lower bound: radius (m), or volume factor for kVolumeFactor
  double max = 0.0;     ///< upper bound: radius (m), or volume factor for kVolumeFactor
  double mean = 0.0;    ///< normal / log-normal mean radius (m)
  double std = 0.0;     ///< normal: radius std (m); log-normal: std of ln radius (-)

  /// Largest radius the distribution can produce (m).
  double max_radius() const;
  /// Smallest radius the distribution can produce (m).
  double min_radius() const;
  double sample(std::mt19937_64& rng) const;
};

}  // namespace clod
