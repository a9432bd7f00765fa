#pragma once
// An infinite plane wall: particles live on the side its unit normal points to.
#include "math/vec3.hpp"

namespace clod {

struct PlaneWall {
  Vec3 point;        ///< any point of the plane (m)
  Vec3 normal;       ///< unit normal pointing into the particles' side
  int material = 0;  ///< index into the material table
  int group = 0;     ///< which scene wall entry it came from (a box makes six planes)
  Vec3 velocity;     ///< surface velocity (m/s), for moving or conveyor walls

  /// Signed distance of x from the plane, positive on the particles' side.
  CLOD_HD double distance(const Vec3& x) const { return dot(x - point, normal); }
};

}  // namespace clod
