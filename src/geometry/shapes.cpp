#include "geometry/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace clod {

namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void bad(const char* parameter, double value, const char* requirement) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "%s = %.6g: %s", parameter, value, requirement);
  throw std::invalid_argument(buffer);
}

void require_positive(const char* parameter, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) bad(parameter, value, "must be finite and > 0 (m)");
}

void require_segments(const char* parameter, int segments) {
  if (segments < 8 || segments % 4 != 0)
    bad(parameter, segments,
        "must be a multiple of 4 and at least 8 (so that the polygon touches the full radius on "
        "both axes)");
}

// Checked before anything is allocated: a mistyped count (segments: 2000000000) is an error,
// not a std::bad_alloc or a machine that swaps for an hour.
void require_triangles(const char* shape, double triangles) {
  if (triangles > kMaxShapeTriangles) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer,
                  "%s: these divisions give %.4g triangles, more than %.4g; lower them", shape,
                  triangles, kMaxShapeTriangles);
    throw std::invalid_argument(buffer);
  }
}

std::uint32_t add_vertex(TriangleMesh& mesh, const Vec3& p) {
  mesh.vertices.push_back(p);
  return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
}

// Adds triangle (a, b, c), reversed if needed so that its normal points along `outward`.
void add_triangle(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                  const Vec3& outward) {
  const Vec3& pa = mesh.vertices[a];
  if (dot(cross(mesh.vertices[b] - pa, mesh.vertices[c] - pa), outward) < 0.0) std::swap(b, c);
  mesh.triangles.push_back({a, b, c});
}

// A planar quad p0 p1 p2 p3 (in order around it) as two triangles facing `outward`.
void add_quad(TriangleMesh& mesh, const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3,
              const Vec3& outward) {
  const std::uint32_t i0 = add_vertex(mesh, p0), i1 = add_vertex(mesh, p1),
                      i2 = add_vertex(mesh, p2), i3 = add_vertex(mesh, p3);
  add_triangle(mesh, i0, i1, i2, outward);
  add_triangle(mesh, i0, i2, i3, outward);
}

// The parallelogram origin + a·du + b·dv, a, b ∈ [0, 1], as nu × nv cells of two triangles.
// Grid points are origin + du (i/nu) + dv (j/nv): faces that share an edge compute the same
// coordinates there, so welding joins them.
void add_grid(TriangleMesh& mesh, const Vec3& origin, const Vec3& du, const Vec3& dv, int nu,
              int nv, const Vec3& outward) {
  const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i)
      mesh.vertices.push_back(origin + du * (static_cast<double>(i) / nu) +
                              dv * (static_cast<double>(j) / nv));
  auto at = [&](int i, int j) { return first + static_cast<std::uint32_t>(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      add_triangle(mesh, at(i, j), at(i + 1, j), at(i + 1, j + 1), outward);
      add_triangle(mesh, at(i, j), at(i + 1, j + 1), at(i, j + 1), outward);
    }
}

// Joins coincident vertices (shared edges, collapsed apex rings) and drops collapsed
// triangles. The tolerance, 1e-9 of the size, is far below any feature of the shapes here.
TriangleMesh finish(TriangleMesh mesh) {
  weld_vertices(mesh, 1e-9 * norm(bounding_box(mesh).size()));
  return mesh;
}

// Point k of n on the ellipse with semi-axes (a, b) at angle 2πk/n; the quarter points are
// exact, so bounding boxes are exactly ±a, ±b.
Vec3 ellipse_point(int k, int n, double a, double b, double z) {
  if ((4 * k) % n == 0) {
    switch ((4 * k / n) % 4) {
      case 0:
        return {a, 0.0, z};
      case 1:
        return {0.0, b, z};
      case 2:
        return {-a, 0.0, z};
      default:
        return {0.0, -b, z};
    }
  }
  const double angle = 2.0 * kPi * k / n;
  return {a * std::cos(angle), b * std::sin(angle), z};
}

std::vector<Vec3> ellipse_ring(int n, double a, double b, double z) {
  std::vector<Vec3> ring;
  ring.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) ring.push_back(ellipse_point(k, n, a, b, z));
  return ring;
}

enum class Cap { none, fan, centre };

// A closed (or open-ended) loft through rings of equal size. Each ring runs counter-clockwise
// seen from +z and the rings go from the top (highest z) down; side quads join consecutive
// rings, the top cap faces +z, the bottom cap −z. A ring whose points coincide (an apex) or
// pairwise coincide (an edge) collapses when the mesh is welded; the triangles that lose a
// corner are dropped. Normals point out when the rings shrink towards the axis no faster than
// the loft descends (all the shapes here); check_closed_and_oriented confirms it for each.
TriangleMesh loft(const std::vector<std::vector<Vec3>>& rings, Cap top, Cap bottom) {
  TriangleMesh mesh;
  const std::size_t n = rings.front().size();
  std::vector<std::uint32_t> first(rings.size());
  for (std::size_t r = 0; r < rings.size(); ++r) {
    first[r] = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), rings[r].begin(), rings[r].end());
  }
  auto at = [&](std::size_t r, std::size_t k) {
    return first[r] + static_cast<std::uint32_t>(k % n);
  };
  // Quad (a, b) on ring r over (d, c) on ring r+1: with a → b counter-clockwise seen from
  // above and the lower ring below, (a, d, c) and (a, c, b) face outwards.
  for (std::size_t r = 0; r + 1 < rings.size(); ++r)
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t a = at(r, k), b = at(r, k + 1), c = at(r + 1, k + 1), d = at(r + 1, k);
      mesh.triangles.push_back({a, d, c});
      mesh.triangles.push_back({a, c, b});
    }
  auto cap = [&](std::size_t r, Cap kind, bool up) {
    if (kind == Cap::none) return;
    if (kind == Cap::fan) {
      for (std::size_t k = 1; k + 1 < n; ++k) {
        if (up)
          mesh.triangles.push_back({at(r, 0), at(r, k), at(r, k + 1)});
        else
          mesh.triangles.push_back({at(r, 0), at(r, k + 1), at(r, k)});
      }
      return;
    }
    Vec3 centre;
    for (std::size_t k = 0; k < n; ++k) centre += rings[r][k];
    const std::uint32_t c = add_vertex(mesh, centre / static_cast<double>(n));
    for (std::size_t k = 0; k < n; ++k) {
      if (up)
        mesh.triangles.push_back({c, at(r, k), at(r, k + 1)});
      else
        mesh.triangles.push_back({c, at(r, k + 1), at(r, k)});
    }
  };
  cap(0, top, true);
  cap(rings.size() - 1, bottom, false);
  return finish(std::move(mesh));
}

// Linear interpolation that returns exactly a at t = 0 and b at t = 1.
double lerp(double a, double b, double t) {
  return a * (1.0 - t) + b * t;
}

}  // namespace

TriangleMesh make_plate(const PlateParams& p) {
  require_positive("plate.length", p.length);
  require_positive("plate.width", p.width);
  require_positive("plate.thickness", p.thickness);
  if (p.divisions_length < 1) bad("plate.divisions_length", p.divisions_length, "must be >= 1");
  if (p.divisions_width < 1) bad("plate.divisions_width", p.divisions_width, "must be >= 1");
  {
    const double cells_x = p.divisions_length, cells_y = p.divisions_width;
    require_triangles("plate", 4.0 * (cells_x * cells_y + cells_x + cells_y));
  }
  const double x0 = -0.5 * p.length, y0 = -0.5 * p.width, z0 = -p.thickness;
  const Vec3 dx{p.length, 0, 0}, dy{0, p.width, 0}, dz{0, 0, p.thickness};
  const int nx = p.divisions_length, ny = p.divisions_width;
  TriangleMesh mesh;
  add_grid(mesh, {x0, y0, 0.0}, dx, dy, nx, ny, {0, 0, 1});
  add_grid(mesh, {x0, y0, z0}, dx, dy, nx, ny, {0, 0, -1});
  add_grid(mesh, {x0, y0, z0}, dx, dz, nx, 1, {0, -1, 0});
  add_grid(mesh, {x0, -y0, z0}, dx, dz, nx, 1, {0, 1, 0});
  add_grid(mesh, {x0, y0, z0}, dy, dz, ny, 1, {-1, 0, 0});
  add_grid(mesh, {-x0, y0, z0}, dy, dz, ny, 1, {1, 0, 0});
  return finish(std::move(mesh));
}

TriangleMesh make_hinged_jaw(const HingedJawParams& p) {
  require_positive("jaw.length", p.length);
  require_positive("jaw.width", p.width);
  require_positive("jaw.thickness", p.thickness);
  require_positive("jaw.heel", p.heel);
  if (!(p.length > 2.0 * p.thickness)) bad("jaw.length", p.length, "must exceed 2 x thickness");
  const double t = p.thickness, e = p.heel, l = p.length, hw = 0.5 * p.width;
  // The L-shaped profile in the x-z plane, counter-clockwise seen from +y, with (t, -l) kept
  // as a vertex so the caps and the bottom face share their edges.
  const std::vector<std::pair<double, double>> profile = {
      {0, 0}, {0, -l}, {t, -l}, {t + e, -l}, {t + e, -l + t}, {t, -l + t}, {t, 0}};
  TriangleMesh mesh;
  const std::size_t n = profile.size();
  for (std::size_t k = 0; k < n; ++k) {  // side faces
    const auto [x0, z0] = profile[k];
    const auto [x1, z1] = profile[(k + 1) % n];
    const Vec3 outward{z1 - z0, 0, -(x1 - x0)};  // right of the edge in counter-clockwise order
    add_quad(mesh, {x0, -hw, z0}, {x1, -hw, z1}, {x1, hw, z1}, {x0, hw, z0}, outward);
  }
  // Caps: the plate (a convex pentagon with collinear points, fanned from (0, 0)) and the heel.
  for (double y : {-hw, hw}) {
    const Vec3 outward{0, y, 0};
    const auto at = [&](std::size_t k) {
      return add_vertex(mesh, {profile[k].first, y, profile[k].second});
    };
    add_triangle(mesh, at(0), at(1), at(2), outward);
    add_triangle(mesh, at(0), at(2), at(5), outward);
    add_triangle(mesh, at(0), at(5), at(6), outward);
    add_triangle(mesh, at(2), at(3), at(4), outward);
    add_triangle(mesh, at(2), at(4), at(5), outward);
  }
  return finish(std::move(mesh));
}

TriangleMesh make_open_box(const OpenBoxParams& p) {
  require_positive("open_box.length", p.length);
  require_positive("open_box.width", p.width);
  require_positive("open_box.height", p.height);
  if (!std::isfinite(p.wall_thickness) || p.wall_thickness < 0.0)
    bad("open_box.wall_thickness", p.wall_thickness, "must be finite and >= 0 (m)");
  const double a = 0.5 * p.length, b = 0.5 * p.width, h = p.height, t = p.wall_thickness;
  TriangleMesh mesh;
  // Inner faces: floor and walls, facing into the cavity.
  add_quad(mesh, {-a, -b, 0}, {a, -b, 0}, {a, b, 0}, {-a, b, 0}, {0, 0, 1});
  add_quad(mesh, {a, -b, 0}, {a, b, 0}, {a, b, h}, {a, -b, h}, {-1, 0, 0});
  add_quad(mesh, {-a, -b, 0}, {-a, b, 0}, {-a, b, h}, {-a, -b, h}, {1, 0, 0});
  add_quad(mesh, {-a, b, 0}, {a, b, 0}, {a, b, h}, {-a, b, h}, {0, -1, 0});
  add_quad(mesh, {-a, -b, 0}, {a, -b, 0}, {a, -b, h}, {-a, -b, h}, {0, 1, 0});
  if (t > 0.0) {
    const double oa = a + t, ob = b + t, oz = -t;
    // Outer faces: bottom and sides, facing away from the bin.
    add_quad(mesh, {-oa, -ob, oz}, {oa, -ob, oz}, {oa, ob, oz}, {-oa, ob, oz}, {0, 0, -1});
    add_quad(mesh, {oa, -ob, oz}, {oa, ob, oz}, {oa, ob, h}, {oa, -ob, h}, {1, 0, 0});
    add_quad(mesh, {-oa, -ob, oz}, {-oa, ob, oz}, {-oa, ob, h}, {-oa, -ob, h}, {-1, 0, 0});
    add_quad(mesh, {-oa, ob, oz}, {oa, ob, oz}, {oa, ob, h}, {-oa, ob, h}, {0, 1, 0});
    add_quad(mesh, {-oa, -ob, oz}, {oa, -ob, oz}, {oa, -ob, h}, {-oa, -ob, h}, {0, -1, 0});
    // Rim at z = h: four trapezoids between the outer and inner rectangles, facing up.
    const Vec3 up{0, 0, 1};
    add_quad(mesh, {a, -b, h}, {oa, -ob, h}, {oa, ob, h}, {a, b, h}, up);
    add_quad(mesh, {a, b, h}, {oa, ob, h}, {-oa, ob, h}, {-a, b, h}, up);
    add_quad(mesh, {-a, b, h}, {-oa, ob, h}, {-oa, -ob, h}, {-a, -b, h}, up);
    add_quad(mesh, {-a, -b, h}, {-oa, -ob, h}, {oa, -ob, h}, {a, -b, h}, up);
  }
  return finish(std::move(mesh));
}

TriangleMesh make_cylinder(const CylinderParams& p) {
  require_positive("cylinder.radius", p.radius);
  require_positive("cylinder.height", p.height);
  require_segments("cylinder.segments", p.segments);
  require_triangles("cylinder", 4.0 * p.segments);
  return loft({ellipse_ring(p.segments, p.radius, p.radius, p.height),
               ellipse_ring(p.segments, p.radius, p.radius, 0.0)},
              Cap::centre, Cap::centre);
}

TriangleMesh make_funnel(const FunnelParams& p) {
  require_positive("funnel.top_diameter", p.top_diameter);
  require_positive("funnel.bottom_diameter", p.bottom_diameter);
  require_positive("funnel.height", p.height);
  require_segments("funnel.segments", p.segments);
  if (p.rings < 1) bad("funnel.rings", p.rings, "must be >= 1");
  require_triangles("funnel", 2.0 * p.segments * static_cast<double>(p.rings));
  std::vector<std::vector<Vec3>> rings;
  for (int j = 0; j <= p.rings; ++j) {
    const double f = static_cast<double>(j) / p.rings;  // 0 at the mouth, 1 at the outlet
    const double r = 0.5 * lerp(p.top_diameter, p.bottom_diameter, f);
    rings.push_back(ellipse_ring(p.segments, r, r, lerp(p.height, 0.0, f)));
  }
  TriangleMesh mesh = loft(rings, Cap::none, Cap::none);
  flip_orientation(mesh);  // the loft faces away from the axis; the soil is inside
  return mesh;
}

namespace {

// The tip ring of a tapered punch: the root section scaled by r about the axis at z = −length;
// r = 0 collapses it to the apex (welded away by the loft).
std::vector<Vec3> scaled_ring(const std::vector<Vec3>& root, double r, double z) {
  std::vector<Vec3> ring;
  ring.reserve(root.size());
  for (const Vec3& v : root) ring.push_back({r * v.x, r * v.y, z});
  return ring;
}

void require_dimensions(const char* kind, const PunchDimensions& d) {
  const std::string k = kind;
  require_positive((k + ".length").c_str(), d.length);
  require_positive((k + ".width").c_str(), d.width);
  require_positive((k + ".thickness").c_str(), d.thickness);
}

// Loft of a punch whose root section is `root` (at z = 0): straight down to the start of the
// tip, then tapered to the section scaled by tip_width / width at z = −length.
TriangleMesh tapered_punch(const std::vector<Vec3>& root, const PunchDimensions& d,
                           double tip_length, double tip_width, Cap root_cap) {
  const double r = tip_width / d.width;
  std::vector<std::vector<Vec3>> rings{root};
  if (tip_length < d.length) rings.push_back(scaled_ring(root, 1.0, -(d.length - tip_length)));
  if (tip_length > 0.0) rings.push_back(scaled_ring(root, r, -d.length));
  // A flat end (no tip, or a truncated one) needs its cap; a pointed tip collapses to the apex.
  const bool flat_end = tip_length == 0.0 || r > 0.0;
  return loft(rings, root_cap, flat_end ? root_cap : Cap::none);
}

}  // namespace

TriangleMesh make_square_punch(const SquarePunchParams& p) {
  const PunchDimensions& d = p.size;
  require_dimensions("square_punch", d);
  if (!(p.tip_length >= 0.0) || !(p.tip_length <= d.length))
    bad("square_punch.tip_length", p.tip_length, "must be in [0, length] (m)");
  if (!(p.tip_width >= 0.0) || !(p.tip_width <= d.width))
    bad("square_punch.tip_width", p.tip_width, "must be in [0, width] (m)");
  const double a = 0.5 * d.width, b = 0.5 * d.thickness;
  const std::vector<Vec3> rectangle{{-a, -b, 0.0}, {a, -b, 0.0}, {a, b, 0.0}, {-a, b, 0.0}};
  return tapered_punch(rectangle, d, p.tip_length, p.tip_width, Cap::fan);
}

TriangleMesh make_cone_punch(const ConePunchParams& p) {
  const PunchDimensions& d = p.size;
  require_dimensions("cone_punch", d);
  require_segments("cone_punch.segments", p.segments);
  const double tip_length = p.tip_length.value_or(d.length);
  if (!(tip_length > 0.0) || !(tip_length <= d.length))
    bad("cone_punch.tip_length", tip_length, "must be in (0, length] (m)");
  if (!(p.tip_width >= 0.0) || !(p.tip_width <= d.width))
    bad("cone_punch.tip_width", p.tip_width, "must be in [0, width] (m)");
  return tapered_punch(ellipse_ring(p.segments, 0.5 * d.width, 0.5 * d.thickness, 0.0), d,
                       tip_length, p.tip_width, Cap::centre);
  require_triangles("cone_punch", 4.0 * p.segments);
}

double BionicCurve::minimum_x() const {
  // f′(x) = 3p1 x² + 2p2 x + p3 = 0; the minimum is the root where f″ = 6p1 x + 2p2 > 0,
  // x = (−p2 + √(p2² − 3p1p3)) / (3p1) for p1 > 0 (written to avoid cancellation).
  const double disc = p2 * p2 - 3.0 * p1 * p3;
  if (p1 > 0.0 && disc > 0.0) {
    const double root = std::sqrt(disc);
    const double x = p2 > 0.0 ? -p3 / (p2 + root) : (-p2 + root) / (3.0 * p1);
    if (x > 0.0) return x;
  } else if (p1 == 0.0 && p2 > 0.0 && p3 < 0.0) {
    return -p3 / (2.0 * p2);
  }
  throw std::invalid_argument(
      "bionic_punch.curve: f(x) = p1 x^3 + p2 x^2 + p3 x + p4 has no minimum at x > 0, so it "
      "cannot be mapped onto the punch (the study's Eq. 8 has one at x = 182.3)");
}

namespace {

// The curve in its chord frame (equal mapping): the chord from (0, f(0)) to (x_min, f(x_min)),
// its unit vector (cx, cy) and length, and for a depth s the curve's distance from the chord.
struct ChordFrame {
  double x_min, cx, cy, length;
};

ChordFrame chord_frame(const BionicCurve& f) {
  const double x_min = f.minimum_x();
  const double dx = x_min, dy = f(x_min) - f(0.0);
  const double c = std::hypot(dx, dy);
  return {x_min, dx / c, dy / c, c};
}

// Distance (curve units) of the curve from its chord where the distance along the chord is
// `along`, towards the side the curve lies on (below the chord for a convex f). The position
// along the chord, (x, f(x) − f(0)) · (cx, cy), rises with x while cx + cy f′(x) > 0, which
// make_bionic_punch checks; it is inverted by bisection (60 halvings: to round-off).
double chord_offset(const BionicCurve& f, const ChordFrame& c, double along) {
  const auto at = [&](double x) { return x * c.cx + (f(x) - f(0.0)) * c.cy; };
  double lo = 0.0, hi = c.x_min;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (at(mid) < along ? lo : hi) = mid;
  }
  const double x = 0.5 * (lo + hi);
  return x * c.cy - (f(x) - f(0.0)) * c.cx;  // · (cy, −cx): the side below the chord
}

}  // namespace

double bionic_contour_x(const BionicPunchParams& p, double s) {
  const double w = p.size.width, l = p.size.length;
  if (p.mapping == BionicMapping::equal) {
    const ChordFrame c = chord_frame(p.curve);
    if (s <= 0.0 || s >= l) return -0.5 * w;  // the chord's ends lie on the curve
    return -0.5 * w + chord_offset(p.curve, c, c.length * (s / l)) * (l / c.length);
  }
  return 0.5 * w - bionic_punch_width(p, s);
}

double bionic_back_x(const BionicPunchParams& p, double s) {
  const double w = p.size.width;
  if (p.mapping == BionicMapping::stretched) return 0.5 * w;
  // Straight from the root's +x edge to the tip, so that the punch narrows downwards.
  return lerp(0.5 * w, -0.5 * w + p.tip_width, s / p.size.length);
}

double bionic_punch_width(const BionicPunchParams& p, double s) {
  if (p.mapping == BionicMapping::equal) return bionic_back_x(p, s) - bionic_contour_x(p, s);
  const double x_min = p.curve.minimum_x();
  const double f0 = p.curve(0.0), f_min = p.curve(x_min);
  const double u = x_min * (s / p.size.length);
  // At s = length, u == x_min exactly, so the tip width is exactly tip_width.
  return lerp(p.tip_width, p.size.width, (p.curve(u) - f_min) / (f0 - f_min));
}

TriangleMesh make_bionic_punch(const BionicPunchParams& p) {
  const PunchDimensions& d = p.size;
  require_dimensions("bionic_punch", d);
  const double tip_thickness = p.tip_thickness.value_or(d.thickness);
  if (!(tip_thickness >= 0.0) || !(tip_thickness <= d.thickness))
    bad("bionic_punch.tip_thickness", tip_thickness, "must be in [0, thickness] (m)");
  if (!(p.tip_width >= 0.0) || !(p.tip_width <= d.width))
    bad("bionic_punch.tip_width", p.tip_width, "must be in [0, width] (m)");
  if (p.stations < 2) bad("bionic_punch.stations", p.stations, "must be >= 2");
  require_triangles("bionic_punch", 8.0 * (static_cast<double>(p.stations) + 1.0));
  const double x_min = p.curve.minimum_x();
  if (!(p.curve(0.0) > p.curve(x_min)))
    throw std::invalid_argument("bionic_punch.curve: f(0) must exceed f(x_min)");
  if (p.mapping == BionicMapping::equal) {
    // The chord frame's depth must rise monotonically along the curve (else the contour
    // would fold back on itself); true for any curve whose slope stays within 90° of it.
    const ChordFrame c = chord_frame(p.curve);
    for (int i = 0; i <= 1000; ++i) {
      const double x = x_min * i / 1000.0;
      if (!(c.cx + c.cy * p.curve.slope(x) > 0.0))
        throw std::invalid_argument(
            "bionic_punch.curve: turns back against its chord, so it cannot be laid along the "
            "punch axis (mapping: equal); use mapping: stretched");
    }
  }
  const double back = 0.5 * d.width;
  std::vector<std::vector<Vec3>> rings;
  for (int i = 0; i <= p.stations; ++i) {
    const double f = static_cast<double>(i) / p.stations;  // 0 at the root, 1 at the tip
    const double s = d.length * f;
    const double z = 0.0 - s;  // +0 at the root, not −0
    // The root spans the width exactly; round-off must not let the faces cross near the tip.
    const double xb = i == 0 ? back : bionic_back_x(p, s);
    const double xc = i == 0 ? -back : std::min(xb, bionic_contour_x(p, s));
    const double y = 0.5 * lerp(d.thickness, tip_thickness, f);
    rings.push_back({{xc, -y, z}, {xb, -y, z}, {xb, y, z}, {xc, y, z}});
  }
  return loft(rings, Cap::fan, Cap::fan);
}

Placement punch_on_wheel(double wheel_radius, double inclination) {
  require_positive("wheel_radius", wheel_radius);
  if (!(inclination > 0.0) || !(inclination < kPi))
    bad("inclination", inclination, "must be in (0, pi) rad, i.e. between 0 and 180 degrees");
  return {from_axis_angle({0.0, 1.0, 0.0}, 0.5 * kPi - inclination), {0.0, 0.0, -wheel_radius}};
}

}  // namespace clod
