// Generated shapes: closed and outward (or documented open surfaces), exact bounding boxes,
// volumes against their formulas, the bionic contour against Eq. 8, and the wheel mounting.
#include "geometry/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

namespace clod {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expect_size(const TriangleMesh& m, double x, double y, double z) {
  const Vec3 s = bounding_box(m).size();
  EXPECT_NEAR(s.x, x, 1e-15);
  EXPECT_NEAR(s.y, y, 1e-15);
  EXPECT_NEAR(s.z, z, 1e-15);
}

void expect_closed(const TriangleMesh& m) {
  const MeshCheck c = check_closed_and_oriented(m);
  EXPECT_TRUE(c.ok) << c.message;
  EXPECT_GT(c.volume, 0.0);
}

std::string invalid_argument_message(const std::function<void()>& body) {
  try {
    body();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Shapes, Plate) {
  const PlateParams p;
  const TriangleMesh m = make_plate(p);
  expect_closed(m);
  expect_size(m, 0.30, 0.30, 0.005);
  EXPECT_EQ(bounding_box(m).max.z, 0.0);  // the top face is z = 0
  EXPECT_NEAR(signed_volume(m), 0.3 * 0.3 * 0.005, 1e-17);
  EXPECT_EQ(m.triangles.size(), 12u);

  PlateParams fine;
  fine.length = 0.1;
  fine.width = 0.05;
  fine.divisions_length = 20;
  fine.divisions_width = 10;
  const TriangleMesh f = make_plate(fine);
  expect_closed(f);
  expect_size(f, 0.1, 0.05, 0.005);
  EXPECT_EQ(f.triangles.size(), 4u * (20 * 10 + 20 + 10));
  EXPECT_NEAR(signed_volume(f), 0.1 * 0.05 * 0.005, 1e-17);
  EXPECT_NEAR(surface_area(f), 2 * (0.1 * 0.05 + 0.1 * 0.005 + 0.05 * 0.005), 1e-15);
}

TEST(Shapes, SoilBinAsClosedShell) {
  const OpenBoxParams p;  // the study's 600 × 150 × 50 mm trough, 5 mm walls
  const TriangleMesh m = make_open_box(p);
  expect_closed(m);
  EXPECT_EQ(m.triangles.size(), 28u);
  expect_size(m, 0.610, 0.160, 0.055);
  const Aabb box = bounding_box(m);
  EXPECT_EQ(box.max.z, 0.050);
  EXPECT_EQ(box.min.z, -0.005);
  const double outer = 0.61 * 0.16 * 0.055, inner = 0.6 * 0.15 * 0.05;
  EXPECT_NEAR(signed_volume(m), outer - inner, 1e-15);
  // The floor's normal points up into the cavity, where the soil is.
  bool found_floor = false;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3& a = m.vertices[m.triangles[t][0]];
    const Vec3 n = triangle_normal(m, t);
    if (a.z == 0.0 && std::abs(n.z) > 0.99 && triangle_area(m, t) > 0.01) {
      EXPECT_GT(n.z, 0.0);
      found_floor = true;
    }
  }
  EXPECT_TRUE(found_floor);
}

TEST(Shapes, SoilBinAsOpenSurface) {
  OpenBoxParams p;
  p.wall_thickness = 0.0;
  const TriangleMesh m = make_open_box(p);
  EXPECT_EQ(m.triangles.size(), 10u);
  expect_size(m, 0.6, 0.15, 0.05);
  const MeshCheck closed = check_closed_and_oriented(m);
  EXPECT_FALSE(closed.ok);
  EXPECT_EQ(closed.open_edges, 4u);  // the rim
  const MeshCheck surface = check_oriented_surface(m);
  EXPECT_TRUE(surface.ok) << surface.message;
  // Normals point into the bin: towards its centre (0, 0, H/2).
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3& a = m.vertices[m.triangles[t][0]];
    EXPECT_GT(dot(triangle_normal(m, t), Vec3{0, 0, 0.025} - a), 0.0) << t;
  }
}

TEST(Shapes, CylinderVolumeWithinTessellationError) {
  const CylinderParams p;
  const TriangleMesh m = make_cylinder(p);
  expect_closed(m);
  expect_size(m, 0.1, 0.1, 0.1);
  EXPECT_EQ(m.triangles.size(), 4u * 64);
  const double n = 64, r = 0.05, h = 0.1;
  const double polygon = 0.5 * n * r * r * std::sin(2 * kPi / n) * h;
  EXPECT_NEAR(signed_volume(m), polygon, 1e-15);
  // Stated tessellation error: relative (2π/n)²/6 ≈ 1.6e-3 below πR²h.
  const double exact = kPi * r * r * h, error = std::pow(2 * kPi / n, 2) / 6;
  EXPECT_LT(signed_volume(m), exact);
  EXPECT_NEAR((exact - signed_volume(m)) / exact, error, 0.01 * error);
  CylinderParams fine = p;
  fine.segments = 512;
  EXPECT_NEAR(signed_volume(make_cylinder(fine)), exact, exact * 3e-5);
}

TEST(Shapes, FunnelIsAnOpenSurfaceFacingTheAxis) {
  const FunnelParams p;  // 140 / 26 mm diameters, 125 mm high
  const TriangleMesh m = make_funnel(p);
  expect_size(m, 0.140, 0.140, 0.125);
  EXPECT_EQ(m.triangles.size(), 2u * 64 * 32);
  const MeshCheck closed = check_closed_and_oriented(m);
  EXPECT_FALSE(closed.ok);
  EXPECT_EQ(closed.open_edges, 2u * 64);  // mouth and outlet
  const MeshCheck surface = check_oriented_surface(m);
  EXPECT_TRUE(surface.ok) << surface.message;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3& a = m.vertices[m.triangles[t][0]];
    EXPECT_LT(dot(triangle_normal(m, t), Vec3{a.x, a.y, 0}), 0.0) << t;  // towards the axis
  }
  // The outlet ring at z = 0 has the bottom diameter.
  double outlet = 0;
  for (const Vec3& v : m.vertices)
    if (v.z == 0.0) outlet = std::max(outlet, std::hypot(v.x, v.y));
  EXPECT_NEAR(outlet, 0.013, 1e-15);
  // Lateral area against the frustum's π (R + r) slant.
  const double slant = std::hypot(0.125, 0.07 - 0.013);
  EXPECT_NEAR(surface_area(m), kPi * (0.07 + 0.013) * slant, 2e-3 * surface_area(m));
}

TEST(Shapes, SquarePunchHasAShortTip) {
  const SquarePunchParams p;  // 6 mm pyramid: "similar upper and lower widths"
  EXPECT_EQ(p.tip_length, 0.006);
  const TriangleMesh m = make_square_punch(p);
  expect_closed(m);
  expect_size(m, 0.0363, 0.030, 0.074);
  EXPECT_EQ(m.triangles.size(), 14u);
  EXPECT_EQ(bounding_box(m).max.z, 0.0);
  EXPECT_EQ(bounding_box(m).min.z, -0.074);
  const double w = 0.0363, t = 0.030, l = 0.074, tip = 0.006;
  EXPECT_NEAR(signed_volume(m), w * t * (l - tip) + w * t * tip / 3, 1e-17);
  // One apex on the axis.
  int apex = 0;
  for (const Vec3& v : m.vertices) apex += v.z == -0.074;
  EXPECT_EQ(apex, 1);
  SquarePunchParams pyramid = p;
  pyramid.tip_length = 0.074;
  const TriangleMesh py = make_square_punch(pyramid);
  expect_closed(py);
  EXPECT_EQ(py.triangles.size(), 6u);
  EXPECT_NEAR(signed_volume(py), w * t * l / 3, 1e-17);
}

TEST(Shapes, SquarePunchFlatOrTruncatedTip) {
  const double w = 0.0363, t = 0.030, l = 0.074;
  SquarePunchParams flat;
  flat.tip_length = 0.0;  // a prism with a flat end
  const TriangleMesh f = make_square_punch(flat);
  expect_closed(f);
  expect_size(f, w, t, l);
  EXPECT_EQ(f.triangles.size(), 12u);
  EXPECT_NEAR(signed_volume(f), w * t * l, 1e-17);
  SquarePunchParams truncated;
  truncated.tip_length = 0.010;
  truncated.tip_width = 0.0121;  // a third of the width: end face 12.1 x 10 mm
  const TriangleMesh c = make_square_punch(truncated);
  expect_closed(c);
  expect_size(c, w, t, l);
  const double r = 0.0121 / w;
  EXPECT_NEAR(signed_volume(c), w * t * (l - 0.010) + w * t * 0.010 * (1 + r + r * r) / 3, 1e-17);
  int end = 0;
  for (const Vec3& v : c.vertices)
    if (v.z == -l) {
      ++end;
      EXPECT_NEAR(std::abs(v.x), 0.5 * 0.0121, 1e-17);
      EXPECT_NEAR(std::abs(v.y), 0.5 * t * r, 1e-17);
    }
  EXPECT_EQ(end, 4);
}

TEST(Shapes, ConePunchIsAFrustumWideningUpwards) {
  const ConePunchParams p;  // frustum, tip a third of the root
  const TriangleMesh m = make_cone_punch(p);
  expect_closed(m);
  expect_size(m, 0.0363, 0.030, 0.074);
  const double n = 64, a = 0.0363 / 2, b = 0.015, l = 0.074;
  const double base = 0.5 * n * a * b * std::sin(2 * kPi / n);
  const double r = 0.012 / 0.0363;
  EXPECT_NEAR(signed_volume(m), base * l * (1 + r + r * r) / 3, 1e-17);
  // The tip is the root ellipse scaled by r, closed by a flat cap.
  for (const Vec3& v : m.vertices)
    if (v.z == -l) {
      EXPECT_LE(std::hypot(v.x / (r * a), v.y / (r * b)), 1 + 1e-12);
    }
  int tip = 0;
  for (const Vec3& v : m.vertices) tip += v.z == -l;
  EXPECT_GE(tip, 64);  // the ring (and its cap's centre, up to round-off)
}

TEST(Shapes, ConePunchReadings) {
  const double n = 64, a = 0.0363 / 2, b = 0.015, l = 0.074;
  const double base = 0.5 * n * a * b * std::sin(2 * kPi / n);
  ConePunchParams cone;  // the full cone (this code's reading before issue 10)
  cone.tip_width = 0.0;
  const TriangleMesh m = make_cone_punch(cone);
  expect_closed(m);
  expect_size(m, 0.0363, 0.030, 0.074);
  EXPECT_NEAR(signed_volume(m), base * l / 3, 1e-17);
  ConePunchParams tipped = cone;  // a cylinder with a conical tip
  tipped.tip_length = 0.04;
  const TriangleMesh c = make_cone_punch(tipped);
  expect_closed(c);
  expect_size(c, 0.0363, 0.030, 0.074);
  EXPECT_NEAR(signed_volume(c), base * (0.034 + 0.04 / 3), 1e-17);
  ConePunchParams shorter;  // the tapered part follows a changed length when not given
  shorter.size.length = 0.05;
  expect_size(make_cone_punch(shorter), 0.0363, 0.030, 0.05);
}

TEST(Shapes, BionicCurveOfEq8) {
  const BionicCurve f;
  EXPECT_DOUBLE_EQ(f(0), 34.51);
  const double x_min = f.minimum_x();
  EXPECT_NEAR(x_min, 182.296, 1e-3);
  EXPECT_NEAR(f(x_min), 18.118, 1e-3);
  const double slope = (3 * f.p1 * x_min + 2 * f.p2) * x_min + f.p3;
  EXPECT_NEAR(slope, 0.0, 1e-15);
  EXPECT_LT(f(182.0), f(150.0));  // falls all the way over the study's [0, 182]
  BionicCurve rising{0, 0, 1, 0};
  EXPECT_THROW(rising.minimum_x(), std::invalid_argument);
}

TEST(Shapes, BionicStretchedFollowsTheMappedContour) {
  BionicPunchParams p;
  p.mapping = BionicMapping::stretched;  // this code's reading before issue 10
  const TriangleMesh m = make_bionic_punch(p);
  expect_closed(m);
  expect_size(m, 0.0363, 0.030, 0.074);
  EXPECT_EQ(bionic_punch_width(p, 0.0), 0.0363);
  EXPECT_EQ(bionic_punch_width(p, 0.074), 0.0);
  // Width is the mapped Eq. 8: w(s) = W (f(u) − f_min) / (f(0) − f_min), u = x_min s / L.
  const BionicCurve f;
  const double x_min = f.minimum_x();
  for (double s : {0.0185, 0.037, 0.0555}) {
    const double u = x_min * s / 0.074;
    EXPECT_NEAR(bionic_punch_width(p, s), 0.0363 * (f(u) - f(x_min)) / (f(0) - f(x_min)), 1e-15);
  }
  EXPECT_NEAR(bionic_punch_width(p, 0.037), 0.010273, 1e-6);  // half way: 28 % of the width
  // Every vertex lies on the back face x = W/2 or on the contour x = W/2 − w(−z).
  int contour = 0;
  for (const Vec3& v : m.vertices) {
    if (v.x == 0.5 * 0.0363) continue;
    ++contour;
    EXPECT_NEAR(v.x, 0.5 * 0.0363 - bionic_punch_width(p, -v.z), 1e-15);
  }
  EXPECT_EQ(contour, 2 * 64);  // two per station above the tip
  // The tip is an edge across the thickness at (W/2, y, −L).
  int tip = 0;
  for (const Vec3& v : m.vertices)
    if (v.z == -0.074) {
      ++tip;
      EXPECT_EQ(v.x, 0.5 * 0.0363);
      EXPECT_EQ(std::abs(v.y), 0.015);
    }
  EXPECT_EQ(tip, 2);
  // Volume: ∫ w(s) t ds, by Simpson's rule on the exact width.
  double integral = 0;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double weight = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    integral += weight * bionic_punch_width(p, 0.074 * i / n);
  }
  integral *= 0.030 * 0.074 / n / 3;
  EXPECT_NEAR(signed_volume(m), integral, 2e-3 * integral);  // trapezoids between 64 stations
}

TEST(Shapes, BionicEqualKeepsTheCurvesShape) {
  const BionicPunchParams p;  // mapping: equal
  EXPECT_EQ(p.mapping, BionicMapping::equal);
  const TriangleMesh m = make_bionic_punch(p);
  expect_closed(m);
  expect_size(m, 0.0363, 0.030, 0.074);
  // The contour is Eq. 8 turned so that its chord lies along the axis and scaled by one factor,
  // L / C: take points of the curve, map them independently, and find them on the contour.
  const BionicCurve f;
  const double x_min = f.minimum_x();
  const double cx = x_min, cy = f(x_min) - f(0);
  const double c = std::hypot(cx, cy), k = 0.074 / c;
  for (double x : {10.0, 45.0, 91.0, 150.0, 180.0}) {
    const double px = x, py = f(x) - f(0);
    const double along = (px * cx + py * cy) / c;  // along the chord
    const double off = (px * cy - py * cx) / c;    // from it, to the side the curve lies on
    EXPECT_GT(off, 0.0);
    EXPECT_NEAR(bionic_contour_x(p, k * along), -0.5 * 0.0363 + k * off, 1e-12) << x;
  }
  // Equal scale: the contour's deepest hollow is the curve's sagitta times L / C: 1.44 mm.
  double hollow = -1;
  for (int i = 0; i <= 740; ++i) hollow = std::max(hollow, bionic_contour_x(p, 0.074 * i / 740));
  EXPECT_NEAR(hollow + 0.5 * 0.0363, 1.4405e-3, 1e-6);
  // The back face runs straight from (W/2, 0) to the tip at (−W/2, −L): the punch narrows
  // downwards, "a larger upper width and smaller lower width".
  // The widths docs/shapes.md quotes at 10, 25, 50, 75 and 90 % of the depth.
  const double quoted[] = {32.2e-3, 26.2e-3, 16.7e-3, 7.9e-3, 3.1e-3};
  const double at[] = {0.1, 0.25, 0.5, 0.75, 0.9};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(bionic_punch_width(p, 0.074 * at[i]), quoted[i], 0.06e-3);
  EXPECT_EQ(bionic_back_x(p, 0.0), 0.5 * 0.0363);
  EXPECT_EQ(bionic_back_x(p, 0.074), -0.5 * 0.0363);
  EXPECT_NEAR(bionic_punch_width(p, 0.037),
              0.5 * 0.0363 - (bionic_contour_x(p, 0.037) + 0.5 * 0.0363), 1e-15);
  for (int i = 1; i < 74; ++i) {
    const double s = 0.001 * i;
    EXPECT_LT(bionic_punch_width(p, s), bionic_punch_width(p, s - 0.001));
  }
  // Every vertex lies on the back face or on the contour.
  for (const Vec3& v : m.vertices) {
    const double s = -v.z;
    const bool on_back = std::abs(v.x - bionic_back_x(p, s)) < 1e-15;
    const bool on_contour = std::abs(v.x - bionic_contour_x(p, s)) < 1e-15;
    EXPECT_TRUE(on_back || on_contour) << v.x << " " << v.z;
  }
  // Volume: ∫ w(s) t ds (Simpson), within the trapezoids' error of 64 stations.
  double integral = 0;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double weight = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    integral += weight * bionic_punch_width(p, 0.074 * i / n);
  }
  integral *= 0.030 * 0.074 / n / 3;
  EXPECT_NEAR(signed_volume(m), integral, 1e-4 * integral);
  // With tip_width = W the back face is x = W/2: a prism with one curved face.
  BionicPunchParams prism = p;
  prism.tip_width = 0.0363;
  const TriangleMesh q = make_bionic_punch(prism);
  expect_closed(q);
  expect_size(q, 0.0363, 0.030, 0.074);
}

TEST(Shapes, BionicPunchVariantsStayClosed) {
  BionicPunchParams point;
  point.tip_thickness = 0.0;  // tapers to a single apex
  const TriangleMesh a = make_bionic_punch(point);
  expect_closed(a);
  expect_size(a, 0.0363, 0.030, 0.074);
  int apex = 0;
  for (const Vec3& v : a.vertices) apex += v.z == -0.074;
  EXPECT_EQ(apex, 1);
  for (BionicMapping mapping : {BionicMapping::equal, BionicMapping::stretched})
    for (int stations : {2, 3, 17, 200})
      for (double tip_width : {0.0, 0.005, 0.0363}) {
        BionicPunchParams q;
        q.mapping = mapping;
        q.stations = stations;
        q.tip_thickness = 0.01;
        q.tip_width = tip_width;
        const TriangleMesh b = make_bionic_punch(q);
        expect_closed(b);
        expect_size(b, 0.0363, 0.030, 0.074);
        EXPECT_NEAR(bionic_punch_width(q, 0.074), tip_width, 1e-17);
      }
}

TEST(Shapes, ShapesStayClosedUnderRigidMotion) {
  TriangleMesh m = make_bionic_punch();
  const double v = signed_volume(m);
  transform(m, from_axis_angle({1, 2, 3}, 1.1), {0.3, -0.2, 0.1});
  expect_closed(m);
  EXPECT_NEAR(signed_volume(m), v, 1e-18);
}

TEST(Shapes, PunchOnWheelHasTheInclination) {
  const double radius = 0.2;
  const Placement place = punch_on_wheel(radius);  // 86°
  const Vec3 axis = rotate(place.rotation, Vec3{0, 0, -1});
  const double theta = 86.0 * kPi / 180.0;
  EXPECT_NEAR(axis.x, -std::cos(theta), 1e-15);
  EXPECT_NEAR(axis.z, -std::sin(theta), 1e-15);
  // Angle to the rim's direction of motion at the bottom (−x for ω about +y): 86°.
  EXPECT_NEAR(std::acos(dot(axis, Vec3{-1, 0, 0})) * 180 / kPi, 86.0, 1e-12);
  TriangleMesh m = make_square_punch();
  transform(m, place.rotation, place.translation);
  expect_closed(m);
  // The root centre sits on the rim, the apex 74 mm out along the axis.
  bool apex_found = false;
  const Vec3 apex = Vec3{0, 0, -radius} + 0.074 * axis;
  for (const Vec3& v : m.vertices) apex_found |= norm(v - apex) < 1e-15;
  EXPECT_TRUE(apex_found);
  const Placement radial = punch_on_wheel(radius, 0.5 * kPi);
  EXPECT_NEAR(norm(rotate(radial.rotation, Vec3{0, 0, -1}) - Vec3{0, 0, -1}), 0, 1e-15);
  EXPECT_THROW(punch_on_wheel(0.0), std::invalid_argument);
  EXPECT_THROW(punch_on_wheel(0.2, 0.0), std::invalid_argument);
}

TEST(Shapes, InvalidParametersNameTheParameter) {
  CylinderParams c;
  c.segments = 30;
  EXPECT_NE(invalid_argument_message([&] { make_cylinder(c); }).find("cylinder.segments = 30"),
            std::string::npos);
  FunnelParams f;
  f.height = -1;
  EXPECT_NE(invalid_argument_message([&] { make_funnel(f); }).find("funnel.height"),
            std::string::npos);
  SquarePunchParams s;
  s.tip_length = 0.1;
  ConePunchParams cw;
  cw.tip_width = 0.04;
  EXPECT_NE(invalid_argument_message([&] { make_cone_punch(cw); }).find("cone_punch.tip_width"),
            std::string::npos);
  EXPECT_NE(invalid_argument_message([&] { make_square_punch(s); }).find("tip_length"),
            std::string::npos);
  BionicPunchParams b;
  b.tip_thickness = 0.05;
  EXPECT_NE(invalid_argument_message([&] { make_bionic_punch(b); }).find("tip_thickness"),
            std::string::npos);
  PlateParams pl;
  pl.divisions_width = 0;
  EXPECT_THROW(make_plate(pl), std::invalid_argument);
  OpenBoxParams o;
  o.wall_thickness = -0.001;
  EXPECT_THROW(make_open_box(o), std::invalid_argument);
}

}  // namespace
}  // namespace clod

namespace clod {
namespace {

TEST(Shapes, HingedJawIsAClosedLShapedPrism) {
  HingedJawParams p;
  const TriangleMesh m = make_hinged_jaw(p);
  expect_closed(m);
  EXPECT_EQ(m.triangles.size(), 24u);
  // Plate t x l plus heel e x t, times the width.
  EXPECT_NEAR(signed_volume(m), p.width * (p.thickness * p.length + p.heel * p.thickness), 1e-18);
  const Aabb box = bounding_box(m);
  EXPECT_DOUBLE_EQ(box.min.x, 0.0);  // the inner face lies on the hinge plane
  EXPECT_DOUBLE_EQ(box.max.x, p.thickness + p.heel);
  EXPECT_DOUBLE_EQ(box.min.z, -p.length);
  EXPECT_DOUBLE_EQ(box.max.z, 0.0);
  EXPECT_THROW(make_hinged_jaw({0.005, 0.03, 0.003, 0.008}), std::invalid_argument);
}

}  // namespace
}  // namespace clod
