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
    kSieve,          ///< a sieve table: size classes with their fractions (by mass or number)
  };
  /// One sieve class: particles with radius in [min, max] (m, half the sieve openings).
  struct SieveClass {
    double min = 0.0, max = 0.0;
    double fraction = 0.0;  ///< share of the class (normalised over the table)
  };
  Kind kind = Kind::kConstant;
  double radius = 0.0;  ///< nominal radius (m): constant value, or the volume-factor reference
  double min = 0.0;     ///< lower bound: radius (m), or volume factor for kVolumeFactor
  double max = 0.0;     ///< upper bound: radius (m), or volume factor for kVolumeFactor
  double mean = 0.0;    ///< normal / log-normal mean radius (m)
  double std = 0.0;     ///< normal: radius std (m); log-normal: std of ln radius (-)
  std::vector<SieveClass> sieve;  ///< kSieve classes
  bool sieve_by_mass = true;      ///< kSieve: fractions are mass fractions (else number)

  static SizeDistribution constant(double r) { return with(Kind::kConstant, r, r, r); }
  static SizeDistribution uniform(double lo, double hi) {
    return with(Kind::kUniformRadius, 0.0, lo, hi);
  }
  /// EDEM's volume factor: volumes uniform in [lo, hi] x the nominal sphere's.
  static SizeDistribution volume_factor(double nominal, double lo, double hi) {
    return with(Kind::kVolumeFactor, nominal, lo, hi);
  }

  /// Largest radius the distribution can produce (m).
  double max_radius() const;
  /// Smallest radius the distribution can produce (m).
  double min_radius() const;
  double sample(std::mt19937_64& rng) const;

 private:
  static SizeDistribution with(Kind k, double r, double lo, double hi) {
    SizeDistribution d;
    d.kind = k;
    d.radius = r;
    d.min = lo;
    d.max = hi;
    return d;
  }
};

}  // namespace clod
