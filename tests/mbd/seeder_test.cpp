// The seeder layout against its closed forms (rolling radius, tip depth at the bottom, entry
// and exit symmetric about the bottom time, the tip's slip velocity there), the mounted meshes
// where the layout says, and the MJCF model: it loads, its driven wheel carries the punch along
// the layout's path, and the jaw's hinge, spring and stop behave as specified.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "geometry/shapes.hpp"
#include "geometry/triangle_mesh.hpp"
#include "holeform/seeder.hpp"
#include "mbd/coupling.hpp"
#include "support/two_body.hpp"

namespace clod {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 rotate_about_y(double deg, const Vec3& v) {
  return rotate(from_axis_angle({0, 1, 0}, deg * kPi / 180.0), v);
}

TEST(SeederLayout, TipReachesTheInsertionDepthAtTheBottomTime) {
  SeederParams p;
  const SeederLayout l = layout_seeder(p, 0.05, {0.12, 0.04, 0.05});
  EXPECT_NEAR(l.rolling_radius, p.tip_radius - p.insertion_depth, 1e-15);
  EXPECT_NEAR(l.omega, p.forward_speed / l.rolling_radius, 1e-12);
  const Vec3 tip = punch_tip(p, l, 0, p.bottom_time);
  EXPECT_NEAR(tip.z, 0.05 - p.insertion_depth, 1e-12);
  EXPECT_NEAR(tip.x, 0.12, 1e-12) << "under the axle, at the hole centre";
  // The lowest point: a little earlier or later the tip is higher.
  EXPECT_GT(punch_tip(p, l, 0, p.bottom_time - 1e-3).z, tip.z);
  EXPECT_GT(punch_tip(p, l, 0, p.bottom_time + 1e-3).z, tip.z);
  // Entry and exit where the tip crosses the surface, symmetric about the bottom.
  EXPECT_NEAR(punch_tip(p, l, 0, l.enter_time).z, 0.05, 1e-9);
  EXPECT_NEAR(punch_tip(p, l, 0, l.exit_time).z, 0.05, 1e-9);
  EXPECT_NEAR(p.bottom_time - l.enter_time, l.exit_time - p.bottom_time, 1e-9);
  // Closed form for a circle of radius R_tip rolling at R_roll: cos(w t) = R_roll / R_tip.
  EXPECT_NEAR(l.omega * (l.exit_time - p.bottom_time), std::acos(l.rolling_radius / p.tip_radius),
              1e-9);
  // At the bottom the tip slides backwards through the soil at v (1 - R_tip / R_roll).
  const double h = 1e-6;
  const double vx =
      (punch_tip(p, l, 0, p.bottom_time + h).x - punch_tip(p, l, 0, p.bottom_time - h).x) / (2 * h);
  EXPECT_NEAR(vx, p.forward_speed * (1.0 - p.tip_radius / l.rolling_radius), 1e-6);
  EXPECT_NEAR(l.start_time, l.enter_time - p.lead_time, 1e-12);
}

TEST(SeederLayout, MountedPunchTipIsWhereTheLayoutSays) {
  SeederParams p;
  const SeederLayout l = layout_seeder(p, 0.05, {0.12, 0.04, 0.05});
  const MountPlacement m = punch_mount(p, l, 0);
  const Vec3 tip = rotate_about_y(m.angle_deg, {0, 0, -p.punch_length}) + m.translation;
  EXPECT_LT(norm(tip - punch_tip(p, l, 0, l.start_time)), 1e-12);
  // The jaw's hinge sits on the punch's +x root edge, clearance beside it.
  const MountPlacement j = jaw_mount(p, l, 0);
  const Vec3 edge =
      rotate_about_y(m.angle_deg, {0.5 * p.punch_width + p.jaw.clearance, 0, 0}) + m.translation;
  EXPECT_LT(norm(edge - j.translation), 1e-12);
  EXPECT_THROW(layout_seeder(
                   [] {
                     SeederParams q;
                     q.insertion_depth = 0.08;  // deeper than the 74 mm punch
                     return q;
                   }(),
                   0.05, {}),
               std::invalid_argument);
}

/// The seeder of `p` over a 50 mm bed as a MuJoCo model, its wheel driven along the layout.
MujocoMechanism driven_seeder(const SeederParams& p, const SeederLayout& l,
                              const std::string& file_name) {
  const std::filesystem::path file = std::filesystem::path(testing::TempDir()) / file_name;
  std::ofstream(file) << seeder_mjcf(p, l);
  return MujocoMechanism(file.string(), {0, 0, -9.81},
                         {{"travel", p.forward_speed, 0.0}, {"spin", l.omega, 0.0}});
}

TEST(SeederModel, MjcfDrivesThePunchAlongTheLayoutAndHoldsTheJawShut) {
  SeederParams p;
  const SeederLayout l = layout_seeder(p, 0.05, {0.12, 0.04, 0.05});
  MujocoMechanism mbd = driven_seeder(p, l, "seeder.xml");
  // The wheel's motion carries the punch tip (a wheel-fixed point) along punch_tip().
  const int wheel = mbd.body("wheel");
  const Pose start = mbd.body_pose(wheel);
  const Vec3 tip0 = punch_tip(p, l, 0, l.start_time);
  const Vec3 tip_local = rotate(conjugate(start.orientation), tip0 - start.position);
  const int jaw = mbd.joint("jaw0_hinge");
  double worst = 0.0, widest = 0.0;
  for (int k = 1; k <= 40; ++k) {
    mbd.advance(0.01);
    const Pose now = mbd.body_pose(wheel);
    const Vec3 tip = now.position + rotate(now.orientation, tip_local);
    worst = std::max(worst, norm(tip - punch_tip(p, l, 0, l.start_time + 0.01 * k)));
    widest = std::max(widest, std::fabs(mbd.joint_state(jaw).position));
  }
  EXPECT_LT(worst, 1e-6) << "driven joints follow the prescription";
  // Gravity and the wheel's rotation alone do not beat the 0.01 N m pre-tension.
  EXPECT_LT(widest, 0.01);
}

/// Largest jaw angle (rad) over the pass, in the air (no soil), at this pre-tension.
double widest_in_the_air(double pretension) {
  SeederParams p;
  p.jaw.pretension = pretension;
  const SeederLayout l = layout_seeder(p, 0.05, {0.12, 0.04, 0.05});
  MujocoMechanism mbd = driven_seeder(p, l, "seeder_air.xml");
  const int jaw = mbd.joint("jaw0_hinge");
  double widest = 0.0;
  for (double t = l.start_time; t < l.end_time; t += 0.002) {
    mbd.advance(0.002);
    widest = std::max(widest, std::fabs(mbd.joint_state(jaw).position));
  }
  return widest;
}

TEST(SeederModel, TheJawStaysShutInTheAirAboveAMeasuredPretension) {
  // The lower bound of docs/holeform.md's pre-tension: below it, the jaw's own weight and the
  // wheel's turn open it by more than the metrics' 1 deg before any soil acts. Found by
  // bisection; a jaw that opened at the default, or one that stayed shut without a spring,
  // would fail.
  const double open = 1.0 * kPi / 180.0;
  double shut_at = 0.02, opens_at = 0.0;
  ASSERT_LT(widest_in_the_air(shut_at), open);
  ASSERT_GT(widest_in_the_air(opens_at), open);
  while (shut_at - opens_at > 1e-4) {
    const double mid = 0.5 * (shut_at + opens_at);
    (widest_in_the_air(mid) < open ? shut_at : opens_at) = mid;
  }
  std::printf("[ measured ] the jaw stays shut in the air from %.4f N m\n", shut_at);
  EXPECT_NEAR(shut_at, 0.0030, 0.0003) << "the bound docs/holeform.md states";
  EXPECT_LT(shut_at, JawParams{}.pretension);
}

}  // namespace
}  // namespace clod
