#include "particles/size_distribution.hpp"

#include <algorithm>
#include <cmath>

namespace clod {

double SizeDistribution::max_radius() const {
  switch (kind) {
    case Kind::kConstant:
      return radius;
    case Kind::kVolumeFactor:
      return radius * std::cbrt(max);
    default:
      return max;
  }
}

double SizeDistribution::min_radius() const {
  switch (kind) {
    case Kind::kConstant:
      return radius;
    case Kind::kVolumeFactor:
      return radius * std::cbrt(min);
    default:
      return min;
  }
}

double SizeDistribution::sample(std::mt19937_64& rng) const {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  switch (kind) {
    case Kind::kConstant:
      return radius;
    case Kind::kUniformRadius:
      return min + (max - min) * unit(rng);
    case Kind::kVolumeFactor:
      return radius * std::cbrt(min + (max - min) * unit(rng));
    case Kind::kNormal:
    case Kind::kLogNormal: {
      // Rejection keeps the shape inside [min, max] (no pile-up at the bounds).
      std::normal_distribution<double> normal(0.0, 1.0);
      for (int attempt = 0; attempt < 1000; ++attempt) {
        const double z = normal(rng);
        const double r = kind == Kind::kNormal
                             ? mean + std * z
                             : std::exp(std::log(mean) - 0.5 * std * std + std * z);
        if (r >= min && r <= max) return r;
      }
      return std::clamp(mean, min, max);
    }
  }
  return radius;
}

}  // namespace clod
