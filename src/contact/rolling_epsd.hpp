#pragma once
// Elastic-plastic spring-dashpot rolling resistance ("type C" in Ai, Chen, Rotter & Ooi 2011,
// Powder Technol. 206, 269; LIGGGHTS `epsd2`-like), suited to static piles because the torque
// goes to zero with the relative rotation instead of chattering:
//   k_r = 2.25 S_n mu_r^2 R*^2,  M^k += -k_r w_r dt (w_r in the tangent plane), |M^k| <= mu_r R*
//   |F_n| M^d = -eta_r 2 sqrt(I_r k_r) w_r while the spring is below the limit, 0 at the limit I_r
//   = 1 / (1/(I_i + m_i R_i^2) + 1/(I_j + m_j R_j^2))    (moments about the contact point)
#include <cmath>

#include "math/vec3.hpp"

namespace clod {

/// Advances the rolling spring `spring_torque` (already rotated into the tangent plane) by the
/// relative rolling velocity and returns the rolling torque on particle i (particle j gets minus).
CLOD_HD Vec3 epsd_rolling_torque(Vec3& spring_torque, const Vec3& omega_roll, double dt,
                                 double stiffness, double damping_ratio, double inertia,
                                 double limit) {
  spring_torque -= (stiffness * dt) * omega_roll;
  const double magnitude = norm(spring_torque);
  if (magnitude >= limit) {
    spring_torque *= magnitude > 0.0 ? limit / magnitude : 0.0;
    return spring_torque;
  }
  const double damping = damping_ratio * 2.0 * std::sqrt(inertia * stiffness);
  // The dashpot never takes the total beyond the plastic limit (it would at the first step of
  // a fast-rolling contact, when the spring is still zero).
  Vec3 torque = spring_torque - damping * omega_roll;
  const double total = norm(torque);
  if (total > limit) torque *= limit / total;
  return torque;
}

}  // namespace clod
