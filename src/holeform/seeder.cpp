#include "holeform/seeder.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace clod {

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 rotate_y(double angle, const Vec3& v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}

void require(bool ok, const char* name, double value, const char* what) {
  if (!ok) {
    throw std::invalid_argument(std::string("seeder.") + name + " = " + std::to_string(value) +
                                ": " + what);
  }
}

/// Punch frame -> wheel frame at wheel angle 0: the study's inclination, root on the rim.
double mount_angle(const SeederParams& p) {
  return 0.5 * kPi - p.inclination;
}

/// Tip of punch 0 in the wheel frame.
Vec3 tip_in_wheel(const SeederParams& p, double root_radius) {
  return rotate_y(mount_angle(p), {0, 0, -p.punch_length}) + Vec3{0, 0, -root_radius};
}

double wheel_angle(const SeederParams& p, const SeederLayout& l, double t) {
  const Vec3 tip = tip_in_wheel(p, l.root_radius);
  const double tip_down = -std::atan(-tip.x / -tip.z);  // turns the tip straight down
  return l.omega * (t - p.bottom_time) + tip_down;
}

Vec3 hub_at(const SeederParams& p, const SeederLayout& l, double t) {
  return {l.hole_centre.x + p.forward_speed * (t - p.bottom_time), l.hole_centre.y,
          l.surface + l.rolling_radius};
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}
std::string vec(const Vec3& v) {
  return num(v.x) + " " + num(v.y) + " " + num(v.z);
}
std::string quat_y(double angle) {
  return num(std::cos(0.5 * angle)) + " 0 " + num(std::sin(0.5 * angle)) + " 0";
}

// When depth(t) (> 0: in the soil at the bottom time) last becomes positive before the
// bottom time and first stops being so after it: sampled every 2 mrad of wheel rotation from
// the bottom outwards, then bisected to round-off.
template <class Depth>
SoilContact soil_crossings(const SeederParams& p, const SeederLayout& l, const Depth& depth) {
  const double step = 0.002 / l.omega;
  const auto crossing = [&](double direction) {
    double inside = p.bottom_time, outside = p.bottom_time;
    while (depth(outside) > 0.0) {
      inside = outside;
      outside += direction * step;
    }
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (inside + outside);
      (depth(mid) > 0.0 ? inside : outside) = mid;
    }
    return 0.5 * (inside + outside);
  };
  return {crossing(-1.0), crossing(+1.0)};
}

}  // namespace

SeederLayout layout_seeder(const SeederParams& p, double surface, const Vec3& hole_centre) {
  require(p.tip_radius > 0.0, "tip_radius", p.tip_radius, "must be > 0 (m)");
  require(p.punch_length > 0.0, "punch_length", p.punch_length, "must be > 0 (m)");
  require(p.insertion_depth > 0.0 && p.insertion_depth < p.punch_length, "insertion_depth",
          p.insertion_depth, "must lie between 0 and the punch length (the root stays out)");
  require(p.forward_speed > 0.0, "forward_speed", p.forward_speed, "must be > 0 (m/s)");
  require(p.slip > -1.0, "slip", p.slip, "must exceed -1");
  require(p.inclination > 0.0 && p.inclination < kPi, "inclination", p.inclination,
          "must lie in (0, 180) deg");
  require(p.punches >= 1, "punches", p.punches, "must be >= 1");
  require(p.coupling_interval > 0.0, "coupling_interval", p.coupling_interval, "must be > 0 (s)");
  require(p.mbd_time_step > 0.0, "mbd_time_step", p.mbd_time_step, "must be > 0 (s)");
  const double lc = p.punch_length * std::cos(p.inclination);
  const double ls = p.punch_length * std::sin(p.inclination);
  require(p.tip_radius > std::fabs(lc) + p.punch_length, "tip_radius", p.tip_radius,
          "must exceed the punch length by a root radius (m)");
  SeederLayout l;
  l.root_radius = -ls + std::sqrt(p.tip_radius * p.tip_radius - lc * lc);
  l.rolling_radius = p.tip_radius - p.insertion_depth;
  l.omega = (1.0 + p.slip) * p.forward_speed / l.rolling_radius;
  l.surface = surface;
  l.hole_centre = {hole_centre.x, hole_centre.y, surface};
  // Entry and exit: the tip crosses the surface.
  const SoilContact tip =
      soil_crossings(p, l, [&](double t) { return surface - punch_tip(p, l, 0, t).z; });
  l.enter_time = l.contact_enter_time = tip.enter;
  l.exit_time = l.contact_exit_time = tip.exit;
  set_span(p, l, std::max(0.0, l.enter_time - p.lead_time), l.exit_time + p.after_exit);
  return l;
}

void set_span(const SeederParams& p, SeederLayout& l, double start, double end) {
  l.start_time = start;
  l.end_time = end;
  l.hub_at_start = hub_at(p, l, l.start_time);
  l.wheel_angle_at_start = wheel_angle(p, l, l.start_time);
}

Vec3 punch_point(const SeederParams& p, const SeederLayout& l, int k, double t, const Vec3& q) {
  const double a = wheel_angle(p, l, t) + 2.0 * kPi * k / p.punches;
  const Vec3 in_wheel = rotate_y(mount_angle(p), q) + Vec3{0, 0, -l.root_radius};
  return hub_at(p, l, t) + rotate_y(a, in_wheel);
}

Vec3 punch_tip(const SeederParams& p, const SeederLayout& l, int k, double t) {
  return punch_point(p, l, k, t, {0, 0, -p.punch_length});
}

SoilContact punch_soil_contact(const SeederParams& p, const SeederLayout& l,
                               const std::vector<Vec3>& points) {
  if (points.empty()) return {l.enter_time, l.exit_time};
  return soil_crossings(p, l, [&](double t) {
    double depth = -1e300;
    for (const Vec3& q : points) depth = std::max(depth, l.surface - punch_point(p, l, 0, t, q).z);
    return depth;
  });
}

MountPlacement punch_mount(const SeederParams& p, const SeederLayout& l, int k) {
  const double a = l.wheel_angle_at_start + 2.0 * kPi * k / p.punches;
  return {(mount_angle(p) + a) * 180.0 / kPi, l.hub_at_start + rotate_y(a, {0, 0, -l.root_radius})};
}

Vec3 jaw_hinge_in_punch(const SeederParams& p) {
  if (p.jaw.model == JawModel::half) {
    if (p.jaw.side == JawSide::lateral) return {0, p.jaw.split, -p.jaw.hinge_depth};
    return {p.jaw.split, 0, -p.jaw.hinge_depth};
  }
  return {0.5 * p.punch_width + p.jaw.clearance, 0, 0};
}

MountPlacement jaw_mount(const SeederParams& p, const SeederLayout& l, int k) {
  const double a = l.wheel_angle_at_start + 2.0 * kPi * k / p.punches;
  const Vec3 hinge_in_punch = jaw_hinge_in_punch(p);
  const Vec3 hinge_in_wheel = rotate_y(mount_angle(p), hinge_in_punch) + Vec3{0, 0, -l.root_radius};
  return {(mount_angle(p) + a) * 180.0 / kPi, l.hub_at_start + rotate_y(a, hinge_in_wheel)};
}

namespace {

// The plate jaw's mass properties from its two boxes (plate and heel), in the jaw frame.
MassProperties plate_jaw_inertia(const SeederParams& p) {
  const JawParams& j = p.jaw;
  const double w = p.punch_thickness, t = j.thickness, e = j.heel, len = j.length;
  struct Box {
    double m;
    Vec3 c, size;
  };
  const Box boxes[2] = {{j.density * t * w * len, {0.5 * t, 0, -0.5 * len}, {t, w, len}},
                        {j.density * e * w * t, {t + 0.5 * e, 0, -len + 0.5 * t}, {e, w, t}}};
  const double mass = boxes[0].m + boxes[1].m;
  const Vec3 com = (boxes[0].m * boxes[0].c + boxes[1].m * boxes[1].c) * (1.0 / mass);
  double ixx = 0, iyy = 0, izz = 0, ixz = 0;
  for (const Box& b : boxes) {
    const Vec3 d = b.c - com;
    const Vec3& s = b.size;
    ixx += b.m * (s.y * s.y + s.z * s.z) / 12.0 + b.m * (d.y * d.y + d.z * d.z);
    iyy += b.m * (s.x * s.x + s.z * s.z) / 12.0 + b.m * (d.x * d.x + d.z * d.z);
    izz += b.m * (s.x * s.x + s.y * s.y) / 12.0 + b.m * (d.x * d.x + d.y * d.y);
    ixz -= b.m * d.x * d.z;
  }
  MassProperties m;
  m.mass = mass;
  m.centre = com;
  m.ixx = ixx;
  m.iyy = iyy;
  m.izz = izz;
  m.ixz = ixz;
  return m;
}

}  // namespace

std::string seeder_mjcf(const SeederParams& p, const SeederLayout& l,
                        const MassProperties* jaw_inertia) {
  const JawParams& j = p.jaw;
  const MassProperties jaw = jaw_inertia ? *jaw_inertia : plate_jaw_inertia(p);
  const double wheel_inertia = 0.5 * p.wheel_mass * l.root_radius * l.root_radius;
  std::string x;
  x += "<mujoco model=\"clod hole seeder\">\n";
  x += "  <!-- Written by clod holeform: carriage (travel, driven), wheel (spin, driven) with\n";
  x += "       the fixed punches, and per punch a jaw on a pre-tensioned hinge. Opening is a\n";
  x += "       positive jaw angle; the spring's rest angle lies below the stop at 0, which\n";
  x += "       gives the pre-tension. MuJoCo collisions are off: the DEM handles contact. -->\n";
  x += "  <compiler angle=\"radian\"/>\n";
  x += "  <option timestep=\"" + num(p.mbd_time_step) + "\" integrator=\"Euler\"/>\n";
  x += "  <default><geom contype=\"0\" conaffinity=\"0\"/></default>\n";
  x += "  <worldbody>\n";
  x += "    <body name=\"carriage\" pos=\"" + vec(l.hub_at_start) + "\">\n";
  x += "      <joint name=\"travel\" type=\"slide\" axis=\"1 0 0\"/>\n";
  x += "      <inertial pos=\"0 0 0\" mass=\"10\" diaginertia=\"0.1 0.1 0.1\"/>\n";
  x += "      <body name=\"wheel\" quat=\"" + quat_y(l.wheel_angle_at_start) + "\">\n";
  x += "        <joint name=\"spin\" type=\"hinge\" axis=\"0 1 0\"/>\n";
  x += "        <inertial pos=\"0 0 0\" mass=\"" + num(p.wheel_mass) + "\" diaginertia=\"" +
       num(0.5 * wheel_inertia) + " " + num(wheel_inertia) + " " + num(0.5 * wheel_inertia) +
       "\"/>\n";
  for (int k = 0; k < p.punches; ++k) {
    const double a = 2.0 * kPi * k / p.punches;
    const Vec3 hinge =
        rotate_y(a, rotate_y(mount_angle(p), jaw_hinge_in_punch(p)) + Vec3{0, 0, -l.root_radius});
    const std::string n = "jaw" + std::to_string(k);
    x += "        <body name=\"" + n + "\" pos=\"" + vec(hinge) + "\" quat=\"" +
         quat_y(a + mount_angle(p)) + "\">\n";
    // Opening turns the jaw's tip away from the punch: towards +x for the plate and the trailing
    // half (about −y), towards −x for the leading half (about +y), towards +y for the lateral
    // half (about +x: the tip lies below the hinge, at −z).
    const char* axis = "0 -1 0";
    if (j.model == JawModel::half && j.side == JawSide::leading) axis = "0 1 0";
    if (j.model == JawModel::half && j.side == JawSide::lateral) axis = "1 0 0";
    x += "          <joint name=\"" + n + "_hinge\" type=\"hinge\" axis=\"" + axis +
         "\" stiffness=\"" + num(j.stiffness) + "\" springref=\"" +
         num(-j.pretension / j.stiffness) + "\" damping=\"" + num(j.damping) +
         "\" limited=\"true\" range=\"0 " + num(j.opening_limit) + "\" solreflimit=\"" +
         num(std::max(5e-4, 4.0 * p.mbd_time_step)) + " 1\"/>\n";
    x += "          <inertial pos=\"" + vec(jaw.centre) + "\" mass=\"" + num(jaw.mass) +
         "\" fullinertia=\"" + num(jaw.ixx) + " " + num(jaw.iyy) + " " + num(jaw.izz) + " " +
         num(jaw.ixy) + " " + num(jaw.ixz) + " " + num(jaw.iyz) + "\"/>\n";
    x += "        </body>\n";
  }
  x += "      </body>\n    </body>\n  </worldbody>\n</mujoco>\n";
  return x;
}

}  // namespace clod
