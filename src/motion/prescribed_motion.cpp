#include "motion/prescribed_motion.hpp"

#include <algorithm>
#include <cmath>

namespace clod {

namespace {

/// Spherical linear interpolation between unit quaternions (shortest arc).
Quat slerp(Quat a, Quat b, double s) {
  double c = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  if (c < 0.0) {
    b = {-b.w, -b.x, -b.y, -b.z};
    c = -c;
  }
  if (c > 0.9995) {  // nearly equal: linear blend is exact to round-off
    return normalized(Quat{a.w + s * (b.w - a.w), a.x + s * (b.x - a.x), a.y + s * (b.y - a.y),
                           a.z + s * (b.z - a.z)});
  }
  const double theta = std::acos(c);
  const double wa = std::sin((1.0 - s) * theta) / std::sin(theta);
  const double wb = std::sin(s * theta) / std::sin(theta);
  return {wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z};
}

double active_time(const PrescribedMotion& m, double t) {
  return std::clamp(t, m.start_time, m.stop_time) - m.start_time;
}

bool moving(const PrescribedMotion& m, double t) {
  return t >= m.start_time && t < m.stop_time;
}

}  // namespace

Pose PrescribedMotion::pose_at(double t, const Pose& initial) const {
  const double tau = active_time(*this, t);
  switch (kind) {
    case Kind::kFixed:
      return initial;
    case Kind::kTranslation:
      return {initial.position + tau * velocity, initial.orientation};
    case Kind::kRotation:
    case Kind::kTranslationRotation:
    case Kind::kRollingWheel: {
      const Vec3 shift = kind == Kind::kRotation ? Vec3{} : tau * velocity;
      const Quat turn = from_axis_angle(axis, angular_speed * tau);
      return {pivot + shift + rotate(turn, initial.position - pivot),
              normalized(turn * initial.orientation)};
    }
    case Kind::kTable: {
      if (table.empty()) return initial;
      if (t <= table.front().time) return {table.front().position, table.front().orientation};
      if (t >= table.back().time) return {table.back().position, table.back().orientation};
      const auto next =
          std::upper_bound(table.begin(), table.end(), t,
                           [](double v, const MotionKeyframe& k) { return v < k.time; });
      const MotionKeyframe& b = *next;
      const MotionKeyframe& a = *(next - 1);
      const double s = (t - a.time) / (b.time - a.time);
      return {a.position + s * (b.position - a.position), slerp(a.orientation, b.orientation, s)};
    }
  }
  return initial;
}

BodyVelocity PrescribedMotion::velocity_at(double t, const Pose& initial) const {
  const Vec3 origin = pose_at(t, initial).position;
  if (kind == Kind::kFixed) return {{}, {}, origin};
  if (kind == Kind::kTable) {
    if (table.size() < 2 || t < table.front().time || t >= table.back().time)
      return {{}, {}, origin};
    const auto next =
        std::upper_bound(table.begin(), table.end(), t,
                         [](double v, const MotionKeyframe& k) { return v < k.time; });
    const MotionKeyframe& b = *next;
    const MotionKeyframe& a = *(next - 1);
    const double dt = b.time - a.time;
    // Relative rotation a -> b as axis * angle / dt.
    Quat r = normalized(b.orientation * conjugate(a.orientation));
    if (r.w < 0.0) r = {-r.w, -r.x, -r.y, -r.z};
    const double sin_half = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
    const double angle = 2.0 * std::atan2(sin_half, r.w);
    const Vec3 w = sin_half > 0.0 ? (angle / (sin_half * dt)) * Vec3{r.x, r.y, r.z} : Vec3{};
    return {(b.position - a.position) / dt, w, origin};
  }
  if (!moving(*this, t)) return {{}, {}, origin};
  const Vec3 linear = kind == Kind::kRotation ? Vec3{} : velocity;
  const Vec3 angular = kind == Kind::kTranslation ? Vec3{} : angular_speed * axis;
  const Vec3 point = kind == Kind::kTranslation ? origin : pivot + active_time(*this, t) * linear;
  return {linear, angular, point};
}

PrescribedMotion rolling_wheel(const Vec3& velocity, const Vec3& axle, const Vec3& hub,
                               double radius, double slip, double start_time) {
  PrescribedMotion m;
  m.kind = PrescribedMotion::Kind::kRollingWheel;
  m.velocity = velocity;
  m.axis = normalized_or_zero(axle);
  m.pivot = hub;
  m.wheel_radius = radius;
  m.slip = slip;
  m.start_time = start_time;
  // Rolling on a floor below the hub: the rim point under the hub must move backwards relative
  // to the hub at |v|: w x (-R e_z) = -v  =>  sign chosen so that w = axis * angular_speed does it.
  const Vec3 down{0, 0, -radius};
  const Vec3 rim_velocity = cross(m.axis, down);  // for unit angular speed
  const double along = dot(rim_velocity, velocity);
  const double speed = norm(velocity);
  m.angular_speed = (along < 0.0 ? 1.0 : -1.0) * (1.0 + slip) * speed / radius;
  return m;
}

}  // namespace clod
