// Punches in scene files: `shape: {kind: punch-bionic, mapping: stretched}` reaches the
// generator (a word as well as numbers), and a word where a number belongs, a key of another
// kind or an unknown mapping fails naming the entry and the key.
#include <gtest/gtest.h>

#include <string>

#include "geometry/shapes.hpp"
#include "io/mesh_builder.hpp"
#include "io/scene_error.hpp"
#include "io/scene_spec.hpp"

namespace clod {
namespace {

const std::string kScene = R"(simulation: {time_step: 1.0e-7, end_time: 2.0e-4, gravity: [0, 0, 0]}
materials:
  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.3}
interactions:
  - {materials: [steel, steel], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.0, surface_energy: 0.0}
particles:
  - {material: steel, radius: 0.001, position: [0.5, 0.5, 0.5]}
output: {interval: 1.0e-6}
meshes:
)";

TriangleMesh mesh_of(const std::string& entry) {
  const SceneSpec scene = parse_scene(kScene + "  - " + entry + "\n", "punch.yaml");
  return build_mesh(scene.meshes.at(0));
}

std::string error_of(const std::string& entry) {
  try {
    mesh_of(entry);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(PunchShapes, WordsAndNumbersReachTheGenerator) {
  BionicPunchParams stretched;
  stretched.mapping = BionicMapping::stretched;
  stretched.tip_width = 0.002;
  const TriangleMesh m = mesh_of(
      "{name: p, material: steel, shape: {kind: punch-bionic, mapping: stretched, tip_width: "
      "0.002}}");
  EXPECT_EQ(signed_volume(m), signed_volume(make_bionic_punch(stretched)));
  ConePunchParams frustum;
  frustum.tip_width = 0.02;
  EXPECT_EQ(signed_volume(mesh_of("{name: p, material: steel, shape: {kind: punch-cone, "
                                  "tip_width: 0.02}}")),
            signed_volume(make_cone_punch(frustum)));
  SquarePunchParams flat;
  flat.tip_length = 0.0;
  EXPECT_EQ(signed_volume(mesh_of("{name: p, material: steel, shape: {kind: punch-square, "
                                  "tip_length: 0}}")),
            signed_volume(make_square_punch(flat)));
}

TEST(PunchShapes, RefusalsNameTheEntryAndKey) {
  std::string e =
      error_of("{name: p, material: steel, shape: {kind: punch-bionic, mapping: wavy}}");
  EXPECT_NE(e.find("meshes[0].shape.mapping: unknown mapping 'wavy'"), std::string::npos) << e;
  e = error_of("{name: p, material: steel, shape: {kind: punch-square, mapping: equal}}");
  EXPECT_NE(e.find("shape.mapping: not a parameter of the square punch"), std::string::npos) << e;
  e = error_of("{name: p, material: steel, shape: {kind: punch-cone, tip_width: wide}}");
  EXPECT_NE(e.find("shape.tip_width: expected a number, got 'wide'"), std::string::npos) << e;
  e = error_of("{name: p, material: steel, shape: {kind: plate, length: long}}");
  EXPECT_NE(e.find("shape.length: expected a number, got 'long'"), std::string::npos) << e;
  e = error_of("{name: p, material: steel, shape: {kind: punch-cone, tip_width: 0.05}}");
  EXPECT_NE(e.find("cone_punch.tip_width"), std::string::npos) << e;
}

}  // namespace
}  // namespace clod
