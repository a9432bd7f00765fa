#pragma once
// Hertz normal contact of elastic spheres.
//   F_n = 4/3 E* sqrt(R*) delta^(3/2),   S_n = dF_n/d delta = 2 E* a,   a = sqrt(R* delta)
// Hertz (1882); K. L. Johnson, Contact Mechanics (1985), Section 4.2. EDEM Theory Reference Guide.
#include <cmath>

#include "math/hd.hpp"

namespace clod {

/// Contact radius of a Hertzian contact (m).
CLOD_HD double hertz_contact_radius(double r_eff, double overlap) {
  return std::sqrt(r_eff * overlap);
}

/// Elastic normal force (N, repulsive > 0) for an overlap > 0, given the contact radius a.
CLOD_HD double hertz_force(double e_star, double r_eff, double contact_radius) {
  // 4/3 E* sqrt(R*) delta^1.5 written through a = sqrt(R* delta): 4/3 E* a^3 / R*.
  return 4.0 / 3.0 * e_star * contact_radius * contact_radius * contact_radius / r_eff;
}

/// Normal contact stiffness S_n = 2 E* a (N/m); also the stiffness the damping is scaled with.
CLOD_HD double normal_stiffness(double e_star, double contact_radius) {
  return 2.0 * e_star * contact_radius;
}

}  // namespace clod
