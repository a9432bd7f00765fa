// The repose-angle measurement on synthetic piles whose angle is known by construction: cones
// of 25-45 deg from a random packing and from a lattice of 1 mm spheres, a square pyramid
// (face vs diagonal angle), irregular, flat-topped, rounded, off-axis and asymmetric piles,
// and the errors for what is not a pile.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/repose_angle.hpp"
#include "synthetic_piles.hpp"

namespace clod {
namespace {

using test::kDeg;

constexpr double kR = 1e-3;      // particle radius of all piles [m]
constexpr double kBase = 0.055;  // base radius of the cones: the study's 200 g pile [m]

// Measures and prints the angles, so that the test log shows measured against true.
ReposeResult measure(const std::string& name, const std::vector<PileSphere>& spheres, double truth,
                     const ReposeOptions& options = {}) {
  const ReposeResult r = measure_repose_angle(spheres, options);
  std::string line = name + ": " + std::to_string(spheres.size()) + " spheres, true " +
                     std::to_string(truth) + " deg, measured";
  for (const auto& d : r.directions) line += " " + std::to_string(d.angle_deg);
  line +=
      " -> mean " + std::to_string(r.summary.mean) + " spread " + std::to_string(r.summary.spread);
  std::printf("[ measured ] %s\n", line.c_str());
  return r;
}

// The piles are carved out of one dense random bed (made once per seed and spread, ~90 000
// spheres), moved to (cx, cy).
test::PackingSpec spec_for(unsigned seed, double cx = 0.0, double cy = 0.0) {
  test::PackingSpec s;
  s.radius = kR;
  s.cx = cx;
  s.cy = cy;
  s.half_extent = kBase + 2 * kR;
  s.max_height = kBase + 2 * kR;
  s.seed = seed;
  return s;
}

// A smaller bed (30 mm base, a sixth of the spheres, quick to make) for the tests that check
// behaviour rather than precision.
constexpr double kSmallBase = 0.030;
test::PackingSpec small_spec(unsigned seed) {
  test::PackingSpec s = spec_for(seed);
  s.half_extent = s.max_height = kSmallBase + 2 * kR;
  return s;
}

TEST(ReposeAngle, RandomPackedConesOfKnownAngle) {
  for (const double angle : {25.0, 35.0, 39.3, 45.0}) {
    const double height = kBase * std::tan(angle * kDeg);
    const auto spheres = test::random_packing(test::cone(angle, height), spec_for(4));
    const ReposeResult r = measure("cone", spheres, angle);
    EXPECT_NEAR(r.summary.mean, angle, 0.5) << angle;
    for (const auto& d : r.directions) EXPECT_NEAR(d.angle_deg, angle, 1.25) << angle;
    EXPECT_EQ(r.directions.size(), 4u);
    EXPECT_NEAR(r.pile_height, height, 3 * kR);
    // The outermost sphere that fits under the cone sits on the plate where the cone is 2 r
    // high; the cut sees it only roughly (within about a diameter) and rounds it down.
    EXPECT_NEAR(r.pile_radius, kBase - 2 * kR / std::tan(angle * kDeg) + kR, 3 * kR);
    EXPECT_NEAR(r.axis.x, 0.0, kR);
    EXPECT_NEAR(r.axis.y, 0.0, kR);
    // 36 directions average the roughness of the packing out further.
    ReposeOptions many;
    many.directions = 36;
    const ReposeResult m = measure("cone, 36 directions", spheres, angle, many);
    EXPECT_NEAR(m.summary.mean, angle, 0.3) << angle;
    EXPECT_LT(m.summary.spread, 1.0) << angle;
  }
}

// A lattice surface is a staircase whose steps alias with the radial bins along any one
// direction (up to ~0.6 deg here); over 36 directions the aliasing averages out.
TEST(ReposeAngle, LatticeConesOfKnownAngle) {
  for (const double angle : {25.0, 39.3, 45.0}) {
    const double height = kBase * std::tan(angle * kDeg);
    const auto spheres = test::lattice_packing(test::cone(angle, height), spec_for(4), 17.0);
    EXPECT_NEAR(measure("lattice cone", spheres, angle).summary.mean, angle, 0.75) << angle;
    ReposeOptions many;
    many.directions = 36;
    const ReposeResult r = measure("lattice cone, 36 directions", spheres, angle, many);
    EXPECT_NEAR(r.summary.mean, angle, 0.5) << angle;
  }
}

TEST(ReposeAngle, DirectionsAreEvenlySpacedFromTheFirstAzimuth) {
  const double angle = 35.0, height = kSmallBase * std::tan(angle * kDeg);
  const auto spheres = test::random_packing(test::cone(angle, height), small_spec(4));
  ReposeOptions o;
  o.directions = 12;
  o.first_azimuth_deg = 10.0;
  const ReposeResult r = measure_repose_angle(spheres, o);
  ASSERT_EQ(r.directions.size(), 12u);
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(r.directions[k].azimuth_deg, 10.0 + 30.0 * k, 1e-9);
}

TEST(ReposeAngle, PolydisperseCone) {
  const double angle = 35.0, height = kBase * std::tan(angle * kDeg);
  test::PackingSpec s = spec_for(4);
  s.volume_spread = 0.2;  // the study's 0.8-1.2 volume factor
  const auto spheres = test::random_packing(test::cone(angle, height), s);
  const ReposeResult r = measure("polydisperse cone", spheres, angle);
  EXPECT_NEAR(r.summary.mean, angle, 0.5);
}

// A square pyramid with faces normal to x and y: along a face normal the profile falls at the
// face angle; along a diagonal (the ridge) it falls sqrt(2) times more slowly.
TEST(ReposeAngle, PyramidFacesAndDiagonalsDifferAsGeometryPredicts) {
  const double face = 40.0, height = kBase * std::tan(face * kDeg);
  const double diagonal = std::atan(std::tan(face * kDeg) / std::sqrt(2.0)) / kDeg;  // 30.66
  test::PackingSpec s = spec_for(4);
  const auto spheres = test::random_packing(test::pyramid(face, height), s);
  ReposeOptions along_faces;
  along_faces.first_azimuth_deg = 0.0;
  ReposeOptions along_diagonals;
  along_diagonals.first_azimuth_deg = 45.0;
  const ReposeResult f = measure("pyramid, face normals", spheres, face, along_faces);
  const ReposeResult d = measure("pyramid, diagonals", spheres, diagonal, along_diagonals);
  EXPECT_NEAR(f.summary.mean, face, 0.5);
  EXPECT_NEAR(d.summary.mean, diagonal, 0.5);
  EXPECT_NEAR(std::tan(d.summary.mean * kDeg), std::tan(f.summary.mean * kDeg) / std::sqrt(2.0),
              0.015);
  for (const auto& x : f.directions) EXPECT_NEAR(x.angle_deg, face, 1.0);
  for (const auto& x : d.directions) EXPECT_NEAR(x.angle_deg, diagonal, 1.0);
}

// A bumpy cone, plus particles that bounced away: single ones and a small cluster on the plate
// far from the toe, which must be ignored rather than read as a flat toe.
TEST(ReposeAngle, IrregularPileWithOutliers) {
  const double angle = 37.0, height = kBase * std::tan(angle * kDeg);
  auto spheres = test::random_packing(test::bumpy_cone(angle, height, 0.8e-3, 4), spec_for(3));
  const std::size_t pile = spheres.size();
  for (int k = 0; k < 8; ++k) {
    const double a = 0.7 * k + 0.3, rho = 0.060 + 0.004 * k;
    spheres.push_back({{rho * std::cos(a), rho * std::sin(a), kR}, kR});
  }
  for (int k = 0; k < 3; ++k) spheres.push_back({{0.075 + 2 * kR * k, -0.002, kR}, kR});
  spheres.push_back({{0.075 + 2 * kR, -0.002, 3 * kR}, kR});  // one on top of the cluster
  const ReposeResult r = measure("irregular pile with outliers", spheres, angle);
  EXPECT_NEAR(r.summary.mean, angle, 1.0);
  EXPECT_GE(r.pile.size(), pile - pile / 1000);  // at most a few loose edge spheres left out
  EXPECT_LT(r.pile.back(), pile);                // and none of the outliers taken in
  EXPECT_NEAR(r.pile_radius, kBase - 2 * kR / std::tan(angle * kDeg) + kR, 4 * kR);
  ReposeOptions o;
  o.directions = 8;
  EXPECT_NEAR(measure("irregular pile, 8 directions", spheres, angle, o).summary.mean, angle, 1.0);
}

// A cone cut flat at 70 % of its height: the pile height is the plateau's, and the fit keeps
// to the flank below it. The flank is shorter than a full cone's, so its roughness weighs more.
TEST(ReposeAngle, FlatToppedPile) {
  const double angle = 35.0, height = kBase * std::tan(angle * kDeg);
  const auto spheres =
      test::random_packing(test::truncated_cone(angle, height, 0.7 * height), spec_for(3));
  const ReposeResult r = measure("flat-topped pile", spheres, angle);
  EXPECT_NEAR(r.summary.mean, angle, 1.0);
  EXPECT_NEAR(r.pile_height, 0.7 * height, 2 * kR);
  for (const auto& d : r.directions) EXPECT_GT(d.r_min, 0.3 * height / std::tan(angle * kDeg));
  ReposeOptions many;
  many.directions = 36;
  EXPECT_NEAR(measure("flat-topped pile, 36 directions", spheres, angle, many).summary.mean, angle,
              0.5);
}

// A rounded apex and a concave foot, as a poured pile has: the 20-80 % window keeps them out.
TEST(ReposeAngle, RoundedApexAndFootAreLeftOutOfTheFit) {
  const double angle = 37.0, height = kBase * std::tan(angle * kDeg);
  const auto spheres = test::random_packing(
      test::rounded_cone(angle, height, 0.2 * height, 0.12 * height), spec_for(3));
  const ReposeResult r = measure("rounded apex and foot", spheres, angle);
  EXPECT_NEAR(r.summary.mean, angle, 0.5);
}

TEST(ReposeAngle, PileAwayFromTheOriginAndAbovePlateZero) {
  const double angle = 39.3, height = kBase * std::tan(angle * kDeg);
  const double cx = 0.20, cy = -0.15, plate = 0.05;
  auto spheres = test::random_packing(test::cone(angle, height, cx, cy), spec_for(4, cx, cy));
  for (auto& s : spheres) s.centre.z += plate;
  ReposeOptions o;
  o.directions = 8;
  o.first_azimuth_deg = 22.5;
  const ReposeResult r = measure("off-axis pile", spheres, angle, o);
  EXPECT_NEAR(r.summary.mean, angle, 0.5);
  EXPECT_NEAR(r.axis.x, cx, kR);
  EXPECT_NEAR(r.axis.y, cy, kR);
  EXPECT_NEAR(r.plate_z, plate, 1e-9);
  EXPECT_NEAR(r.directions[0].azimuth_deg, 22.5, 1e-9);
}

TEST(ReposeAngle, GivenPlateAndAxis) {
  const double angle = 35.0, height = kBase * std::tan(angle * kDeg);
  const auto spheres = test::random_packing(test::cone(angle, height), spec_for(3));
  ReposeOptions o;
  o.plate_z = 0.0;
  o.axis = Vec3{0.0, 0.0, 0.0};
  const ReposeResult r = measure("given plate and axis", spheres, angle, o);
  EXPECT_NEAR(r.summary.mean, angle, 0.5);
  EXPECT_EQ(r.axis.x, 0.0);
  EXPECT_EQ(r.plate_z, 0.0);
}

// Different angles on the +x and -x sides: directions 1 (+x) and 3 (-x) report each its own.
TEST(ReposeAngle, AsymmetricPileGivesPerDirectionAngles) {
  const double plus = 30.0, minus = 42.0, height = 0.030;
  const auto spheres =
      test::random_packing(test::asymmetric_cone(plus, minus, height), spec_for(3));
  const ReposeResult r = measure("asymmetric pile (+x 30, -x 42)", spheres, 36.0);
  ASSERT_EQ(r.directions.size(), 4u);
  EXPECT_NEAR(r.directions[0].angle_deg, plus, 0.75);
  EXPECT_NEAR(r.directions[2].angle_deg, minus, 0.75);
  EXPECT_GT(r.summary.spread, 4.0);
  EXPECT_NEAR(r.summary.max - r.summary.min, minus - plus, 1.5);
}

TEST(ReposeAngle, FlatLayersAreNotPiles) {
  // Two layers: too low to be a pile.
  const auto thin = test::random_packing([](double, double) { return 4.2e-3; }, small_spec(4));
  try {
    measure_repose_angle(thin);
    FAIL() << "a thin layer measured as a pile";
  } catch (const ReposeError& e) {
    EXPECT_NE(std::string(e.what()).find("flat layer"), std::string::npos) << e.what();
  }
  // A thick slab: high enough, but its profile is flat and then steps down at the edge.
  const auto slab = test::random_packing([](double, double) { return 14e-3; }, small_spec(4));
  try {
    measure_repose_angle(slab);
    FAIL() << "a slab measured as a pile";
  } catch (const ReposeError& e) {
    EXPECT_NE(std::string(e.what()).find("flat"), std::string::npos) << e.what();
  }
}

TEST(ReposeAngle, TooFewOrScatteredParticlesAreNoPile) {
  std::vector<PileSphere> few;
  for (int k = 0; k < 20; ++k) few.push_back({{0.002 * k, 0, kR}, kR});
  EXPECT_THROW(measure_repose_angle(few), ReposeError);
  std::vector<PileSphere> scattered;
  for (int k = 0; k < 200; ++k) scattered.push_back({{0.01 * (k % 20), 0.01 * (k / 20), kR}, kR});
  try {
    measure_repose_angle(scattered);
    FAIL() << "scattered particles measured as a pile";
  } catch (const ReposeError& e) {
    EXPECT_NE(std::string(e.what()).find("no pile"), std::string::npos) << e.what();
  }
}

// Soil hung up on a funnel's walls: a ring of touching spheres 150 mm above the plate holding a
// fifth of the particles. The cone below is measurable, but it is not the pile of the whole
// pour, so it is refused unless the check is switched off.
TEST(ReposeAngle, APileWithoutMostOfThePourIsRefused) {
  const double angle = 35.0, height = kSmallBase * std::tan(angle * kDeg);
  auto spheres = test::random_packing(test::cone(angle, height), small_spec(4));
  const std::size_t cone = spheres.size();
  const double ring = 0.050, step = 2.0 * kR / ring;  // touching neighbours along the ring
  for (std::size_t k = 0; spheres.size() < cone + cone / 4; ++k) {
    const double a = step * static_cast<double>(k % static_cast<std::size_t>(2 * M_PI / step));
    const double z =
        0.150 + 2.0 * kR * static_cast<double>(k / static_cast<std::size_t>(2 * M_PI / step));
    spheres.push_back({{ring * std::cos(a), ring * std::sin(a), z}, kR});
  }
  try {
    measure_repose_angle(spheres);
    FAIL() << "a pile of 80 % of the particles was measured";
  } catch (const ReposeError& e) {
    EXPECT_NE(std::string(e.what()).find("no pile of the whole pour"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("(80 %)"), std::string::npos) << e.what();
  }
  ReposeOptions o;
  o.min_pile_fraction = 0.75;
  EXPECT_NEAR(measure_repose_angle(spheres, o).summary.mean, angle, 1.5);
  o.min_pile_fraction = 0.0;
  const std::size_t pile = measure_repose_angle(spheres, o).pile.size();
  EXPECT_LE(pile, cone);  // the cone, less perhaps a loose sphere at its edge
  EXPECT_GE(pile, cone - cone / 100);
  o.min_pile_fraction = 1.5;
  EXPECT_THROW(measure_repose_angle(spheres, o), ReposeError);
}

TEST(ReposeAngle, OptionsOutOfRangeAreRefused) {
  const double height = kSmallBase * std::tan(35 * kDeg);
  const auto spheres = test::random_packing(test::cone(35, height), small_spec(4));
  ReposeOptions o;
  o.directions = 3;
  EXPECT_THROW(measure_repose_angle(spheres, o), ReposeError);
  o = {};
  o.fit_low = 0.8;
  o.fit_high = 0.2;
  EXPECT_THROW(measure_repose_angle(spheres, o), ReposeError);
  o = {};
  o.apex_fraction = 0.0;
  EXPECT_THROW(measure_repose_angle(spheres, o), ReposeError);
}

TEST(ReposeAngle, FittedLinesAndProfilesAreReturned) {
  const double angle = 35.0, height = kSmallBase * std::tan(angle * kDeg);
  const auto spheres = test::random_packing(test::cone(angle, height), small_spec(4));
  const ReposeResult r = measure_repose_angle(spheres);
  for (const auto& d : r.directions) {
    EXPECT_NEAR(std::atan(-d.slope) / kDeg, d.angle_deg, 1e-9);
    EXPECT_GE(d.points_used, 6u);
    EXPECT_LT(d.r_min, d.r_max);
    EXPECT_LT(d.rms, 2 * kR);
    EXPECT_GT(d.angle_se_deg, 0.0);
    EXPECT_LT(d.angle_se_deg, 2.0);
    std::size_t used = 0;
    for (std::size_t i = 0; i < d.profile.size(); ++i) {
      used += d.profile[i].used;
      if (i > 0) {
        EXPECT_GT(d.profile[i].r, d.profile[i - 1].r);
      }
      if (d.profile[i].used) {
        EXPECT_GE(d.profile[i].h, 0.15 * r.pile_height);
        EXPECT_LE(d.profile[i].h, 0.85 * r.pile_height);
      }
    }
    EXPECT_EQ(used, d.points_used);
  }
}

TEST(ReposeAngle, LargestConnectedGroupDropsIsolatedParticles) {
  std::vector<PileSphere> s;
  for (int k = 0; k < 10; ++k) s.push_back({{2.0 * kR * k, 0, kR}, kR});  // a touching row
  s.push_back({{0.1, 0.1, kR}, kR});                                      // far away
  s.push_back({{2.0 * kR * 10 + 0.4 * kR, 0, kR}, kR});                   // gap 0.4 r: linked
  const auto group = largest_connected_group(s, 0.5 * kR);
  EXPECT_EQ(group.size(), 11u);
  EXPECT_EQ(group.back(), 11u);
}

// The study's Table 2: twelve inclinometer readings, 39.34 +- 1.71 deg (population std).
TEST(ReposeAngle, SummaryReproducesTheStudysTable2) {
  const AngleSummary s = summarize_angles(
      {39.30, 38.25, 37.60, 40.55, 39.25, 42.60, 40.50, 37.45, 38.60, 39.45, 41.85, 36.70});
  EXPECT_NEAR(s.mean, 39.34, 0.005);
  EXPECT_NEAR(s.spread, 1.71, 0.005);
  EXPECT_DOUBLE_EQ(s.min, 36.70);
  EXPECT_DOUBLE_EQ(s.max, 42.60);
  EXPECT_THROW(summarize_angles({}), ReposeError);
}

}  // namespace
}  // namespace clod
