#pragma once
// Viscous damping tuned to a coefficient of restitution, EDEM's Hertz-Mindlin convention:
//   beta = ln e / sqrt(ln^2 e + pi^2)
//   F_n^d = -2 sqrt(5/6) beta sqrt(S_n m*) v_n,   F_t^d = -2 sqrt(5/6) beta sqrt(S_t m*) v_t
// Tsuji, Tanaka & Ishida (1992), Powder Technol. 71, 239; EDEM Theory Reference Guide.
// The damped normal force is NOT clamped at zero: at the end of a contact it may turn slightly
// attractive. Clamping it would raise the measured restitution (e = 0.2 comes out near 0.33);
// left as is, the measured e equals the input (tests/validation/restitution_test.cpp).
#include <cmath>

#include "math/hd.hpp"

namespace clod {

/// Damping ratio beta from the coefficient of restitution e in (0, 1]; beta <= 0.
inline double beta_from_restitution(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double ln_e = std::log(restitution);
  return ln_e / std::sqrt(ln_e * ln_e + M_PI * M_PI);
}

/// Damping coefficient (N s/m, >= 0) for stiffness S (normal or tangential) and effective mass m*.
CLOD_HD double damping_coefficient(double beta, double stiffness, double m_eff) {
  // 2 sqrt(5/6) = 1.8257418583505538
  return -1.8257418583505538 * beta * std::sqrt(stiffness * m_eff);
}

}  // namespace clod
