#pragma once
// Constant directional torque rolling resistance ("type A" in Ai, Chen, Rotter & Ooi 2011,
// Powder Technol. 206, 269):
//   EDEM:      tau_i = -mu_r |F_n| R_i  w_i / |w_i|        (each particle's own angular velocity,
//                                                           R_i = centre-to-contact distance)
//   LIGGGHTS:  tau_i = -mu_r |F_n| R*   w_r / |w_r|, w_r = w_i - w_j,  tau_j = -tau_i
// The torque has constant magnitude while the particle turns; it flips with the sign of w, so a
// particle at rest under no other torque oscillates by mu_r |F_n| R dt / I per step at most.
#include "math/vec3.hpp"

namespace clod {

/// Rolling torque on a particle of angular velocity `omega` from one contact.
CLOD_HD Vec3 constant_rolling_torque(const Vec3& omega, double rolling_friction, double normal_load,
                                     double arm) {
  return -(rolling_friction * normal_load * arm) * normalized_or_zero(omega);
}

}  // namespace clod
