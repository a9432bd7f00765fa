// Particle-triangle contacts: a tessellated plane acts like the analytic plane (no double force
// at shared edges and vertices, smooth force while rolling across them), history survives the
// move from one triangle to the next, a moving tool pushes and feels the reaction, and a sphere
// dropped into a funnel stays in it.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/shapes.hpp"
#include "support/two_body.hpp"

namespace clod {
namespace {

/// A square grid of n x n cells (2 n^2 triangles) in the plane z = 0, normals +z.
TriangleMesh tessellated_plane(double half, int n) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.vertices.push_back({-half + 2 * half * i / n, -half + 2 * half * j / n, 0});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto v = [&](int a, int b) { return static_cast<std::uint32_t>(b * (n + 1) + a); };
      m.triangles.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      m.triangles.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
    }
  return m;
}

MeshBody body(TriangleMesh mesh, int material = 1) {
  MeshBody b;
  b.name = "tool";
  b.local = std::move(mesh);
  b.material = material;
  return b;
}

Interaction soil_on_steel() {
  Interaction in;
  in.restitution = 0.3;
  in.static_friction = 0.5;
  in.rolling_friction = 0.1;
  return in;
}

/// Settles a soil sphere at (x, y) on a surface and returns the normal force on it.
double resting_force(bool mesh, Vec3 where) {
  const double r = 1e-3;
  std::vector<PlaneWall> walls;
  if (!mesh) walls.push_back({{0, 0, 0}, {0, 0, 1}, 1, 0, {}});
  auto sim = test::make_simulation({test::soil(), test::steel()}, soil_on_steel(), walls, 2e-5,
                                   {0, 0, -9.81});
  if (mesh)
    sim->add_mesh(body(tessellated_plane(0.01, 20)));  // 1 mm cells: the sphere spans several
  sim->add_particle(test::sphere({where.x, where.y, r + 1e-6}, r));
  for (int s = 0; s < 20000; ++s) sim->step();
  return sim->particles().force[0].z;
}

TEST(MeshContact, SphereOnTessellatedPlaneFeelsTheAnalyticForce) {
  const double weight = test::sphere_mass(2600, 1e-3) * 9.81;
  const double analytic = resting_force(false, {});
  EXPECT_NEAR(analytic / weight, 1.0, 1e-3);
  // Over a face, over an edge between two triangles, and over a vertex shared by six.
  for (Vec3 at : {Vec3{0.00023, 0.00071, 0}, Vec3{0.0005, 0.0005, 0}, Vec3{0.0, 0.0, 0},
                  Vec3{0.001, 0.0003, 0}}) {
    EXPECT_NEAR(resting_force(true, at) / analytic, 1.0, 1e-3) << at.x << ", " << at.y;
  }
}

TEST(MeshContact, RollingAcrossEdgesAndVerticesKeepsASmoothNormalForce) {
  const double r = 1e-3;
  Interaction in = soil_on_steel();
  in.rolling_friction = 0.0;  // keeps rolling across many cells
  auto sim = test::make_simulation({test::soil(), test::steel()}, in, {}, 2e-5, {0, 0, -9.81});
  sim->add_mesh(body(tessellated_plane(0.02, 40)));
  sim->add_particle(test::sphere({-0.012, -0.0101, r + 1e-6}, r));
  for (int s = 0; s < 20000; ++s) sim->step();  // settle
  const double weight = test::sphere_mass(2600, r) * 9.81;
  // Roll diagonally across the grid: it crosses edges and passes near vertices.
  sim->particles().velocity[0] = {0.05, 0.04, 0};
  sim->particles().angular_velocity[0] = {-0.04 / r, 0.05 / r, 0};
  double worst = 0.0, travelled_x = sim->particles().position[0].x;
  for (int s = 0; s < 15000; ++s) {
    sim->step();
    worst = std::max(worst, std::fabs(sim->particles().force[0].z / weight - 1.0));
  }
  travelled_x = sim->particles().position[0].x - travelled_x;
  EXPECT_GT(travelled_x, 0.005) << "it rolled across several cells";
  EXPECT_LT(worst, 1e-5) << "no spikes at edges or vertices";
  EXPECT_EQ(sim->active_mesh_contacts(), 1u);
}

TEST(MeshContact, MovingPlatePushesASphereAndFeelsTheReaction) {
  const double r = 1e-3;
  Interaction in = soil_on_steel();
  in.rolling_friction = 0.0;
  auto sim = test::make_simulation({test::soil(), test::steel()}, in, {}, 2e-5, {0, 0, 0});
  MeshBody plate = body(tessellated_plane(0.005, 4));
  // Rotate the plane to face +x, then move it along +x at 0.1 m/s.
  for (Vec3& v : plate.local.vertices) v = {-v.z - 0.0015, v.y, v.x};
  for (auto& t : plate.local.triangles) std::swap(t[1], t[2]);
  plate.motion.kind = PrescribedMotion::Kind::kTranslation;
  plate.motion.velocity = {0.1, 0, 0};
  sim->add_mesh(std::move(plate));
  sim->add_particle(test::sphere({0, 0, 0}, r));
  Vec3 impulse_on_particle, impulse_on_plate;
  for (int s = 0; s < 3000; ++s) {
    sim->step();
    impulse_on_particle += sim->particles().force[0] * 2e-5;
    impulse_on_plate += sim->mesh_wrench(0).force * 2e-5;
  }
  EXPECT_GT(sim->particles().velocity[0].x, 0.1) << "pushed ahead of the plate";
  EXPECT_NEAR(impulse_on_plate.x, -impulse_on_particle.x, 1e-15);
  EXPECT_NEAR(impulse_on_particle.x, test::sphere_mass(2600, r) * sim->particles().velocity[0].x,
              1e-12);
}

TEST(MeshContact, SphereDroppedIntoAFunnelStaysInside) {
  FunnelParams f;
  f.top_diameter = 0.04;
  f.bottom_diameter = 0.004;
  f.height = 0.03;
  f.segments = 32;
  f.rings = 12;
  auto sim = test::make_simulation({test::soil(), test::steel()}, soil_on_steel(), {}, 2e-5,
                                   {0, 0, -9.81});
  sim->add_mesh(body(make_funnel(f)));
  const double r = 2.5e-3;  // larger than the outlet: it must end up wedged in the cone
  sim->add_particle(test::sphere({0.004, 0.003, 0.035}, r, {0.05, 0, 0}));
  for (int s = 0; s < 50000; ++s) sim->step();
  const Vec3 x = sim->particles().position[0];
  EXPECT_GT(x.z, 0.0) << "did not fall through";
  // Inside the cone: its radius at height z is r0 + (r1 - r0) z / h.
  const double cone_radius = 0.002 + (0.02 - 0.002) * x.z / 0.03;
  EXPECT_LT(std::hypot(x.x, x.y), cone_radius);
  EXPECT_LT(norm(sim->particles().velocity[0]), 1e-3) << "at rest";
}

}  // namespace
}  // namespace clod
