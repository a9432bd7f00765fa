#pragma once
// Vec3: the one small vector type of Clod. Plain aggregate, no invariants.
#include <cmath>

#include "math/hd.hpp"

namespace clod {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;

  CLOD_HD double& operator[](int axis) { return axis == 0 ? x : (axis == 1 ? y : z); }
  CLOD_HD double operator[](int axis) const { return axis == 0 ? x : (axis == 1 ? y : z); }
  CLOD_HD Vec3& operator+=(const Vec3& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  CLOD_HD Vec3& operator-=(const Vec3& o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  CLOD_HD Vec3& operator*=(double s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
};

CLOD_HD Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
CLOD_HD Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
CLOD_HD Vec3 operator-(const Vec3& a) {
  return {-a.x, -a.y, -a.z};
}
CLOD_HD Vec3 operator*(double s, const Vec3& a) {
  return {s * a.x, s * a.y, s * a.z};
}
CLOD_HD Vec3 operator*(const Vec3& a, double s) {
  return {s * a.x, s * a.y, s * a.z};
}
CLOD_HD Vec3 operator/(const Vec3& a, double s) {
  return {a.x / s, a.y / s, a.z / s};
}
CLOD_HD bool operator==(const Vec3& a, const Vec3& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
CLOD_HD double dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
CLOD_HD Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
CLOD_HD double norm2(const Vec3& a) {
  return dot(a, a);
}
CLOD_HD double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}
/// Unit vector along a; the zero vector stays zero (no NaN from 0/0).
CLOD_HD Vec3 normalized_or_zero(const Vec3& a) {
  const double n = norm(a);
  return n > 0.0 ? a / n : Vec3{};
}

}  // namespace clod
