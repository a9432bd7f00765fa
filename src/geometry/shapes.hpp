#pragma once
// Generated meshes for the experiments of the reference study (docs/shapes.md has pictures):
// the steel plate, the soil bin, a cylinder, the repose-angle funnel, and the square, cone
// and bionic hole-forming punches. SI metres; each shape's frame is given with its function.
// Every closed shape passes check_closed_and_oriented; the funnel (and the bin with zero
// wall thickness) is an open surface that passes check_oriented_surface. Invalid parameters
// throw std::invalid_argument naming the parameter.
#include <optional>

#include "geometry/triangle_mesh.hpp"
#include "math/quat.hpp"
#include "math/vec3.hpp"

namespace clod {

/// Most triangles a generated shape may have (the divisions, segments, rings and stations are
/// checked against it before anything is allocated). The study's shapes have at most ~4,000;
/// ten million take about a gigabyte with the contact search's grid.
inline constexpr double kMaxShapeTriangles = 1e7;

// ---- plate -----------------------------------------------------------------------------------

struct PlateParams {
  double length = 0.30;      ///< along x (m)
  double width = 0.30;       ///< along y (m)
  double thickness = 0.005;  ///< along z (m)
  int divisions_length = 1;  ///< cells along x of every face (more: many small triangles)
  int divisions_width = 1;   ///< cells along y
};
/// A thin box: x ∈ [−L/2, L/2], y ∈ [−W/2, W/2], z ∈ [−thickness, 0], so the top face is the
/// plane z = 0. Top and bottom are grids of divisions_length × divisions_width cells of two
/// triangles, the side faces one cell high with the same divisions along their length (so
/// edges match); 4(nx ny + nx + ny) triangles.
TriangleMesh make_plate(const PlateParams& p = {});

// ---- soil bin (open-top box) -----------------------------------------------------------------

struct OpenBoxParams {
  double length = 0.600;          ///< inner length along x (m); the study's soil trough
  double width = 0.150;           ///< inner width along y (m)
  double height = 0.050;          ///< inner height along z (m), floor to rim
  double wall_thickness = 0.005;  ///< (m); 0 gives the open 5-face surface
};
/// The soil bin. The cavity (where the soil goes) is x ∈ [−L/2, L/2], y ∈ [−W/2, W/2],
/// z ∈ [0, H]: floor at z = 0, open at z = H.
/// wall_thickness > 0 (default): a closed thin-walled shell (a cup): outer box grown by the
///   thickness sideways and below, inner cavity faces, and a flat rim at z = H; 28 triangles,
///   volume (L+2t)(W+2t)(H+t) − L W H. Closed and oriented: normals point out of the walls,
///   i.e. into the cavity on the inner faces.
/// wall_thickness = 0: the five faces only (floor and four walls, 10 triangles), an open
///   surface whose normals point into the cavity (towards the soil); rim edges are open.
TriangleMesh make_open_box(const OpenBoxParams& p = {});

// ---- cylinder --------------------------------------------------------------------------------

struct CylinderParams {
  double radius = 0.050;  ///< (m)
  double height = 0.100;  ///< (m)
  int segments = 64;      ///< polygon sides, a multiple of 4 (≥ 8) so the mesh touches ±radius
};
/// Axis z, base at z = 0, top at z = height, centred on the axis. The side is the inscribed
/// regular polygon prism (vertices on the circle); caps are fans around a centre vertex.
/// 4 × segments triangles; volume (n/2) R² sin(2π/n) h, below πR²h by the relative
/// tessellation error 1 − sin(2π/n)/(2π/n) ≈ (2π/n)²/6 (1.6e-3 for n = 64).
TriangleMesh make_cylinder(const CylinderParams& p = {});

// ---- funnel ----------------------------------------------------------------------------------

struct FunnelParams {
  double top_diameter = 0.140;     ///< (m) the study's repose-angle funnel: 14.0 cm
  double bottom_diameter = 0.026;  ///< (m) outlet: 2.6 cm
  double height = 0.125;           ///< (m) 12.5 cm
  int segments = 64;               ///< around the axis, a multiple of 4 (≥ 8)
  int rings = 32;                  ///< bands along the height (keeps triangles compact)
};
/// A frustum with both ends open, zero wall thickness: axis z, outlet (bottom_diameter) at
/// z = 0, mouth (top_diameter) at z = height. An open surface (check_oriented_surface) whose
/// normals point towards the axis, i.e. into the funnel where the soil flows. Vertices on the
/// cones's true surface; 2 × segments × rings triangles.
TriangleMesh make_funnel(const FunnelParams& p = {});

// ---- hole-forming punches ------------------------------------------------------------------

/// Main dimensions shared by the three punches (study §2.8–2.9: 74 × 36.3 × 30 mm, the three
/// designs "essentially consistent").
struct PunchDimensions {
  double length = 0.074;     ///< root to tip, along −z (m): sets the hole depth
  double width = 0.0363;     ///< along x, in the wheel's plane (m)
  double thickness = 0.030;  ///< along y, the wheel's axle direction (m): sets the hole width
};

// All punches share one frame: the root (mounting) face is at z = 0, the tip at z = −length;
// x ∈ [−width/2, width/2] (in the wheel's plane, +x the direction of travel when mounted at the
// bottom of the wheel), y ∈ [−thickness/2, thickness/2] (the axle direction). The bounding box
// is exactly length × width × thickness. The inclination is not part of the mesh: see
// punch_on_wheel.

struct SquarePunchParams {
  PunchDimensions size;
  /// Length of the tapered tip (m), in [0, length]. The study's square device has "similar
  /// upper and lower widths" (§3.2), so the default tip is short: a 6 mm pyramid; 0 gives a
  /// flat end. The study gives no tip geometry; 6 mm is this code's assumption.
  double tip_length = 0.006;
  /// Width of the tip's flat end face along x (m), in [0, width]; its thickness is in
  /// proportion (thickness × tip_width / width). 0 (default): the tip is a point.
  double tip_width = 0.0;
};
/// Rectangular (width × thickness) prism from the root down to z = −(length − tip_length),
/// then a four-sided pyramid (frustum when tip_width > 0) to z = −length. Volume
/// W T (L − l) + W T l (1 + r + r²) / 3 with r = tip_width / W.
TriangleMesh make_square_punch(const SquarePunchParams& p = {});

struct ConePunchParams {
  PunchDimensions size;
  /// Length of the tapered part at the tip end (m), in (0, length]; the rest, from the root,
  /// is an elliptic cylinder. Unset (default): tapered over the whole length, whatever it is.
  std::optional<double> tip_length;
  /// Width of the tip along x (m), in [0, width]; the tip's thickness is in proportion
  /// (similar ellipses). The study's cone has "a larger upper width and smaller lower width"
  /// and less contact surface than the bionic (§3.2): the default is a frustum whose tip is a
  /// third of the root (12 mm × 9.9 mm), an assumption; 0 gives a pointed cone.
  double tip_width = 0.012;
  int segments = 64;  ///< around the axis, a multiple of 4 (≥ 8)
};
/// Elliptic frustum (a cone when tip_width = 0): root ellipse with semi-axes width/2 (x) and
/// thickness/2 (y) at z = 0, tip ellipse scaled by r = tip_width / width at z = −length; with
/// tip_length < length an elliptic cylinder down to z = −(length − tip_length) first.
/// Vertices on the true surface; volume A (L − l) + A l (1 + r + r²) / 3 with
/// A = (n/2) a b sin(2π/n).
TriangleMesh make_cone_punch(const ConePunchParams& p = {});

/// Eq. 8 of the study, the fitted outer contour of the mole cricket's claw toe 1:
/// f(x) = p1 x³ + p2 x² + p3 x + p4 in the units of the traced image (not given).
struct BionicCurve {
  double p1 = 7.144e-7, p2 = 2.328e-4, p3 = -0.1561, p4 = 34.51;
  double operator()(double x) const { return ((p1 * x + p2) * x + p3) * x + p4; }
  double slope(double x) const { return (3.0 * p1 * x + 2.0 * p2) * x + p3; }
  /// The x > 0 where f′(x) = 3p1x² + 2p2x + p3 = 0 (the minimum, ≈ 182.3 for the study's
  /// coefficients: f falls from 34.51 to 18.12 over [0, x_min]). Throws std::invalid_argument
  /// if f has no minimum at x > 0.
  double minimum_x() const;
};

/// How Eq. 8, whose units the study does not give, is laid onto the 74 × 36.3 mm punch
/// (docs/shapes.md compares the two with pictures).
enum class BionicMapping {
  /// Shape-preserving: one scale on both axes, the curve's chord (root to minimum) along the
  /// punch axis and 74 mm long. The traced contour is then the soil-contact face, hollowed by
  /// at most 1.44 mm; a straight back face runs from the root's +x edge to the tip.
  equal,
  /// Each axis scaled on its own: the curve's length onto the punch length, its drop
  /// f(0) − f(x_min) onto the width (5.45 times the length's scale); the contour runs
  /// diagonally from the root's −x edge to the tip on the flat back face x = +W/2.
  stretched,
};

struct BionicPunchParams {
  PunchDimensions size;
  BionicCurve curve;
  BionicMapping mapping = BionicMapping::equal;
  /// Width of the punch at the tip (m), in [0, width]; 0 (default): a claw's edge.
  double tip_width = 0.0;
  /// Thickness at the tip (m), in [0, thickness]; the thickness varies linearly from the root.
  /// Unset (default): the root thickness, so the tip is a straight edge across the thickness
  /// (a claw's or chisel's edge); 0 tapers the punch to a point.
  std::optional<double> tip_thickness;
  int stations = 64;  ///< cross-sections along the length (≥ 2)
};
/// The bionic punch: its soil-contact face, the contour of Eq. 8, faces −x, the side the soil
/// presses on as the tip sweeps back through the soil (see docs/shapes.md). At depth
/// s = −z ∈ [0, L] the cross-section is the rectangle x ∈ [bionic_contour_x(s),
/// bionic_back_x(s)], |y| ≤ t(s)/2, t linear from thickness to tip_thickness. Between
/// stations the faces are planar quads (the contour face is ruled along y). The mapping:
///  - equal: the curve point at distance c along its chord (root → minimum, length C) and
///    distance h from it (towards the side the curve bends to) lies at s = c L / C,
///    x = −W/2 + h L / C; the back face runs straight from x = +W/2 at the root to
///    −W/2 + tip_width at the tip.
///  - stretched: with u = x_min s / L, the width is
///    w(s) = tip_width + (W − tip_width) (f(u) − f(x_min)) / (f(0) − f(x_min)) and the
///    contour x = W/2 − w(s); the back face is x = W/2, met tangentially (f′(x_min) = 0).
/// 8 × stations triangles or fewer.
TriangleMesh make_bionic_punch(const BionicPunchParams& p = {});

/// Width of the bionic punch (m) at depth s ∈ [0, length] below the root.
double bionic_punch_width(const BionicPunchParams& p, double s);
/// x of the soil-contact face (the mapped Eq. 8) at depth s ∈ [0, length] (m).
double bionic_contour_x(const BionicPunchParams& p, double s);
/// x of the straight back face at depth s ∈ [0, length] (m).
double bionic_back_x(const BionicPunchParams& p, double s);

// ---- the seeder's movable jaw --------------------------------------------------------------

struct HingedJawParams {
  double length = 0.045;     ///< from the hinge down along −z (m)
  double width = 0.030;      ///< along y, the hinge direction (m)
  double thickness = 0.003;  ///< plate thickness along +x (m)
  double heel = 0.008;       ///< how far the heel at the lower end sticks out beyond the plate (m)
};
/// The movable jaw of a hole seeder: a plate hanging from a hinge along the y axis through the
/// origin, its inner face at x = 0 (it lies against the punch there), thickness towards +x, and
/// at its lower end a heel sticking out towards +x. The soil pressing the heel upwards turns the
/// jaw about the hinge away from the punch (a pressure on the plate alone would only press it
/// shut), which is what opens a spring-loaded jaw at the bottom of the stroke. An L-shaped
/// prism, closed, 24 triangles.
TriangleMesh make_hinged_jaw(const HingedJawParams& p = {});

// ---- mounting on the seeder wheel ------------------------------------------------------------

/// A rigid placement x → rotate(rotation, x) + translation (use with transform()).
struct Placement {
  Quat rotation;
  Vec3 translation;
};

/// Study's inclination of the punch: 86°.
inline constexpr double kPunchInclination = 86.0 * 3.14159265358979323846 / 180.0;

/// Places a punch (in the frame above) on a wheel of radius R whose axle is the y axis through
/// the origin, at the bottom of the wheel: the root centre at (0, 0, −R).
/// The inclination θ (rad) is the angle between the punch axis (root → tip) and the wheel's
/// tangent at the root, measured in the wheel's plane from the tangent along which the rim
/// moves there (−x at the bottom for a wheel rolling towards +x, ω = v/R about +y). θ = 90°
/// is radial; θ < 90° leans the tip towards the rim's motion (and the bionic contour's side),
/// θ > 90° leans it back. Mounted axis: (−cos θ, 0, −sin θ); the placement is a rotation by
/// 90° − θ about +y, then the translation. Throws std::invalid_argument unless R > 0 and
/// 0 < θ < 180°.
Placement punch_on_wheel(double wheel_radius, double inclination = kPunchInclination);

}  // namespace clod
