#pragma once
// Mindlin no-slip tangential spring with Coulomb limit (EDEM's Hertz-Mindlin (no slip)).
//   S_t = 8 G* a,   F_t = -S_t xi - eta_t v_t,   |F_t| <= F_crit
// xi is the tangential displacement accumulated over the contact's life; each step it is first
// rotated into the current tangent plane (magnitude kept), then advanced by v_t dt. When the
// trial force exceeds the Coulomb limit the force is scaled to it and xi is reset so that the
// spring holds exactly the limited force (the contact slides).
// Mindlin (1949), J. Appl. Mech. 16, 259; Di Renzo & Di Maio (2004), Chem. Eng. Sci. 59, 525.
#include "math/vec3.hpp"

namespace clod {

/// Rotate a history vector into the tangent plane of the unit normal n, keeping its length.
CLOD_HD Vec3 rotate_into_tangent_plane(const Vec3& history, const Vec3& n) {
  const double before = norm2(history);
  if (before == 0.0) return history;
  Vec3 projected = history - dot(history, n) * n;
  const double after = norm2(projected);
  if (after == 0.0) return Vec3{};
  return projected * std::sqrt(before / after);
}

/// Tangential stiffness S_t = 8 G* a (N/m).
CLOD_HD double tangential_stiffness(double g_star, double contact_radius) {
  return 8.0 * g_star * contact_radius;
}

/// Advances the tangential spring `xi` (already rotated into the tangent plane) by v_t dt and
/// returns the tangential force on particle i.
CLOD_HD Vec3 mindlin_tangential_force(Vec3& xi, const Vec3& v_t, double dt, double stiffness,
                                      double damping, double critical_force) {
  xi += dt * v_t;
  Vec3 force = -stiffness * xi - damping * v_t;
  const double magnitude2 = norm2(force);
  if (magnitude2 > critical_force * critical_force) {
    force *= critical_force / std::sqrt(magnitude2);
    // Sliding: the slider carries the force, and the spring is set to hold exactly the limit.
    // (Leaving it at limit-minus-damping, as LAMMPS does, stores a spring of the wrong sign when
    // damping exceeds the limit, which then pushes along the slip as the stiffness grows.)
    xi = stiffness > 0.0 ? -force / stiffness : Vec3{};
  }
  return force;
}

}  // namespace clod
