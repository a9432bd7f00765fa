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

/// Half a kick of a particle's spin under its other torques and a dry rolling resistance of
/// magnitude `resistance` (N m: the sum of mu_r |F_n| R_i over its contacts), integrated
/// implicitly: the resistance opposes the spin the particle ends the kick with, and may stop it
/// but never reverse it. Applied explicitly, along the spin it starts with, the same torque makes
/// a particle that should stand still chatter by resistance * h / I per half kick; with the
/// study's soil (mu_r = 0.26, JKR load 12 pi gamma R* = 25 weights) that is about 2.5 rad/s, and
/// it keeps a pile creeping (docs/contact-law.md, "Rolling resistance that can hold").
///   omega' = omega + h/I tau;  omega_new = omega' * max(0, 1 - (h/I) resistance / |omega'|)
CLOD_HD Vec3 spin_kick_with_dry_rolling(const Vec3& omega, const Vec3& torque, double resistance,
                                        double half_dt_over_inertia) {
  const Vec3 trial = omega + half_dt_over_inertia * torque;
  const double drop = half_dt_over_inertia * resistance;
  if (drop <= 0.0) return trial;
  const double spin = norm(trial);
  return spin <= drop ? Vec3{} : trial * (1.0 - drop / spin);
}

/// Rolling torque from one contact on a particle spinning about the unit axis `spin_axis`
/// (omega/|omega|, or zero without spin).
CLOD_HD Vec3 constant_rolling_torque_about(const Vec3& spin_axis, double rolling_friction,
                                           double normal_load, double arm) {
  return -(rolling_friction * normal_load * arm) * spin_axis;
}
/// Rolling torque on a particle of angular velocity `omega` from one contact.
CLOD_HD Vec3 constant_rolling_torque(const Vec3& omega, double rolling_friction, double normal_load,
                                     double arm) {
  return constant_rolling_torque_about(normalized_or_zero(omega), rolling_friction, normal_load,
                                       arm);
}

}  // namespace clod
