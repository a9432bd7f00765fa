#pragma once
// The state a contact carries from step to step. One fixed layout for every model (64 bytes,
// one cache line), so that history survives neighbour-list rebuilds as a plain copy.
#include "math/vec3.hpp"

namespace clod {

struct ContactHistory {
  Vec3 tangential;        ///< accumulated tangential displacement xi of i relative to j (m)
  Vec3 rolling;           ///< EPSD rolling spring torque on i (N m)
  double bonded = 0.0;    ///< 1 once the contact has formed (hysteretic JKR keeps it until delta_c)
  double jkr_root = 0.0;  ///< sqrt of the last JKR contact radius, to warm-start the next solve
};

/// Whether a contact carries nothing from step to step (never touched, or reset since).
CLOD_HD bool is_empty(const ContactHistory& h) {
  return h.tangential.x == 0.0 && h.tangential.y == 0.0 && h.tangential.z == 0.0 &&
         h.rolling.x == 0.0 && h.rolling.y == 0.0 && h.rolling.z == 0.0 && h.bonded == 0.0 &&
         h.jkr_root == 0.0;
}

/// The same contact seen from the other particle: vectors change sign, flags do not.
CLOD_HD ContactHistory swapped(const ContactHistory& h) {
  return {-h.tangential, -h.rolling, h.bonded, h.jkr_root};
}

}  // namespace clod
