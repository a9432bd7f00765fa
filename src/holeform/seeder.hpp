#pragma once
// The hole seeder of the study's Section 2.9 as a mechanism: a carriage moving forward at v,
// a wheel rolling on it (omega = (1 + slip) v / R_roll about the axle), one or more fixed punches
// on the wheel and, on each, a movable jaw on a hinge with a pre-tensioned torsional spring,
// a damper and an opening stop. This file computes the layout (where everything is, when the
// punch enters and leaves the soil) and writes the MJCF model; docs/holeform.md gives the
// defaults and where they come from.
//
// Frame: x forward, z up, the axle along y. Times are on the study's clock (its 0.44 s and
// 0.6 s events); the simulation starts just before the punch reaches the soil, at start_time,
// so the DEM does not spend steps on a punch in the air.
#include <string>
#include <vector>

#include "geometry/mass_properties.hpp"
#include "math/quat.hpp"
#include "math/vec3.hpp"

namespace clod {

/// How the moving jaw is modelled (docs/holeform.md, "The jaw"):
/// - plate: a plate with a heel hanging beside the punch's +x face, a part of our own design;
/// - half: the study's "dynamic hole-forming device", the +x half of the punch itself (a
///   duckbill half), cut off at the plane x = split and hinged to the fixed half at the root
///   (or its −x half: side).
enum class JawModel { plate, half };
/// Which half of the punch is the jaw (model half), and so where the punch is cut:
/// - trailing: the +x half, cut by the plane x = split, hinged on an axis along y: the jaw
///   opens backwards, in the wheel's plane;
/// - leading: the −x half of the same cut, which carries the soil-contact face (the bionic's
///   claw contour); it opens forwards;
/// - lateral: the +y half, cut by the plane y = split (across the travel, so that each half
///   keeps the whole claw contour), hinged on an axis along x: the jaw opens sideways. The
///   punches are symmetric in y, so the −y half would do the same.
enum class JawSide { trailing, leading, lateral };

struct JawParams {
  JawModel model = JawModel::plate;
  JawSide side = JawSide::trailing;  ///< half: which half moves
  /// half: where the cut goes through the punch, punch frame (m): its x (trailing, leading) or
  /// its y (lateral)
  double split = 0.0;
  /// half: how far below the root the hinge lies on the cut, along the punch axis (m); 0 = at
  /// the root. Soil on the jaw's outer face above a lower hinge turns it open.
  double hinge_depth = 0.0;
  double wall = 0.0015;       ///< half: sheet thickness for its mass and inertia (m); 0 = solid
  double length = 0.045;      ///< plate: hinge to heel, along the punch (m)
  double thickness = 0.002;   ///< m
  double heel = 0.012;        ///< how far the heel sticks out from the plate (m)
  double clearance = 0.0005;  ///< gap between the punch's +x face and the jaw (m)
  double stiffness = 0.02;    ///< torsional spring (N m/rad)
  double pretension = 0.007;  ///< spring torque holding the closed jaw on its stop (N m)
  double damping = 5e-4;      ///< N m s/rad
  /// rad: 20 deg, as docs/holeform.md gives it (was 0.35 rad, 20.05 deg)
  double opening_limit = 20.0 * 3.14159265358979323846 / 180.0;
  double density = 7800;  ///< kg/m^3, for its mass and inertia
};

struct SeederParams {
  double tip_radius = 0.30;       ///< distance of the punch tip from the axle (m)
  double insertion_depth = 0.04;  ///< depth of the tip below the surface at the bottom (m)
  double forward_speed = 0.8;     ///< m/s
  double slip = 0.0;              ///< omega = (1 + slip) v / R_roll
  double bottom_time = 0.44;      ///< when the punch passes its lowest point (s, study clock)
  double inclination = 86.0 * 3.14159265358979323846 / 180.0;  ///< punch axis to tangent (rad)
  int punches = 1;                                             ///< evenly spaced around the wheel
  double lead_time = 0.01;          ///< start this long before the tip reaches the soil (s)
  double after_exit = 0.04;         ///< run on this long after the tip leaves the soil (s)
  double wheel_mass = 5.0;          ///< kg (driven: it only matters for the model's record)
  double coupling_interval = 1e-4;  ///< s
  double mbd_time_step = 2e-5;      ///< MuJoCo's step (s)
  // The punch (the study's 74 x 36.3 x 30 mm for all three devices).
  double punch_length = 0.074, punch_width = 0.0363, punch_thickness = 0.030;
  JawParams jaw;
};

/// Where the seeder is and when things happen, for one bed.
struct SeederLayout {
  double root_radius = 0.0;     ///< axle to punch root centre (m)
  double rolling_radius = 0.0;  ///< axle height above the surface (m)
  double omega = 0.0;           ///< rad/s about +y
  double surface = 0.0;         ///< bed surface height (m)
  Vec3 hole_centre;             ///< where the axle is above at the bottom time, on the surface
  double enter_time = 0.0, exit_time = 0.0;  ///< tip below the surface in between (s)
  /// Any part of the punch below the surface in between (s): the tip's times unless set from
  /// punch_soil_contact.
  double contact_enter_time = 0.0, contact_exit_time = 0.0;
  double start_time = 0.0, end_time = 0.0;  ///< of the simulated span (s, study clock)
  Vec3 hub_at_start;
  double wheel_angle_at_start = 0.0;  ///< rad about +y; 0 = punch 0 straight down
};

/// Throws std::invalid_argument naming the parameter if the seeder cannot work (depth beyond
/// the punch length, a tip radius inside the root, ...).
SeederLayout layout_seeder(const SeederParams& p, double surface, const Vec3& hole_centre);

/// The punch tip of punch k at time t (study clock), world frame.
Vec3 punch_tip(const SeederParams& p, const SeederLayout& l, int k, double t);

/// A punch-frame point of punch k at time t (study clock), world frame. punch_tip is the
/// point (0, 0, −punch_length).
Vec3 punch_point(const SeederParams& p, const SeederLayout& l, int k, double t, const Vec3& q);

/// When any of `points` (punch-frame points of punch 0: its mesh's vertices) first comes below
/// the surface, and when the last leaves it. The layout's own times follow the axis point at
/// the tip; a punch whose lowest point lies off the axis (the bionic's claw tip at one edge, a
/// frustum's rim) meets the soil before it and leaves after it. Requires the points to reach
/// the surface at the bottom time.
struct SoilContact {
  double enter = 0.0, exit = 0.0;  ///< s, study clock
};
SoilContact punch_soil_contact(const SeederParams& p, const SeederLayout& l,
                               const std::vector<Vec3>& points);

/// Sets the simulated span to [start, end] (study clock), moving the hub and wheel angle at the
/// start with it: so that several devices, or a punch wider than its axis, share one span.
void set_span(const SeederParams& p, SeederLayout& l, double start, double end);

/// Rigid placement of a punch-frame point of punch k at the start (world frame): rotation
/// about +y by angle_deg, then the translation.
struct MountPlacement {
  double angle_deg = 0.0;
  Vec3 translation;
};
MountPlacement punch_mount(const SeederParams& p, const SeederLayout& l, int k);
MountPlacement jaw_mount(const SeederParams& p, const SeederLayout& l, int k);

/// The hinge of the jaw in the punch frame: beside the +x face for the plate, on the cut at the
/// root for the half.
Vec3 jaw_hinge_in_punch(const SeederParams& p);

/// The MJCF model: bodies carriage, wheel, jaw0..jawN-1; joints travel, spin (driven),
/// jaw0_hinge.. (opening positive). Meshes bind: punchK -> wheel, jawK -> jawK. The jaw's mass
/// properties are `jaw_inertia` (in the jaw frame: hinge at the origin, punch axes) when given,
/// else the plate's from its two boxes.
std::string seeder_mjcf(const SeederParams& p, const SeederLayout& l,
                        const MassProperties* jaw_inertia = nullptr);

}  // namespace clod
