#include "geometry/mass_properties.hpp"

namespace clod {
namespace {

// Zeroth, first and second moments about the origin: m, ∫x dm, ∫x_i x_j dm.
struct Moments {
  double m = 0.0;
  Vec3 first;
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, xz = 0.0, yz = 0.0;

  // A simplex of mass `w` with corners a, b, c (and the origin for a tetrahedron, which adds
  // nothing to the sums): ∫x = w S / k, ∫x_i x_j = w (Σ v_i v_j + S_i S_j) / q, with S the sum of
  // the corners and (k, q) = (3, 12) for a triangle, (4, 20) for a tetrahedron.
  void add(double w, const Vec3& a, const Vec3& b, const Vec3& c, double k, double q) {
    const Vec3 sum = a + b + c;
    m += w;
    first += (w / k) * sum;
    auto second = [&](int i, int j) {
      return w / q * (a[i] * a[j] + b[i] * b[j] + c[i] * c[j] + sum[i] * sum[j]);
    };
    xx += second(0, 0);
    yy += second(1, 1);
    zz += second(2, 2);
    xy += second(0, 1);
    xz += second(0, 2);
    yz += second(1, 2);
  }

  MassProperties about_centre() const {
    MassProperties p;
    p.mass = m;
    if (m <= 0.0) return p;
    const Vec3 c = first / m;
    p.centre = c;
    // Second moments about the centre, then the tensor I = ∫(|x|² δ − x xᵀ) dm.
    const double cxx = xx - m * c.x * c.x, cyy = yy - m * c.y * c.y, czz = zz - m * c.z * c.z;
    p.ixx = cyy + czz;
    p.iyy = cxx + czz;
    p.izz = cxx + cyy;
    p.ixy = -(xy - m * c.x * c.y);
    p.ixz = -(xz - m * c.x * c.z);
    p.iyz = -(yz - m * c.y * c.z);
    return p;
  }
};

}  // namespace

MassProperties solid_mass_properties(const TriangleMesh& mesh, double density) {
  Moments s;
  for (const TriangleIndices& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    s.add(density * dot(a, cross(b, c)) / 6.0, a, b, c, 4.0, 20.0);
  }
  return s.about_centre();
}

MassProperties shell_mass_properties(const TriangleMesh& mesh, double areal_density,
                                     std::size_t first, std::size_t last) {
  Moments s;
  for (std::size_t t = first; t < last && t < mesh.triangles.size(); ++t) {
    const TriangleIndices& i = mesh.triangles[t];
    const Vec3& a = mesh.vertices[i[0]];
    const Vec3& b = mesh.vertices[i[1]];
    const Vec3& c = mesh.vertices[i[2]];
    s.add(areal_density * 0.5 * norm(cross(b - a, c - a)), a, b, c, 3.0, 12.0);
  }
  return s.about_centre();
}

}  // namespace clod
