// closest_point_on_triangle against an independent computation, brute-force sampling, and
// the geometric meaning of each feature.
#include "geometry/closest_point.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace clod {
namespace {

using F = TriangleFeature;

struct Oracle {
  Vec3 point;
  F feature;
  bool robust;  // far enough (1e-7 relative) from a region boundary to compare the feature
};

// Independent method: the projection onto the plane if its barycentric coordinates are all
// positive, else the best of the three clamped segment projections.
Oracle oracle(const Vec3& p, const Vec3 v[3]) {
  const Vec3 e0 = v[1] - v[0], e1 = v[2] - v[0], d = p - v[0];
  const double a00 = dot(e0, e0), a01 = dot(e0, e1), a11 = dot(e1, e1);
  const double b0 = dot(d, e0), b1 = dot(d, e1), det = a00 * a11 - a01 * a01;
  const double s = (a11 * b0 - a01 * b1) / det, t = (a00 * b1 - a01 * b0) / det;
  const double bary[3] = {1 - s - t, s, t};
  const double tol = 1e-7;
  if (bary[0] >= 0 && bary[1] >= 0 && bary[2] >= 0)
    return {v[0] + s * e0 + t * e1, F::face, std::min({bary[0], bary[1], bary[2]}) > tol};
  Oracle best{{}, F::face, false};
  double best_d = INFINITY, second_d = INFINITY;
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = v[k], b = v[(k + 1) % 3], ab = b - a;
    const double u = dot(p - a, ab) / dot(ab, ab);
    const double uc = std::clamp(u, 0.0, 1.0);
    const Vec3 q = a + uc * ab;
    const double dist = norm(p - q);
    const F f = u <= 0 ? static_cast<F>(4 + k)
                       : (u >= 1 ? static_cast<F>(4 + (k + 1) % 3) : static_cast<F>(1 + k));
    const bool clear = std::abs(u) > tol && std::abs(u - 1) > tol;
    if (dist < best_d) {
      second_d = best_d;
      best_d = dist;
      best = {q, f, clear};
    } else {
      second_d = std::min(second_d, dist);
    }
  }
  // Two different segments at (nearly) the same distance: a vertex shared by both; fine as
  // long as both named the same vertex, which `clear` (u away from 0 and 1) excludes.
  if (second_d - best_d < tol * best_d && !is_vertex(best.feature)) best.robust = false;
  best.robust = best.robust && std::min({bary[0], bary[1], bary[2]}) < -tol;
  return best;
}

double brute_force_distance(const Vec3& p, const Vec3 v[3], int n) {
  double best = INFINITY;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double s = static_cast<double>(i) / n, t = static_cast<double>(j) / n;
      best = std::min(best, norm(p - (v[0] + s * (v[1] - v[0]) + t * (v[2] - v[0]))));
    }
  return best;
}

TEST(ClosestPoint, EachVoronoiRegion) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  struct Case {
    Vec3 p;
    Vec3 q;
    F f;
  };
  const Case cases[] = {
      {{0.2, 0.3, 2.0}, {0.2, 0.3, 0}, F::face},
      {{0.2, 0.3, -2.0}, {0.2, 0.3, 0}, F::face},  // either side
      {{-1, -1, 0.5}, a, F::vertex0},
      {{2, -0.5, 0.3}, b, F::vertex1},
      {{-0.5, 2, -0.3}, c, F::vertex2},
      {{0.5, -1, 1}, {0.5, 0, 0}, F::edge0},
      {{1, 1, 0}, {0.5, 0.5, 0}, F::edge1},
      {{-1, 0.25, 0}, {0, 0.25, 0}, F::edge2},
  };
  for (const Case& k : cases) {
    const ClosestPoint r = closest_point_on_triangle(k.p, a, b, c);
    EXPECT_EQ(r.feature, k.f) << k.p.x << " " << k.p.y << " " << k.p.z;
    EXPECT_NEAR(norm(r.point - k.q), 0.0, 1e-15);
  }
  EXPECT_EQ(feature_index(F::face), -1);
  EXPECT_EQ(feature_index(F::edge2), 2);
  EXPECT_EQ(feature_index(F::vertex1), 1);
  EXPECT_TRUE(is_edge(F::edge1));
  EXPECT_FALSE(is_edge(F::vertex1));
  EXPECT_TRUE(is_vertex(F::vertex0));
  EXPECT_FALSE(is_vertex(F::face));
}

TEST(ClosestPoint, RandomTrianglesMatchIndependentMethodAndFeatureMeaning) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1, 1);
  int robust = 0, total = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Vec3 v[3];
    for (Vec3& x : v) x = {u(rng), u(rng), u(rng)};
    if (norm(cross(v[1] - v[0], v[2] - v[0])) < 1e-3) continue;  // skip near-degenerate
    const Vec3 p{2 * u(rng), 2 * u(rng), 2 * u(rng)};
    const ClosestPoint r = closest_point_on_triangle(p, v[0], v[1], v[2]);
    const Oracle o = oracle(p, v);
    ++total;
    ASSERT_NEAR(norm(r.point - o.point), 0.0, 1e-12) << "trial " << trial;
    if (o.robust) {
      ++robust;
      EXPECT_EQ(r.feature, o.feature) << "trial " << trial;
    }
    // What each feature means, checked on every case.
    const Vec3 d = p - r.point;
    const int k = feature_index(r.feature);
    if (r.feature == F::face) {
      const Vec3 n = normalized_or_zero(cross(v[1] - v[0], v[2] - v[0]));
      EXPECT_NEAR(norm(cross(d, n)), 0.0, 1e-12);  // p − q along the normal
    } else if (is_edge(r.feature)) {
      const Vec3 e = v[(k + 1) % 3] - v[k];
      EXPECT_NEAR(dot(d, e), 0.0, 1e-12);                       // perpendicular to the edge
      EXPECT_NEAR(norm(cross(r.point - v[k], e)), 0.0, 1e-12);  // on the edge's line
    } else {
      EXPECT_EQ(r.point, v[k]);
      EXPECT_LE(dot(d, v[(k + 1) % 3] - v[k]), 1e-12);  // beyond both adjacent edges' ends
      EXPECT_LE(dot(d, v[(k + 2) % 3] - v[k]), 1e-12);
    }
  }
  EXPECT_GT(total, 19000);
  EXPECT_GT(robust, total * 99 / 100);
}

TEST(ClosestPoint, NoSampledPointOfTheTriangleIsCloser) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = 400;  // samples per side: spacing ≤ longest edge / 400
  for (int trial = 0; trial < 40; ++trial) {
    Vec3 v[3];
    for (Vec3& x : v) x = {u(rng), u(rng), u(rng)};
    const Vec3 p =
        trial % 2 ? Vec3{2 * u(rng), 2 * u(rng), 2 * u(rng)}
                  : (v[0] + v[1] + v[2]) / 3.0 + Vec3{0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)};
    const double d = norm(p - closest_point_on_triangle(p, v[0], v[1], v[2]).point);
    const double sampled = brute_force_distance(p, v, n);
    const double spacing = std::max({norm(v[1] - v[0]), norm(v[2] - v[1]), norm(v[0] - v[2])}) / n;
    EXPECT_LE(d, sampled + 1e-14) << "trial " << trial;
    EXPECT_GE(d, sampled - spacing) << "trial " << trial;
  }
}

TEST(ClosestPoint, DegenerateTriangleStaysFinite) {
  const ClosestPoint r = closest_point_on_triangle({0.5, 1, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0});
  EXPECT_TRUE(std::isfinite(r.point.x) && std::isfinite(r.point.y) && std::isfinite(r.point.z));
  EXPECT_NEAR(r.point.x, 0.5, 1e-15);
  const ClosestPoint s = closest_point_on_triangle({3, 1, 0}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1});
  EXPECT_EQ(s.point, (Vec3{1, 1, 1}));
}

}  // namespace
}  // namespace clod
