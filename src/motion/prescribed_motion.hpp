#pragma once
// Prescribed rigid motion of a tool: where its body frame is at time t, and how fast it moves.
//   translation:   origin(t) = origin0 + v (t - t0)
//   rotation:      about an axis through `pivot` (which itself translates with v) at rate w
//   rolling wheel: translation at v plus rotation at w = |v| / R (no slip) or a given slip
//   table:         (time, position, orientation) rows, linear / spherical-linear interpolation
// Before `start_time` the body rests at its initial pose; after `stop_time` it rests where it
// stopped. Velocities are the exact derivatives of the pose (piecewise constant for tables).
#include <vector>

#include "math/quat.hpp"
#include "math/vec3.hpp"

namespace clod {

struct Pose {
  Vec3 position;     ///< body origin in the world (m)
  Quat orientation;  ///< body-to-world rotation
};

struct BodyVelocity {
  Vec3 linear;   ///< velocity of the world point `point` of the body (m/s)
  Vec3 angular;  ///< angular velocity (rad/s)
  Vec3 point;    ///< where `linear` is taken: the pivot for rotations, the origin otherwise
  /// Velocity of the body's material point at world position x.
  Vec3 at(const Vec3& x) const { return linear + cross(angular, x - point); }
};

struct MotionKeyframe {
  double time = 0.0;
  Vec3 position;
  Quat orientation;
};

struct PrescribedMotion {
  enum class Kind { kFixed, kTranslation, kRotation, kTranslationRotation, kRollingWheel, kTable };
  Kind kind = Kind::kFixed;
  Vec3 velocity;                      ///< m/s (translation, rolling)
  Vec3 axis{0, 0, 1};                 ///< unit rotation axis (rotation, rolling: the axle)
  Vec3 pivot;                         ///< a point of the axis at t = start_time (m)
  double angular_speed = 0.0;         ///< rad/s about `axis` (right-handed); rolling: derived
  double wheel_radius = 0.0;          ///< m (rolling)
  double slip = 0.0;                  ///< rolling: w = (1 + slip) |v| / R
  double start_time = 0.0;            ///< s
  double stop_time = 1e300;           ///< s
  std::vector<MotionKeyframe> table;  ///< sorted by time (table)

  /// Pose at time t of a body whose pose at start_time is `initial`.
  Pose pose_at(double t, const Pose& initial) const;
  /// Velocity at time t (zero outside [start_time, stop_time]) of a body whose pose at
  /// start_time is `initial`.
  BodyVelocity velocity_at(double t, const Pose& initial) const;
};

/// Makes a rolling-wheel motion: the axle moves at `velocity`; the wheel turns about `axle`
/// through `hub` so that its rim at distance `radius` below the hub does not slip (for slip 0).
PrescribedMotion rolling_wheel(const Vec3& velocity, const Vec3& axle, const Vec3& hub,
                               double radius, double slip = 0.0, double start_time = 0.0);

}  // namespace clod
