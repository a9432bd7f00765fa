#include "particles/size_distribution.hpp"

#include <algorithm>
#include <cmath>

namespace clod {

namespace {
/// Number probability of each sieve class. A mass fraction becomes a number fraction by dividing
/// by the class's mean particle volume (radius uniform in the class: mean r^3 =
/// (b^4-a^4)/(4(b-a))).
std::vector<double> sieve_number_weights(const SizeDistribution& d) {
  std::vector<double> w;
  double total = 0.0;
  for (const auto& c : d.sieve) {
    double weight = c.fraction;
    if (d.sieve_by_mass) {
      const double mean_r3 =
          c.max > c.min ? (std::pow(c.max, 4) - std::pow(c.min, 4)) / (4.0 * (c.max - c.min))
                        : c.min * c.min * c.min;
      weight /= mean_r3;
    }
    w.push_back(weight);
    total += weight;
  }
  for (double& x : w) x /= total;
  return w;
}
}  // namespace

double SizeDistribution::max_radius() const {
  if (kind == Kind::kSieve) {
    double r = 0.0;
    for (const auto& c : sieve) r = std::max(r, c.max);
    return r;
  }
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
  if (kind == Kind::kSieve) {
    double r = INFINITY;
    for (const auto& c : sieve) r = std::min(r, c.min);
    return r;
  }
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
    case Kind::kSieve: {
      const std::vector<double> w = sieve_number_weights(*this);
      double u = unit(rng), cumulative = 0.0;
      std::size_t k = 0;
      for (; k + 1 < w.size(); ++k) {
        cumulative += w[k];
        if (u < cumulative) break;
      }
      return sieve[k].min + (sieve[k].max - sieve[k].min) * unit(rng);
    }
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
