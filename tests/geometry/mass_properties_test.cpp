// Mass properties against the closed forms of a box: solid (m a²/6 about the centre for a cube,
// (b² + c²) m/12 for a box) and shell (a cube's six faces: I = 5 m a²/18 about the centre).
#include "geometry/mass_properties.hpp"

#include <gtest/gtest.h>

#include "test_meshes.hpp"

namespace clod {
namespace {

TEST(MassProperties, ASolidBoxHasTheTextbookMassCentreAndInertia) {
  TriangleMesh box = test::cube(1.0);
  scale(box, Vec3{0.2, 0.3, 0.5});
  translate(box, {1.0, -2.0, 0.5});
  const MassProperties p = solid_mass_properties(box, 7800.0);
  const double m = 7800.0 * 0.2 * 0.3 * 0.5;
  EXPECT_NEAR(p.mass, m, 1e-9 * m);
  EXPECT_NEAR(norm(p.centre - Vec3{1.1, -1.85, 0.75}), 0.0, 1e-12);
  EXPECT_NEAR(p.ixx, m * (0.3 * 0.3 + 0.5 * 0.5) / 12.0, 1e-9 * m);
  EXPECT_NEAR(p.iyy, m * (0.2 * 0.2 + 0.5 * 0.5) / 12.0, 1e-9 * m);
  EXPECT_NEAR(p.izz, m * (0.2 * 0.2 + 0.3 * 0.3) / 12.0, 1e-9 * m);
  EXPECT_NEAR(p.ixy, 0.0, 1e-12 * m);
  EXPECT_NEAR(p.ixz, 0.0, 1e-12 * m);
  EXPECT_NEAR(p.iyz, 0.0, 1e-12 * m);
}

TEST(MassProperties, AShellCubeHasFiveEighteenthsOfMASquared) {
  TriangleMesh cube = test::cube(2.0);
  const MassProperties p = shell_mass_properties(cube, 3.0, 0, cube.triangles.size());
  const double m = 3.0 * 6.0 * 4.0;
  EXPECT_NEAR(p.mass, m, 1e-12 * m);
  EXPECT_NEAR(norm(p.centre - Vec3{1, 1, 1}), 0.0, 1e-12);
  for (const double i : {p.ixx, p.iyy, p.izz}) EXPECT_NEAR(i, 5.0 * m * 4.0 / 18.0, 1e-9 * m);
  // Leaving out the two faces normal to z (the first four triangles) leaves four side faces:
  // about z, each is a plate of its own inertia plus its offset: m_f (a²/12 + a²/4).
  const MassProperties sides = shell_mass_properties(cube, 3.0, 4, cube.triangles.size());
  const double mf = 3.0 * 4.0;
  EXPECT_NEAR(sides.mass, 4.0 * mf, 1e-12);
  EXPECT_NEAR(sides.izz, 4.0 * mf * (4.0 / 12.0 + 1.0), 1e-9 * mf);
}

}  // namespace
}  // namespace clod
