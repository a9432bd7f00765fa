// Hole-forming measures on synthetic beds of known answer: a flat packed bed with a hole dug
// into it and a ridge piled behind it, a known block of displaced particles, layer mixing,
// event crossings and peaks of time series.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/hole_metrics.hpp"

namespace clod {
namespace {

constexpr double kR = 0.001;  // particle radius: 2 mm cells

/// A simple cubic bed of 2 mm spheres, 100 x 40 mm, 5 layers (z centres 1, 3, ..., 9 mm):
/// surface 10 mm; tags by height: z < 4 mm lower, < 7 mm middle, above upper.
std::vector<BedParticle> flat_bed() {
  std::vector<BedParticle> bed;
  std::int64_t id = 0;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 50; ++i) {
        BedParticle p;
        p.id = id++;
        p.position = {(2 * i + 1) * kR, (2 * j + 1) * kR, (2 * k + 1) * kR};
        p.radius = kR;
        p.tag = k < 2 ? 0 : (k < 4 ? 1 : 2);
        bed.push_back(p);
      }
  return bed;
}

TEST(HoleMetrics, FlatBedSurfaceIsItsTop) {
  EXPECT_NEAR(bed_surface_height(flat_bed()), 0.010, 1e-12);
}

TEST(HoleMetrics, HoleAndRidgeOfAKnownShape) {
  const auto before = flat_bed();
  auto after = before;
  // Dig a hole x in [40, 52) mm, y in [16, 24) mm down to z = 4 mm (remove the top 3 layers)
  // and pile the removed particles as two extra layers behind it, x in [22, 40) mm.
  std::vector<BedParticle> kept;
  int moved = 0;
  for (BedParticle p : after) {
    const bool in_hole = p.position.x > 0.040 && p.position.x < 0.052 && p.position.y > 0.016 &&
                         p.position.y < 0.024 && p.position.z > 0.004;
    if (in_hole) {
      const int slot = moved++;
      p.position = {0.023 + 0.002 * (slot % 9), 0.017 + 0.002 * ((slot / 9) % 4),
                    0.011 + 0.002 * (slot / 36)};
    }
    kept.push_back(p);
  }
  EXPECT_EQ(moved, 6 * 4 * 3);
  const SurfaceMetrics s = measure_surface(before, kept, {0.046, 0.020, 0.010});
  EXPECT_NEAR(s.surface, 0.010, 1e-12);
  // 4 mm cells: the hole spans the cells it touches.
  EXPECT_NEAR(s.hole_depth, 0.006, 1e-12);
  EXPECT_NEAR(s.hole_length, 0.012, 1e-12);
  EXPECT_NEAR(s.hole_width, 0.008, 1e-12);
  EXPECT_NEAR(s.ridge_height, 0.0040, 1e-12) << "two extra layers of 2 mm";
  EXPECT_NEAR(s.ridge_length, 0.020, 1e-12) << "the five 4 mm cells from 20 to 40 mm";

  const DisturbanceMetrics d = measure_disturbance(before, kept, 0.003);
  EXPECT_EQ(d.displaced, 72u);
  EXPECT_NEAR(d.top.length, 0.010, 1e-12);  // particle centres 41 ... 51 mm
  EXPECT_NEAR(d.top.width_or_depth, 0.006, 1e-12);
  EXPECT_NEAR(d.top.area, 6 * 4 * 4e-6, 1e-15);  // one 2 mm cell per displaced column
  EXPECT_NEAR(d.side.width_or_depth, 0.006, 1e-12) << "from the surface to the deepest bottom";
  EXPECT_EQ(d.upper_into_lower, 0u);
}

TEST(HoleMetrics, ZonesThatReachTheBinsFloorOrWallsAreNamed) {
  const auto before = flat_bed();
  const BedExtent bed = bed_extent(before);
  EXPECT_NEAR(bed.min.z, 0.0, 1e-15);
  EXPECT_NEAR(bed.max.x, 0.100, 1e-15);
  EXPECT_NEAR(bed.max.y, 0.040, 1e-15);
  // A zone in the middle reaches nothing; within the margin of the floor and the +x end wall
  // it reaches those two; one just outside the margin does not.
  EXPECT_TRUE(boundaries_reached({0.040, 0.052, 0.016, 0.024, 0.004}, bed, 0.002).empty());
  EXPECT_EQ(boundaries_reached({0.060, 0.0985, 0.016, 0.024, 0.0015}, bed, 0.002),
            (std::vector<std::string>{"floor", "end wall +x"}));
  EXPECT_TRUE(boundaries_reached({0.060, 0.0975, 0.016, 0.024, 0.0025}, bed, 0.002).empty());
  EXPECT_EQ(boundaries_reached({0.001, 0.050, 0.001, 0.039, 0.008}, bed, 0.002),
            (std::vector<std::string>{"end wall -x", "side wall -y", "side wall +y"}));
  // A column dug down to the floor: the disturbed zone and the hole both reach it.
  std::vector<BedParticle> after;
  for (BedParticle p : before) {
    if (p.position.x > 0.040 && p.position.x < 0.052 && p.position.y > 0.016 &&
        p.position.y < 0.024) {
      p.position.z += 0.030;  // lifted out of the bed and in flight: not part of its surface
      p.velocity = {0.0, 0.0, 1.0};
    }
    after.push_back(p);
  }
  const DisturbanceMetrics d = measure_disturbance(before, after, 0.003);
  EXPECT_EQ(boundaries_reached(disturbed_box(d), bed, 0.002), (std::vector<std::string>{"floor"}));
  const SurfaceMetrics s = measure_surface(before, after, {0.046, 0.020, 0.010});
  ASSERT_GT(s.hole_length, 0.0);
  EXPECT_NEAR(s.hole_min_y, 0.016, 1e-12);
  EXPECT_NEAR(s.hole_max_y, 0.024, 1e-12);
  EXPECT_EQ(boundaries_reached(hole_box(s), bed, 0.004), (std::vector<std::string>{"floor"}));
  // Nothing displaced: no zone, nothing reached.
  EXPECT_TRUE(
      boundaries_reached(disturbed_box(measure_disturbance(before, before, 0.003)), bed, 0.002)
          .empty());
}

TEST(HoleMetrics, CreepIsTheBedsOwnDisplacement) {
  // The whole bed creeps 3 mm along x, one column by 10 mm: the median and the 90th percentile
  // are the creep's, the fraction over 2 mm all of it.
  const auto before = flat_bed();
  auto after = before;
  for (std::size_t k = 0; k < before.size(); ++k) {
    after[k].position.x += 0.003;
    if (k < 10) after[k].position.z += 0.010;
  }
  const BedCreep c = measure_creep(before, after, 0.002);
  EXPECT_NEAR(c.median, 0.003, 1e-12);
  EXPECT_NEAR(c.p90, 0.003, 1e-12);
  EXPECT_DOUBLE_EQ(c.fraction_over, 1.0);
  EXPECT_DOUBLE_EQ(measure_creep(before, before, 0.002).fraction_over, 0.0);
  EXPECT_NEAR(measure_creep(before, after, 0.005).fraction_over, 10.0 / before.size(), 1e-15);
}

TEST(HoleMetrics, SpeedsInTheBedAndAboveItAreApart) {
  auto bed = flat_bed();                  // surface 10 mm
  bed[10].velocity = {0.1, 0.0, 0.0};     // in the lowest layer
  bed.back().velocity = {0.0, 0.0, 0.2};  // top layer, bottom at 8 mm: still in the bed
  BedParticle stuck = bed.back();
  stuck.position.z = 0.0115;  // its bottom 0.5 mm above the surface: on the tool
  stuck.velocity = {0.0, 0.9, 0.0};
  bed.push_back(stuck);
  const SpeedSplit s = speeds_by_surface(bed, 0.010);
  EXPECT_DOUBLE_EQ(s.in_bed, 0.2);
  EXPECT_DOUBLE_EQ(s.above_surface, 0.9);
  EXPECT_EQ(s.above_count, 1u);
  EXPECT_DOUBLE_EQ(max_speed(bed), 0.9);
}

TEST(HoleMetrics, LayerMixingCountsParticlesCarriedDown) {
  const auto before = flat_bed();
  auto after = before;
  int upper = 0, middle = 0;
  for (BedParticle& p : after) {
    if (p.tag == 2 && upper < 7) {
      p.position.z = 0.001;
      ++upper;
    } else if (p.tag == 1 && p.position.z > 0.006 && middle < 3) {
      p.position.z = 0.002;
      ++middle;
    }
  }
  const DisturbanceMetrics d = measure_disturbance(before, after, 0.003);
  EXPECT_NEAR(d.lower_layer_top, 0.004, 1e-12);  // halfway between 3 mm and 5 mm centres
  EXPECT_EQ(d.upper_into_lower, 7u);
  EXPECT_EQ(d.middle_into_lower, 3u);
}

TEST(HoleMetrics, CrossingsAndPeaks) {
  std::vector<double> t, v;
  for (int k = 0; k <= 100; ++k) {
    t.push_back(0.01 * k);
    v.push_back(std::sin(M_PI * 0.01 * k));  // 0 .. 1 .. 0
  }
  const Crossing c = find_crossings(t, v, 0.5);
  ASSERT_TRUE(c.up && c.down);
  EXPECT_NEAR(*c.up, 1.0 / 6.0, 2e-4);
  EXPECT_NEAR(*c.down, 5.0 / 6.0, 2e-4);
  const PeakValue p = find_peak(t, v);
  EXPECT_NEAR(p.time, 0.5, 1e-12);
  EXPECT_NEAR(p.value, 1.0, 1e-12);
  EXPECT_FALSE(find_crossings(t, v, 2.0).up);
}

}  // namespace
}  // namespace clod
