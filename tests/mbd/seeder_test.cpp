// The seeder layout against its closed forms (rolling radius, tip depth at the bottom, entry
// and exit symmetric about the bottom time, the tip's slip velocity there), the mounted meshes
// where the layout says, and the MJCF model: it loads, its driven wheel carries the punch along
// the layout's path, and the jaw's hinge, spring and stop behave as specified.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "geometry/punch_spec.hpp"
#include "geometry/shapes.hpp"
#include "geometry/triangle_mesh.hpp"
#include "holeform/duckbill.hpp"
#include "holeform/seeder.hpp"
#include "mbd/coupling.hpp"
#include "support/scratch_path.hpp"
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
                              const std::string& file_name,
                              const MassProperties* jaw_inertia = nullptr) {
  const std::filesystem::path file = test::scratch_path(file_name);
  std::ofstream(file) << seeder_mjcf(p, l, jaw_inertia);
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

/// Largest jaw angle (rad) over the pass, in the air (no soil), at this pre-tension: the plate
/// jaw, or with `halves` the duckbill half of that punch.
double widest_in_the_air(double pretension, const DuckbillHalves* halves = nullptr,
                         JawSide side = JawSide::trailing, double hinge_depth = 0.0) {
  SeederParams p;
  p.jaw.pretension = pretension;
  if (halves) p.jaw.model = JawModel::half;
  p.jaw.side = side;
  p.jaw.hinge_depth = hinge_depth;
  const SeederLayout l = layout_seeder(p, 0.05, {0.12, 0.04, 0.05});
  MujocoMechanism mbd = driven_seeder(p, l, "seeder_air.xml", halves ? &halves->inertia : nullptr);
  const int jaw = mbd.joint("jaw0_hinge");
  double widest = 0.0;
  for (double t = l.start_time; t < l.end_time; t += 0.002) {
    mbd.advance(0.002);
    widest = std::max(widest, std::fabs(mbd.joint_state(jaw).position));
  }
  return widest;
}

/// The pre-tension (N m, to 1e-4) from which the jaw stays within the metrics' 1 deg over the
/// pass in the air, by bisection.
double air_bound(const DuckbillHalves* halves = nullptr, JawSide side = JawSide::trailing,
                 double hinge_depth = 0.0) {
  const double open = 1.0 * kPi / 180.0;
  double shut_at = 0.03, opens_at = 0.0;
  EXPECT_LT(widest_in_the_air(shut_at, halves, side, hinge_depth), open);
  if (widest_in_the_air(opens_at, halves, side, hinge_depth) < open) return 0.0;  // no spring
  while (shut_at - opens_at > 1e-4) {
    const double mid = 0.5 * (shut_at + opens_at);
    (widest_in_the_air(mid, halves, side, hinge_depth) < open ? shut_at : opens_at) = mid;
  }
  return shut_at;
}

TEST(SeederModel, TheJawStaysShutInTheAirAboveAMeasuredPretension) {
  // The lower bound of docs/holeform.md's pre-tension: below it, the jaw's own weight and the
  // wheel's turn open it by more than the metrics' 1 deg before any soil acts. Found by
  // bisection; a jaw that opened at the default, or one that stayed shut without a spring,
  // would fail.
  const double shut_at = air_bound();
  std::printf("[ measured ] the jaw stays shut in the air from %.4f N m\n", shut_at);
  EXPECT_NEAR(shut_at, 0.0030, 0.0003) << "the bound docs/holeform.md states";
  EXPECT_LT(shut_at, JawParams{}.pretension);
}

TEST(SeederModel, TheDuckbillHalfIsHingedAtTheRootOnTheCutAndWeighsItsSheet) {
  SeederParams p;
  p.jaw.model = JawModel::half;
  const SeederLayout l = layout_seeder(p, 0.05, {0.12, 0.04, 0.05});
  const MountPlacement m = punch_mount(p, l, 0);
  EXPECT_LT(norm(jaw_mount(p, l, 0).translation - m.translation), 1e-12)
      << "the hinge is the root centre when the cut is on the axis";
  // The square's +x half as a 1.5 mm steel sheet: all its faces but the cut, which is the
  // 30 mm wide prism section down to the 6 mm pyramid tip and that tip's triangle.
  PunchSpec spec;
  spec.kind = PunchKind::square;
  spec.size() = {p.punch_length, p.punch_width, p.punch_thickness};
  const TriangleMesh punch = make_punch(spec);
  const DuckbillHalves d = split_duckbill(punch, p);
  const double tip = SquarePunchParams{}.tip_length;
  const double cut_area =
      p.punch_thickness * (p.punch_length - tip) + 0.5 * p.punch_thickness * tip;
  const double outer_area = surface_area(d.jaw) - cut_area;
  EXPECT_NEAR(d.inertia.mass, 7800 * 0.0015 * outer_area, 1e-3 * d.inertia.mass);
  // Its centre lies beyond the hinge towards +x and below it, so the soil's upward push on its
  // bottom opens it (a positive torque about the opening axis −y).
  EXPECT_GT(d.inertia.centre.x, 0.0);
  EXPECT_LT(d.inertia.centre.z, -0.3 * p.punch_length);
  EXPECT_NEAR(signed_volume(d.fixed) + signed_volume(d.jaw), signed_volume(punch),
              1e-9 * signed_volume(punch));
}

TEST(SeederModel, ALowerHingeMovesTheJawFrameAndItsMountDownTheCut) {
  // seeder.jaw.hinge_depth puts the duckbill's hinge on the cut, that far below the root along
  // the punch axis. The jaw frame's origin is the hinge, so the same half lies 30 mm higher in
  // it, its mass is the same, and its centre is 30 mm nearer the hinge's height; the MJCF body
  // sits 30 mm further down the mounted punch. A hinge below the tip is refused.
  SeederParams at_root;
  at_root.jaw.model = JawModel::half;
  SeederParams lower = at_root;
  lower.jaw.hinge_depth = 0.030;
  PunchSpec spec;
  spec.kind = PunchKind::cone;
  spec.size() = {at_root.punch_length, at_root.punch_width, at_root.punch_thickness};
  const TriangleMesh punch = make_punch(spec);
  const DuckbillHalves a = split_duckbill(punch, at_root), b = split_duckbill(punch, lower);
  ASSERT_EQ(a.jaw.vertices.size(), b.jaw.vertices.size());
  for (std::size_t v = 0; v < a.jaw.vertices.size(); ++v) {
    EXPECT_LT(norm(b.jaw.vertices[v] - (a.jaw.vertices[v] + Vec3{0, 0, 0.030})), 1e-12);
  }
  EXPECT_NEAR(b.inertia.mass, a.inertia.mass, 1e-12);
  EXPECT_NEAR(b.inertia.centre.z - a.inertia.centre.z, 0.030, 1e-9);
  // Part of the half now lies above its hinge: soil pushing on that part's outer face turns it
  // open, where below the hinge it presses it shut.
  EXPECT_GT(bounding_box(b.jaw).max.z, 0.029);
  const SeederLayout l = layout_seeder(lower, 0.05, {0.12, 0.04, 0.05});
  const Vec3 down = jaw_mount(lower, l, 0).translation - jaw_mount(at_root, l, 0).translation;
  EXPECT_NEAR(norm(down), 0.030, 1e-12);
  const Vec3 tip_dir = punch_tip(lower, l, 0, l.start_time) - punch_mount(lower, l, 0).translation;
  EXPECT_NEAR(dot(down, tip_dir) / (norm(down) * norm(tip_dir)), 1.0, 1e-3)
      << "the hinge moves down the punch, towards its tip";
  SeederParams below_tip = at_root;
  below_tip.jaw.hinge_depth = 0.080;
  try {
    split_duckbill(punch, below_tip);
    ADD_FAILURE() << "a hinge 80 mm below the root of a 74 mm punch was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("seeder.jaw.hinge_depth"), std::string::npos) << e.what();
  }
}

TEST(SeederModel, TheLateralHalfIsCutAcrossTheTravelAndHingedAlongIt) {
  // seeder.jaw.side: lateral cuts the punch by the plane y = split, so each half keeps the whole
  // of the bionic's claw contour (its x extent at every depth), and hinges the +y half on an
  // axis along x at (0, split, -hinge_depth), opening towards +y. The punches are symmetric in
  // y, so a cut on the axis halves the volume exactly.
  SeederParams p;
  p.jaw.model = JawModel::half;
  p.jaw.side = JawSide::lateral;
  for (PunchKind kind : {PunchKind::square, PunchKind::cone, PunchKind::bionic}) {
    PunchSpec spec;
    spec.kind = kind;
    spec.size() = {p.punch_length, p.punch_width, p.punch_thickness};
    const TriangleMesh punch = make_punch(spec);
    const DuckbillHalves d = split_duckbill(punch, p);
    const Aabb whole = bounding_box(punch), jaw = bounding_box(d.jaw),
               fixed = bounding_box(d.fixed);
    EXPECT_NEAR(jaw.min.y, 0.0, 1e-12) << punch_kind_name(kind);
    EXPECT_NEAR(jaw.max.y, whole.max.y, 1e-12) << punch_kind_name(kind);
    EXPECT_NEAR(fixed.max.y, 0.0, 1e-12) << punch_kind_name(kind);
    EXPECT_NEAR(jaw.min.x, whole.min.x, 1e-12) << punch_kind_name(kind) << ": the whole contour";
    EXPECT_NEAR(jaw.max.x, whole.max.x, 1e-12) << punch_kind_name(kind);
    EXPECT_NEAR(signed_volume(d.jaw), 0.5 * signed_volume(punch), 1e-9 * signed_volume(punch))
        << punch_kind_name(kind);
    EXPECT_GT(d.inertia.centre.y, 0.0) << punch_kind_name(kind);
  }
  p.jaw.split = 0.002;
  p.jaw.hinge_depth = 0.030;
  EXPECT_LT(norm(jaw_hinge_in_punch(p) - Vec3{0, 0.002, -0.030}), 1e-15);
  const SeederLayout l = layout_seeder(p, 0.05, {0.12, 0.04, 0.05});
  EXPECT_NE(seeder_mjcf(p, l).find("type=\"hinge\" axis=\"1 0 0\""), std::string::npos);
  // A cut beyond the punch's 30 mm thickness leaves no second half, and the error says so.
  p.jaw.split = 0.02;
  try {
    PunchSpec spec;
    spec.size() = {p.punch_length, p.punch_width, p.punch_thickness};
    split_duckbill(make_punch(spec), p);
    ADD_FAILURE() << "a lateral cut at y = 20 mm was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("thickness"), std::string::npos) << e.what();
  }
}

TEST(SeederModel, ALateralHalfOpensSidewaysUnderAnUpwardPushOnItsBottom) {
  // The soil that opens a lateral half pushes up on its lower faces, beside the hinge axis. In
  // the MJCF model a steady upward force on the jaw, at the bottom of the stroke, must turn it
  // open (positive angle) with its tip towards +y; a hinge axis of the other sign would press it
  // on its stop instead.
  SeederParams p;
  p.jaw.model = JawModel::half;
  p.jaw.side = JawSide::lateral;
  p.jaw.pretension = 0.0;
  PunchSpec spec;
  spec.kind = PunchKind::square;
  spec.size() = {p.punch_length, p.punch_width, p.punch_thickness};
  const DuckbillHalves d = split_duckbill(make_punch(spec), p);
  const SeederLayout l = layout_seeder(p, 0.05, {0.12, 0.04, 0.05});
  MujocoMechanism mbd = driven_seeder(p, l, "seeder_lateral.xml", &d.inertia);
  const int jaw_body = mbd.body("jaw0");
  const int hinge = mbd.joint("jaw0_hinge");
  const double bottom = p.bottom_time - l.start_time;
  mbd.advance(bottom - 0.004);
  const Pose before = mbd.body_pose(jaw_body);
  // 20 N up at the half's centre of mass (7 mm beside the hinge line): about 0.14 N m.
  mbd.set_body_wrench(jaw_body, {0, 0, 20.0}, {});
  const double span = 0.004;
  mbd.advance(span);
  const double torque = mbd.applied_joint_force(hinge);
  EXPECT_GT(torque, 0.1) << "what the metrics read as the soil's opening torque";
  // From rest on its stop, the jaw turns by torque / inertia * span^2 / 2 (its weight, 4 % of
  // the torque, and the spring's 0.02 N m/rad are left out of this estimate).
  const double angle = mbd.joint_state(hinge).position;
  EXPECT_NEAR(angle, 0.5 * torque / mbd.joint_inertia(hinge) * span * span, 0.1 * angle)
      << "the push opens the jaw";
  const Pose after = mbd.body_pose(jaw_body);
  const Vec3 tip_local{0, 0, -0.05};
  const Vec3 moved = rotate(after.orientation, tip_local) - rotate(before.orientation, tip_local);
  EXPECT_GT(moved.y, 0.0) << "towards +y, away from the fixed half";
}

TEST(SeederModel, EachDuckbillHalfStaysShutInTheAirAboveItsOwnMeasuredPretension) {
  // The duckbill half's centre lies below the hinge, so as the wheel turns the punch its weight
  // swings the jaw open on one side of the stroke: the air bound of docs/holeform.md's
  // threshold curves, per device and side. The bionic's trailing half, which ends halfway down
  // (the claw contour meets the cut at 37 mm) and so hangs close under its hinge, stays shut
  // without a spring. A half of another
  // weight, or one hinged elsewhere or opening the other way, would not give these.
  struct Case {
    PunchKind kind;
    JawSide side;
    double bound;
    double hinge_depth = 0.0;
  };
  const Case cases[] = {{PunchKind::square, JawSide::trailing, 0.0026},
                        {PunchKind::cone, JawSide::trailing, 0.0018},
                        {PunchKind::bionic, JawSide::trailing, 0.0},
                        {PunchKind::square, JawSide::leading, 0.0},
                        {PunchKind::cone, JawSide::leading, 0.0},
                        {PunchKind::bionic, JawSide::leading, 0.0},
                        // The lower hinges of docs/results/holeform-duckbill.md.
                        {PunchKind::square, JawSide::trailing, 0.0, 0.045},
                        {PunchKind::cone, JawSide::trailing, 0.0, 0.045},
                        {PunchKind::square, JawSide::leading, 0.0, 0.045},
                        {PunchKind::cone, JawSide::leading, 0.0, 0.045},
                        {PunchKind::bionic, JawSide::leading, 0.0, 0.045},
                        {PunchKind::square, JawSide::leading, 0.0, 0.060},
                        {PunchKind::cone, JawSide::leading, 0.0028, 0.060},
                        {PunchKind::bionic, JawSide::leading, 0.0, 0.060},
                        // The halves of the cut across the travel: their centre lies beside the
                        // hinge (+y), so weight and the wheel's turn press them shut.
                        {PunchKind::square, JawSide::lateral, 0.0},
                        {PunchKind::cone, JawSide::lateral, 0.0},
                        {PunchKind::bionic, JawSide::lateral, 0.0}};
  for (const Case& c : cases) {
    SeederParams p;
    p.jaw.model = JawModel::half;
    p.jaw.side = c.side;
    p.jaw.hinge_depth = c.hinge_depth;
    PunchSpec spec;
    spec.kind = c.kind;
    spec.size() = {p.punch_length, p.punch_width, p.punch_thickness};
    const DuckbillHalves d = split_duckbill(make_punch(spec), p);
    const double shut_at = air_bound(&d, c.side, c.hinge_depth);
    const char* side = c.side == JawSide::leading   ? "leading"
                       : c.side == JawSide::lateral ? "lateral"
                                                    : "trailing";
    std::printf(
        "[ measured ] %s %s half (%.1f g), hinge %.0f mm down: shut in the air from "
        "%.4f N m\n",
        punch_kind_name(c.kind), side, 1e3 * d.inertia.mass, 1e3 * c.hinge_depth, shut_at);
    EXPECT_NEAR(shut_at, c.bound, 0.0003)
        << punch_kind_name(c.kind) << " " << side << " hinge " << c.hinge_depth;
  }
}

}  // namespace
}  // namespace clod
