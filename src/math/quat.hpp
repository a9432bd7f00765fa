#pragma once
// Quat: unit quaternions for orientations and rotations. Plain aggregate, Hamilton convention
// (i² = j² = k² = ijk = −1), w first; a rotation by angle θ about unit axis n is
//   q = (cos θ/2, sin θ/2 · n),   v' = q v q*.
// q and −q are the same rotation. Composition: (a * b) rotates by b first, then by a.
#include <cmath>

#include "math/hd.hpp"
#include "math/vec3.hpp"

namespace clod {

struct Quat {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;  ///< identity by default
};

/// Hamilton product: rotate(a * b, v) == rotate(a, rotate(b, v)).
CLOD_HD Quat operator*(const Quat& a, const Quat& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
CLOD_HD Quat multiply(const Quat& a, const Quat& b) {
  return a * b;
}

CLOD_HD bool operator==(const Quat& a, const Quat& b) {
  return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
}

/// q* = (w, −v): the inverse rotation of a unit quaternion.
CLOD_HD Quat conjugate(const Quat& q) {
  return {q.w, -q.x, -q.y, -q.z};
}

CLOD_HD double norm(const Quat& q) {
  return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}

/// q / |q|; the zero quaternion becomes the identity (no NaN from 0/0).
CLOD_HD Quat normalized(const Quat& q) {
  const double n = norm(q);
  if (!(n > 0.0)) return Quat{};
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

/// Rotation by `angle` (rad, right-handed) about `axis` (any length; zero axis gives identity).
CLOD_HD Quat from_axis_angle(const Vec3& axis, double angle) {
  const Vec3 n = normalized_or_zero(axis);
  if (n == Vec3{}) return Quat{};
  const double s = std::sin(0.5 * angle);
  return {std::cos(0.5 * angle), s * n.x, s * n.y, s * n.z};
}

/// v' = q v q* for unit q, expanded without building the product (u = vector part of q):
///   v' = v + 2w (u × v) + 2 u × (u × v).
CLOD_HD Vec3 rotate(const Quat& q, const Vec3& v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}

/// Rows of the rotation matrix R of unit q, so that R v == rotate(q, v):
///   R = [[1−2(y²+z²), 2(xy−wz), 2(xz+wy)], [2(xy+wz), 1−2(x²+z²), 2(yz−wx)],
///        [2(xz−wy), 2(yz+wx), 1−2(x²+y²)]].
struct RotationRows {
  Vec3 r0, r1, r2;
};
CLOD_HD RotationRows to_matrix(const Quat& q) {
  const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  return {{1.0 - 2.0 * (yy + zz), 2.0 * (xy - wz), 2.0 * (xz + wy)},
          {2.0 * (xy + wz), 1.0 - 2.0 * (xx + zz), 2.0 * (yz - wx)},
          {2.0 * (xz - wy), 2.0 * (yz + wx), 1.0 - 2.0 * (xx + yy)}};
}

/// Unit quaternion of a rotation matrix (rows), Shepperd's method: take the largest of
/// 4w², 4x², 4y², 4z² (from the trace and the diagonal) as the pivot, so the division is
/// never by a small number. Returns w ≥ 0 when w is the pivot.
CLOD_HD Quat from_matrix(const RotationRows& m) {
  const double trace = m.r0.x + m.r1.y + m.r2.z;
  Quat q;
  if (trace >= m.r0.x && trace >= m.r1.y && trace >= m.r2.z) {
    const double s = 2.0 * std::sqrt(1.0 + trace);  // s = 4w
    q = {0.25 * s, (m.r2.y - m.r1.z) / s, (m.r0.z - m.r2.x) / s, (m.r1.x - m.r0.y) / s};
  } else if (m.r0.x >= m.r1.y && m.r0.x >= m.r2.z) {
    const double s = 2.0 * std::sqrt(1.0 + m.r0.x - m.r1.y - m.r2.z);  // s = 4x
    q = {(m.r2.y - m.r1.z) / s, 0.25 * s, (m.r0.y + m.r1.x) / s, (m.r0.z + m.r2.x) / s};
  } else if (m.r1.y >= m.r2.z) {
    const double s = 2.0 * std::sqrt(1.0 + m.r1.y - m.r0.x - m.r2.z);  // s = 4y
    q = {(m.r0.z - m.r2.x) / s, (m.r0.y + m.r1.x) / s, 0.25 * s, (m.r1.z + m.r2.y) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m.r2.z - m.r0.x - m.r1.y);  // s = 4z
    q = {(m.r1.x - m.r0.y) / s, (m.r0.z + m.r2.x) / s, (m.r1.z + m.r2.y) / s, 0.25 * s};
  }
  return normalized(q);
}

}  // namespace clod
