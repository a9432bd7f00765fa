// Quat: rotations, composition, inverse, and the matrix conversions.
#include "math/quat.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace clod {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expect_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

Quat random_unit_quat(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return normalized(Quat{g(rng), g(rng), g(rng), g(rng)});
}

TEST(Quat, AxisAngleRotatesRightHanded) {
  const Quat q = from_axis_angle({0, 0, 2}, 0.5 * kPi);  // axis length does not matter
  expect_near(rotate(q, {1, 0, 0}), {0, 1, 0}, 1e-15);
  expect_near(rotate(q, {0, 1, 0}), {-1, 0, 0}, 1e-15);
  expect_near(rotate(q, {0, 0, 1}), {0, 0, 1}, 1e-15);
  const Quat about_y = from_axis_angle({0, 1, 0}, 0.5 * kPi);
  expect_near(rotate(about_y, {0, 0, 1}), {1, 0, 0}, 1e-15);  // z → x about +y
}

TEST(Quat, ZeroAxisAndZeroQuaternionGiveIdentity) {
  EXPECT_EQ(from_axis_angle({0, 0, 0}, 1.0), Quat{});
  EXPECT_EQ(normalized(Quat{0, 0, 0, 0}), Quat{});
}

TEST(Quat, ProductComposesAndConjugateInverts) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    const Quat a = random_unit_quat(rng), b = random_unit_quat(rng);
    const Vec3 v{u(rng), u(rng), u(rng)};
    expect_near(rotate(a * b, v), rotate(a, rotate(b, v)), 1e-14);
    expect_near(rotate(multiply(a, b), v), rotate(a, rotate(b, v)), 1e-14);
    expect_near(rotate(conjugate(a), rotate(a, v)), v, 1e-14);
    EXPECT_NEAR(norm(rotate(a, v)), norm(v), 1e-14);
    EXPECT_NEAR(norm(a * b), 1.0, 1e-14);
  }
}

TEST(Quat, RotationAnglesAddAboutOneAxis) {
  const Vec3 axis{1, 2, 3};
  const Quat q = from_axis_angle(axis, 0.3) * from_axis_angle(axis, 0.4);
  const Quat r = from_axis_angle(axis, 0.7);
  EXPECT_NEAR(q.w, r.w, 1e-15);
  EXPECT_NEAR(q.x, r.x, 1e-15);
  EXPECT_NEAR(q.y, r.y, 1e-15);
  EXPECT_NEAR(q.z, r.z, 1e-15);
}

TEST(Quat, MatrixMatchesRotateAndRoundTrips) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  // Random orientations plus half turns about each axis, which take the other pivots of
  // Shepperd's method (w ≈ 0).
  std::vector<Quat> qs{from_axis_angle({1, 0, 0}, kPi), from_axis_angle({0, 1, 0}, kPi),
                       from_axis_angle({0, 0, 1}, kPi), from_axis_angle({1, 1, 0}, 3.1)};
  for (int i = 0; i < 100; ++i) qs.push_back(random_unit_quat(rng));
  for (const Quat& q : qs) {
    const RotationRows m = to_matrix(q);
    const Vec3 v{u(rng), u(rng), u(rng)};
    expect_near({dot(m.r0, v), dot(m.r1, v), dot(m.r2, v)}, rotate(q, v), 1e-14);
    const Quat back = from_matrix(m);
    const double sign = back.w * q.w + back.x * q.x + back.y * q.y + back.z * q.z < 0 ? -1 : 1;
    EXPECT_NEAR(sign * back.w, q.w, 1e-13);
    EXPECT_NEAR(sign * back.x, q.x, 1e-13);
    EXPECT_NEAR(sign * back.y, q.y, 1e-13);
    EXPECT_NEAR(sign * back.z, q.z, 1e-13);
  }
}

}  // namespace
}  // namespace clod
