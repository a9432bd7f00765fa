// Prescribed motions against their closed forms: positions, orientations and the velocity of
// material points (as the finite difference of positions), start and stop times.
#include "motion/prescribed_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace clod {
namespace {

/// World position at time t of the body point that sits at x0 at the start.
Vec3 point_at(const PrescribedMotion& m, double t, const Vec3& x0) {
  const Pose p = m.pose_at(t, {});
  return p.position + rotate(p.orientation, x0);
}

void expect_velocity_matches_finite_difference(const PrescribedMotion& m, double t,
                                               const Vec3& x0) {
  const double h = 1e-6;
  const Vec3 fd = (point_at(m, t + h, x0) - point_at(m, t - h, x0)) / (2 * h);
  const Vec3 v = m.velocity_at(t, {}).at(point_at(m, t, x0));
  EXPECT_NEAR(norm(v - fd), 0.0, 1e-6 * (1.0 + norm(fd))) << "t = " << t;
}

TEST(PrescribedMotion, TranslationWithStartAndStop) {
  PrescribedMotion m;
  m.kind = PrescribedMotion::Kind::kTranslation;
  m.velocity = {0.5, 0, -0.1};
  m.start_time = 0.1;
  m.stop_time = 0.3;
  EXPECT_EQ(point_at(m, 0.05, {1, 2, 3}), (Vec3{1, 2, 3}));
  EXPECT_NEAR(norm(point_at(m, 0.2, {1, 2, 3}) - Vec3{1.05, 2, 2.99}), 0.0, 1e-15);
  EXPECT_NEAR(norm(point_at(m, 1.0, {1, 2, 3}) - Vec3{1.1, 2, 2.98}), 0.0, 1e-15);
  EXPECT_EQ(m.velocity_at(0.5, {}).linear, Vec3{});
  expect_velocity_matches_finite_difference(m, 0.2, {1, 2, 3});
}

TEST(PrescribedMotion, RotationAboutAnAxisThroughAPoint) {
  PrescribedMotion m;
  m.kind = PrescribedMotion::Kind::kRotation;
  m.axis = {0, 0, 1};
  m.pivot = {1, 0, 0};
  m.angular_speed = M_PI;  // half a turn per second
  const Vec3 x = point_at(m, 1.0, {2, 0, 0.5});
  EXPECT_NEAR(norm(x - Vec3{0, 0, 0.5}), 0.0, 1e-12);  // (2,0) turned by pi about (1,0)
  expect_velocity_matches_finite_difference(m, 0.3, {2, 0.4, 0.5});
}

TEST(PrescribedMotion, RollingWheelDoesNotSlipAtTheContact) {
  // Hub at height R moving along +x; the rim point touching the floor must be at rest.
  const double r = 0.2, v = 0.8;
  const PrescribedMotion m = rolling_wheel({v, 0, 0}, {0, 1, 0}, {0, 0, r}, r);
  EXPECT_NEAR(std::fabs(m.angular_speed), v / r, 1e-12);
  for (double t : {0.0, 0.37, 1.3}) {
    const Vec3 hub = Vec3{v * t, 0, r};
    const Vec3 contact = hub - Vec3{0, 0, r};
    EXPECT_NEAR(norm(m.velocity_at(t, {}).at(contact)), 0.0, 1e-12);
    // The rim's top moves at twice the hub speed.
    EXPECT_NEAR(m.velocity_at(t, {}).at(hub + Vec3{0, 0, r}).x, 2 * v, 1e-12);
  }
  expect_velocity_matches_finite_difference(m, 0.37, {0.05, 0.01, 0.03});
  // After one revolution's travel the wheel has turned once: a rim point is back on top.
  const double period = 2 * M_PI * r / v;
  const Vec3 top = point_at(m, period, {0, 0, 2 * r});
  EXPECT_NEAR(norm(top - Vec3{v * period, 0, 2 * r}), 0.0, 1e-9);
}

TEST(PrescribedMotion, TableInterpolatesPositionsAndOrientations) {
  PrescribedMotion m;
  m.kind = PrescribedMotion::Kind::kTable;
  m.table = {{0.0, {0, 0, 0}, {}}, {1.0, {1, 0, 0}, from_axis_angle({0, 0, 1}, M_PI / 2)}};
  const Pose half = m.pose_at(0.5, {});
  EXPECT_NEAR(norm(half.position - Vec3{0.5, 0, 0}), 0.0, 1e-15);
  EXPECT_NEAR(norm(rotate(half.orientation, {1, 0, 0}) - Vec3{std::sqrt(0.5), std::sqrt(0.5), 0}),
              0.0, 1e-12);
  expect_velocity_matches_finite_difference(m, 0.5, {0.3, 0.2, 0.1});
  EXPECT_EQ(m.pose_at(2.0, {}).position, (Vec3{1, 0, 0}));
}

}  // namespace
}  // namespace clod
