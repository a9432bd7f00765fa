#pragma once
// JKR adhesive elastic contact (Johnson, Kendall & Roberts 1971), in EDEM's form, which is the
// reference study's Eq. 3-7 (a = contact radius, delta = overlap, negative when apart):
//   delta(a) = a^2/R* - sqrt(4 pi gamma a / E*)                                   (Eq. 4)
//   F(a)     = 4 E* a^3 / (3 R*) - 4 sqrt(pi gamma E*) a^(3/2)   (repulsive > 0)  (Eq. 3)
//   a_c      = [9 pi gamma R*^2 / (2 E*) (3/4 - 1/sqrt 2)]^(1/3)                   (Eq. 6)
//   delta_c  = delta(a_c),  F(a_c) = -3/2 pi gamma R*                             (Eq. 5, 7)
// The study prints R* (not R*^2) in Eq. 6; only R*^2 gives a length, and it is what EDEM's
// guide has. Useful closed forms, in units u = (gamma^2 R* / E*^2)^(1/3):
//   zero load:       a_0^3 = 9 pi gamma R*^2 / E*
//   maximum tension: F = -3 pi gamma R* at a^3 = 9/4 pi gamma R*^2 / E*, delta = -1.2285 u
//   delta_c = -2.5449 u, just above the turning point of delta(a), delta_min = -2.5544 u.
// For a given overlap the force is taken on the stable branch (the larger root a, where
// d delta / d a > 0). Eq. 7's -3/2 pi gamma R* is the force at (a_c, delta_c) on the full JKR
// curve; on the stable branch the force when the contact breaks at delta_c is -1.83 pi gamma R*.
#include <cmath>

#include "math/fast_math.hpp"
#include "math/hd.hpp"

namespace clod {

/// Overlap delta (m) of a JKR contact of radius a (Eq. 4).
CLOD_HD double jkr_overlap_of_radius(double a, double r_eff, double e_star, double gamma) {
  return a * a / r_eff - std::sqrt(4.0 * M_PI * gamma * a / e_star);
}

/// Elastic + adhesive normal force (N, repulsive > 0) of a JKR contact of radius a (Eq. 3).
CLOD_HD double jkr_force_of_radius(double a, double r_eff, double e_star, double gamma) {
  return 4.0 * e_star * a * a * a / (3.0 * r_eff) -
         4.0 * std::sqrt(M_PI * gamma * e_star) * a * std::sqrt(a);
}

/// Contact radius a_c at the end of the cohesive range (Eq. 6, with R*^2).
CLOD_HD double jkr_critical_radius(double r_eff, double e_star, double gamma) {
  return std::cbrt(4.5 * M_PI * gamma * r_eff * r_eff / e_star * (0.75 - M_SQRT1_2));
}

/// Overlap at which the cohesive force vanishes, delta_c < 0 (Eq. 5).
CLOD_HD double jkr_critical_overlap(double r_eff, double e_star, double gamma) {
  return jkr_overlap_of_radius(jkr_critical_radius(r_eff, e_star, gamma), r_eff, e_star, gamma);
}

/// delta_c = -kJkrCriticalGapFactor * (gamma^2 R* / E*^2)^(1/3), from Eq. 5-6 in closed form.
inline const double kJkrCriticalGapFactor = [] {
  const double k_pi = 4.5 * (0.75 - M_SQRT1_2) * M_PI;  // a_c^3 / (gamma R*^2 / E*)
  return std::sqrt(4.0 * M_PI) * std::pow(k_pi, 1.0 / 6.0) - std::pow(k_pi, 2.0 / 3.0);
}();

/// sqrt(a) on the stable branch. With s = sqrt(a), Eq. 4 is the depressed quartic
/// s^4 - p s - q = 0, p = R* sqrt(4 pi gamma / E*), q = R* delta (valid for delta >= delta_min).
/// Ferrari: with m the largest root of the resolvent cubic m^3 + q m - p^2/8 = 0, the largest
/// root is s = (sqrt(2m) + sqrt(2p/sqrt(2m) - 2m)) / 2. One Newton step polishes it.
CLOD_HD double jkr_sqrt_contact_radius(double p, double q) {
  const double half_r = p * p / 16.0;  // half of the cubic's constant term p^2/8
  const double q3 = q / 3.0;
  const double disc = half_r * half_r + q3 * q3 * q3;
  double m;
  if (disc >= 0.0) {
    const double u = cbrt_positive(half_r + std::sqrt(disc));
    m = u - q3 / u;
  } else {  // q < 0: three real roots, take the largest (trigonometric form)
    const double r = std::sqrt(-q3);
    m = 2.0 * r * std::cos(std::acos(half_r / (r * r * r)) / 3.0);
  }
  const double w = std::sqrt(2.0 * m);
  double s = 0.5 * (w + std::sqrt(std::fmax(2.0 * p / w - 2.0 * m, 0.0)));
  const double slope = 4.0 * s * s * s - p;
  if (slope > 0.0) s -= (s * s * s * s - p * s - q) / slope;
  return s;
}

/// One Halley step for the root of f = s^4 - p s - q from s:
///   h = 2 f f' / (2 f'^2 - f f''),   f' = 4 s^3 - p,  f'' = 12 s^2.
/// The error it leaves is of order (K h)^2 h, K = f''/(2 f') = 6 s^2 / f' (cubic convergence),
/// so the step has settled the root when K |h| <= 1e-4 and |h| <= 1e-5 s: an error below 1e-13 s.
/// Valid only where f' > 0 (the stable branch). No branches: the batched law
/// (contact_batch.hpp) takes its steps with it too, several contacts at once.
struct JkrHalleyStep {
  double root;   ///< s - h
  bool valid;    ///< f'(s) > 0
  bool settled;  ///< valid, and the error bound above holds
};
CLOD_HD JkrHalleyStep jkr_halley_step(double s, double p, double q) {
  const double s2 = s * s;
  const double slope = 4.0 * s2 * s - p;
  const double f = s2 * s2 - p * s - q;
  const double step = 2.0 * f * slope / (2.0 * slope * slope - 12.0 * f * s2);
  const double root = s - step;
  const double size = std::fabs(step);
  const bool valid = slope > 0.0;
  // Bitwise &, not &&: no branches.
  const bool settled = valid & (size <= 1e-5 * root) & (6.0 * s2 * size <= 1e-4 * slope);
  return {root, valid, settled};
}

/// The same root by Halley's method from a nearby start (the previous step's root): a few
/// multiplications and one division a step instead of the closed form's cube root and square
/// roots. Returns -1 when it does not settle in three steps or leaves the stable branch; the
/// caller then uses the closed form. From the previous step's root one step settles a contact
/// that barely moves and two one that moves, where Newton's method (quadratic) needs more, each
/// with its division.
CLOD_HD double jkr_refine_sqrt_contact_radius(double s, double p, double q) {
  for (int k = 0; k < 3; ++k) {
    const JkrHalleyStep step = jkr_halley_step(s, p, q);
    if (!step.valid) return -1.0;
    s = step.root;
    if (step.settled) return s;
  }
  return -1.0;
}

/// Contact radius a >= 0 on the stable branch for an overlap delta >= delta_min.
CLOD_HD double jkr_contact_radius(double overlap, double r_eff, double e_star, double gamma) {
  const double s =
      jkr_sqrt_contact_radius(r_eff * std::sqrt(4.0 * M_PI * gamma / e_star), r_eff * overlap);
  return s * s;
}

}  // namespace clod
