// The immersed part of a mesh against closed forms: a frustum's volume, waterline and shadow,
// a square punch's prism-plus-pyramid, a circular frustum's wetted area, a shadow along a
// diagonal and the shadow of a non-convex (L-shaped) body, whose projections overlap.
#include "geometry/immersion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/shapes.hpp"

namespace clod {
namespace {

constexpr double kPi = std::numbers::pi;

// (n/2) a b sin(2π/n): the inscribed polygon's area, the cone punch's section.
double polygon_area(int n, double a, double b) {
  return 0.5 * n * a * b * std::sin(2 * kPi / n);
}

TEST(Immersion, FrustumAgainstItsClosedForm) {
  ConePunchParams p;  // elliptic frustum 36.3 x 30 mm at the root, tip scaled by r
  const TriangleMesh m = make_cone_punch(p);
  const double a = 0.0363 / 2, b = 0.015, l = 0.074, r = 0.012 / 0.0363;
  for (double d : {0.030, 0.040, 0.050, 0.074}) {
    const Immersion im = immersion_from_tip(m, d);
    // Sections are the root's, scaled by k(h) = r + (1 - r) h / L at height h above the tip.
    const double k = r + (1 - r) * d / l;
    const double exact_ellipse = kPi * a * b * l / (3 * (1 - r)) * (k * k * k - r * r * r);
    const double exact_polygon =
        polygon_area(64, a, b) * l / (3 * (1 - r)) * (k * k * k - r * r * r);
    EXPECT_NEAR(im.volume, exact_polygon, 1e-12 * exact_polygon) << d;
    EXPECT_NEAR(im.volume, exact_ellipse, 0.01 * exact_ellipse) << d;  // the 1 % of the brief
    EXPECT_NEAR(im.waterline_area, polygon_area(64, a, b) * k * k, 1e-12 * im.waterline_area);
    // The shadow along x is the trapezoid of the thickness 2b k(h) over the depth.
    const double shadow = d * b * (2 * r + (1 - r) * d / l);
    EXPECT_NEAR(im.frontal_area, shadow, 1e-5 * shadow) << d;
  }
  // Above the whole body: all of it; below its tip: nothing.
  EXPECT_NEAR(immersed_part(m, 1.0).volume, signed_volume(m), 1e-18);
  const Immersion none = immersed_part(m, -1.0);
  EXPECT_EQ(none.volume, 0.0);
  EXPECT_EQ(none.wetted_area, 0.0);
  EXPECT_EQ(none.frontal_area, 0.0);
}

TEST(Immersion, CircularFrustumWettedArea) {
  ConePunchParams p;
  p.size.width = p.size.thickness = 0.030;
  p.tip_width = 0.010;
  p.segments = 256;
  const TriangleMesh m = make_cone_punch(p);
  const double r1 = 0.005, l = 0.074, d = 0.040;
  const double r2 = r1 + (0.015 - r1) * d / l;  // radius at the soil line
  const double slant = std::hypot(d, r2 - r1);
  const double lateral_and_tip = kPi * (r1 + r2) * slant + kPi * r1 * r1;
  const Immersion im = immersion_from_tip(m, d);
  EXPECT_NEAR(im.wetted_area, lateral_and_tip, 2e-4 * lateral_and_tip);
  EXPECT_NEAR(im.waterline_area, kPi * r2 * r2, 2e-4 * kPi * r2 * r2);
}

TEST(Immersion, SquarePunchPrismAndPyramid) {
  const SquarePunchParams p;  // 6 mm pyramid tip
  const TriangleMesh m = make_square_punch(p);
  const double w = 0.0363, t = 0.030, tip = 0.006;
  for (double d : {0.003, 0.030, 0.040, 0.050}) {
    const Immersion im = immersion_from_tip(m, d);
    if (d >= tip) {
      EXPECT_NEAR(im.volume, w * t * (d - tip) + w * t * tip / 3, 1e-15);
      EXPECT_NEAR(im.frontal_area, t * (d - tip) + 0.5 * t * tip, 1e-12);
      EXPECT_NEAR(im.waterline_area, w * t, 1e-15);
      const double pyramid = 0.5 * w * std::hypot(tip, 0.5 * t) * 2 +
                             0.5 * t * std::hypot(tip, 0.5 * w) * 2;  // four triangles
      EXPECT_NEAR(im.wetted_area, 2 * (w + t) * (d - tip) + pyramid, 1e-15);
    } else {
      const double f = d / tip;
      EXPECT_NEAR(im.volume, w * t * tip / 3 * f * f * f, 1e-15);
      EXPECT_NEAR(im.waterline_area, w * t * f * f, 1e-15);
    }
  }
}

TEST(Immersion, ShadowAlongADiagonal) {
  PlateParams p;  // a 20 x 20 x 50 mm block, top face at z = 0
  p.length = p.width = 0.020;
  p.thickness = 0.050;
  const TriangleMesh m = make_plate(p);
  const Immersion im = immersed_part(m, -0.010, {1, 1, 0});
  EXPECT_NEAR(im.volume, 0.02 * 0.02 * 0.04, 1e-15);
  EXPECT_NEAR(im.frontal_area, 0.04 * 0.02 * std::sqrt(2.0), 1e-9);
  EXPECT_THROW(immersed_part(m, 0.0, {0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(immersed_part(m, 0.0, {1, 0, 0}, 0), std::invalid_argument);
}

TEST(Immersion, ShadowOfANonConvexBodyIsTheUnion) {
  const HingedJawParams p;  // L-shaped: plate 3 x 45 mm, heel 8 mm at its foot, 30 mm wide
  const TriangleMesh m = make_hinged_jaw(p);
  // Along y (the prism's axis) the shadow is the L itself, though front and back faces and
  // the inner faces all project onto it.
  const Immersion im = immersed_part(m, 1.0, {0, 1, 0}, 4000);
  const double l_area = p.thickness * p.length + p.heel * p.thickness;
  EXPECT_NEAR(im.frontal_area, l_area, 1e-3 * l_area);
  EXPECT_NEAR(im.volume, p.width * l_area, 1e-15);
}

}  // namespace
}  // namespace clod
