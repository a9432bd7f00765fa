// Bad scenes fail with a message naming the file, the line and the key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/scene_builder.hpp"
#include "io/scene_error.hpp"
#include "io/scene_spec.hpp"

namespace clod {
namespace {

const std::string kGood = R"(simulation: {time_step: 1.0e-7, end_time: 2.0e-4, gravity: [0, 0, 0]}
materials:
  glass: {density: 2500, shear_modulus: 2.6e10, poisson: 0.25}
interactions:
  - {materials: [glass, glass], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.0, surface_energy: 0.0}
particles:
  - {material: glass, radius: 0.005, position: [0, 0, 0], velocity: [0.5, 0, 0]}
  - {material: glass, radius: 0.005, position: [0.01001, 0, 0], velocity: [-0.5, 0, 0]}
output: {interval: 1.0e-6, particles_csv: true}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    const SceneSpec scene = parse_scene(text, "bad.yaml", sets);
    build_scene(scene);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneErrors, GoodSceneBuilds) {
  const SceneSpec scene = parse_scene(kGood, "good.yaml");
  const BuiltScene built = build_scene(scene);
  EXPECT_EQ(built.simulation->particles().size(), 2u);
  EXPECT_DOUBLE_EQ(built.time_step, 1e-7);
}

TEST(SceneErrors, UnknownKeySuggestsTheClosest) {
  const std::string e = error_of(replace(kGood, "static_friction", "static_fricton"));
  EXPECT_NE(e.find("bad.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("static_fricton"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'static_friction'"), std::string::npos) << e;
}

TEST(SceneErrors, KeyGivenTwiceIsNamed) {
  // yaml-cpp would read the first and ignore the second without a word.
  const std::string e =
      error_of(replace(kGood, "end_time: 2.0e-4,", "end_time: 2.0e-4, end_time: 1.0e-4,"));
  EXPECT_NE(e.find("bad.yaml:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("simulation.end_time: key given twice"), std::string::npos) << e;
}

TEST(SceneErrors, WrongType) {
  const std::string e = error_of(replace(kGood, "density: 2500", "density: heavy"));
  EXPECT_NE(e.find("bad.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("materials.glass.density"), std::string::npos) << e;
  EXPECT_NE(e.find("number"), std::string::npos) << e;
}

TEST(SceneErrors, NegativeRadius) {
  const std::string e = error_of(
      replace(kGood, "radius: 0.005, position: [0, 0, 0]", "radius: -0.005, position: [0, 0, 0]"));
  EXPECT_NE(e.find("bad.yaml:7:"), std::string::npos) << e;
  EXPECT_NE(e.find("particles[0].radius"), std::string::npos) << e;
  EXPECT_NE(e.find("positive"), std::string::npos) << e;
}

TEST(SceneErrors, UnknownMaterial) {
  const std::string e =
      error_of(replace(kGood, "{material: glass, radius: 0.005, position: [0, 0, 0]",
                       "{material: sand, radius: 0.005, position: [0, 0, 0]"));
  EXPECT_NE(e.find("bad.yaml:7"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown material 'sand'"), std::string::npos) << e;
  EXPECT_NE(e.find("glass"), std::string::npos) << e;
}

TEST(SceneErrors, PairWithoutInteraction) {
  const std::string text =
      replace(kGood, "  glass: {density",
              "  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.3}\n  glass: {density") +
      "walls:\n  - {type: plane, point: [0, 0, -0.005], normal: [0, 0, 1], material: steel}\n";
  const std::string e = error_of(text);
  EXPECT_NE(e.find("[glass, steel]"), std::string::npos) << e;
  EXPECT_NE(e.find("interactions"), std::string::npos) << e;
}

TEST(SceneErrors, TimeStepAboveStableLimitIsRefusedUnlessAllowed) {
  const std::string big = replace(kGood, "time_step: 1.0e-7", "time_step: 3.0e-6");
  const std::string e = error_of(big);
  EXPECT_NE(e.find("simulation.time_step"), std::string::npos) << e;
  EXPECT_NE(e.find("Rayleigh"), std::string::npos) << e;
  EXPECT_EQ(error_of(big, {"simulation.allow_large_time_step=true"}), "");
}

TEST(SceneErrors, AutoTimeStepIsTwentyPercentOfRayleigh) {
  const SceneSpec scene =
      parse_scene(replace(kGood, "time_step: 1.0e-7", "time_step: auto"), "auto.yaml");
  const BuiltScene built = build_scene(scene);
  EXPECT_NEAR(built.time_step / built.rayleigh_time, 0.2, 1e-12);
  // T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766) for R = 5 mm glass
  EXPECT_NEAR(built.rayleigh_time,
              M_PI * 0.005 * std::sqrt(2500 / 2.6e10) / (0.1631 * 0.25 + 0.8766), 1e-15);
}

TEST(SceneErrors, OverridesApplyAndAreChecked) {
  const SceneSpec scene =
      parse_scene(kGood, "good.yaml", {"simulation.end_time=0.5", "particles.1.radius=0.004"});
  EXPECT_DOUBLE_EQ(scene.simulation.end_time, 0.5);
  EXPECT_DOUBLE_EQ(scene.particles[1].radius, 0.004);
  EXPECT_NE(error_of(kGood, {"particles.7.radius=1"}).find("--set"), std::string::npos);
}

TEST(SceneErrors, MissingCsvFileNamesThePath) {
  const std::string e = error_of(replace(
      kGood, "  - {material: glass, radius: 0.005, position: [0, 0, 0], velocity: [0.5, 0, 0]}",
      "  - {csv: no_such_bed.csv}"));
  EXPECT_NE(e.find("no_such_bed.csv"), std::string::npos) << e;
  EXPECT_NE(e.find("particles[0].csv"), std::string::npos) << e;
}

TEST(SceneErrors, BoxThatCannotHoldItsParticles) {
  const std::string e = error_of(replace(
      kGood, "  - {material: glass, radius: 0.005, position: [0, 0, 0], velocity: [0.5, 0, 0]}",
      "  - {box: {min: [1, 1, 1], max: [1.03, 1.03, 1.03]}, count: 500, material: glass, radius: "
      "0.005}"));
  EXPECT_NE(e.find("could place only"), std::string::npos) << e;
}

TEST(SceneErrors, MissingStlAndBadShapeParameterAreNamed) {
  const std::string with_mesh =
      kGood + "meshes:\n  - {name: tool, stl: missing_tool.stl, material: glass}\n";
  const std::string e = error_of(with_mesh);
  EXPECT_NE(e.find("meshes[0].stl"), std::string::npos) << e;
  EXPECT_NE(e.find("missing_tool.stl"), std::string::npos) << e;
  const std::string bad_param =
      kGood + "meshes:\n  - {name: tool, shape: {kind: plate, lenght: 0.1}, material: glass}\n";
  const std::string e2 = error_of(bad_param);
  EXPECT_NE(e2.find("lenght"), std::string::npos) << e2;
  EXPECT_NE(e2.find("length"), std::string::npos) << e2;
}

TEST(SceneErrors, OpenMeshDeclaredClosedIsRefused) {
  const std::string funnel =
      kGood + "meshes:\n  - {name: f, shape: {kind: funnel}, material: glass, check: closed}\n";
  const std::string e = error_of(funnel);
  EXPECT_NE(e.find("meshes[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("closed solid"), std::string::npos) << e;
}

TEST(SceneErrors, FactoryRegionOutsideTheDomain) {
  const std::string text = kGood +
                           "domain: {min: [-0.1, -0.1, -0.1], max: [0.1, 0.1, 0.1]}\n"
                           "factories:\n  - {region: {box: {min: [0, 0, 0], max: [0.05, 0.05, "
                           "0.3]}}, material: glass, count: 5, radius: 0.001}\n";
  const std::string e = error_of(text);
  EXPECT_NE(e.find("factories[0].region"), std::string::npos) << e;
  EXPECT_NE(e.find("outside domain"), std::string::npos) << e;
}

TEST(SceneErrors, YamlSyntaxErrorHasALine) {
  const std::string e = error_of(replace(kGood, "gravity: [0, 0, 0]}", "gravity: [0, 0, 0]"));
  EXPECT_NE(e.find("bad.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax"), std::string::npos) << e;
}

// No library text reaches the user: what yaml-cpp, std::stoul and std::vector would say
// ("bad conversion", "operator[] call on a scalar", "stoul", "std::bad_alloc") is a message that
// names the file, the line and the key. Each of these inputs gave such a text before.
void expect_no_library_text(const std::string& e) {
  EXPECT_FALSE(e.empty());
  for (const char* raw : {"yaml-cpp", "conversion", "operator[]", "stoul", "bad_alloc",
                          "_M_default_append", "max_size"}) {
    EXPECT_EQ(e.find(raw), std::string::npos) << raw << " in: " << e;
  }
}

TEST(SceneErrors, MaterialGivenTwiceIsNamed) {
  // The material map is read entry by entry, not through allow_only: the first used to win.
  const std::string e =
      error_of(replace(kGood, "  glass: {density: 2500, shear_modulus: 2.6e10, poisson: 0.25}\n",
                       "  glass: {density: 2500, shear_modulus: 2.6e10, poisson: 0.25}\n"
                       "  glass: {density: 1000, shear_modulus: 2.6e10, poisson: 0.25}\n"));
  EXPECT_NE(e.find("bad.yaml:4: materials.glass: key given twice"), std::string::npos) << e;
}

TEST(SceneErrors, KeyThatIsAListIsNamed) {
  const std::string e = error_of(replace(kGood, "  glass: {density", "  [glass]: {density"));
  expect_no_library_text(e);
  EXPECT_NE(e.find("bad.yaml:3: materials: a key must be a plain name"), std::string::npos) << e;
  const std::string top = error_of(replace(kGood, "particles:\n", "[particles]:\n"));
  expect_no_library_text(top);
  EXPECT_NE(top.find("bad.yaml:6:"), std::string::npos) << top;
  const std::string shape = error_of(
      kGood + "meshes:\n  - {name: tool, shape: {kind: plate, [length]: 0.1}, material: glass}\n");
  expect_no_library_text(shape);
  EXPECT_NE(shape.find("meshes[0].shape"), std::string::npos) << shape;
}

TEST(SceneErrors, MaterialNameThatIsAListIsNamed) {
  const std::string e =
      error_of(replace(kGood, "{materials: [glass, glass]", "{materials: [[glass], glass]"));
  expect_no_library_text(e);
  EXPECT_NE(e.find("bad.yaml:5: interactions[0].materials[0]: expected a single value"),
            std::string::npos)
      << e;
}

TEST(SceneErrors, SetBelowASingleValueOrAListIsNamed) {
  // yaml-cpp: "operator[] call on a scalar"; std::stoul: "stoul".
  std::string e = error_of(kGood, {"simulation.end_time.x=1"});
  expect_no_library_text(e);
  EXPECT_NE(e.find("--set simulation.end_time.x: simulation.end_time is a single value (2.0e-4)"),
            std::string::npos)
      << e;
  e = error_of(kGood, {"particles.0.radius.x=1"});
  expect_no_library_text(e);
  EXPECT_NE(e.find("particles.0.radius is a single value"), std::string::npos) << e;
  e = error_of(kGood, {"particles.99999999999999999999.radius=1"});
  expect_no_library_text(e);
  EXPECT_NE(e.find("particles has 2 entries (0 to 1), not 99999999999999999999"), std::string::npos)
      << e;
  e = error_of(kGood, {"particles.first.radius=1"});
  expect_no_library_text(e);
  EXPECT_NE(e.find("particles is a list; index its entries by number"), std::string::npos) << e;
  e = error_of(kGood, {"simulation..end_time=1"});
  EXPECT_NE(e.find("empty part"), std::string::npos) << e;
}

TEST(SceneErrors, CountBeyondTheMachinesMemoryIsNamed) {
  // count: 3000000000 ended in std::bad_alloc, count: 1000000000 in a validate that never returned.
  // (The limits themselves are scene_limits': memory, and 2^31 - 1 particles.)
  for (const char* count : {"3000000000", "1000000000"}) {
    const std::string e = error_of(replace(
        kGood, "  - {material: glass, radius: 0.005, position: [0, 0, 0], velocity: [0.5, 0, 0]}",
        std::string("  - {box: {min: [0, 0, 0], max: [10, 10, 10]}, count: ") + count +
            ", material: glass, radius: 0.005}"));
    expect_no_library_text(e);
    EXPECT_NE(e.find("bad.yaml:7: particles[0].count: "), std::string::npos) << e;
    EXPECT_NE(e.find("ower the count"), std::string::npos) << e;
  }
  const std::string factory =
      error_of(kGood +
               "factories:\n  - {region: {box: {min: [0, 0, 0], max: [0.05, 0.05, 0.05]}}, "
               "material: glass, count: 3000000000, radius: 0.001}\n");
  expect_no_library_text(factory);
  EXPECT_NE(factory.find("factories[0].count"), std::string::npos) << factory;
}

TEST(SceneErrors, InputErrorCarriesFileLineAndKey) {
  try {
    parse_scene(replace(kGood, "static_friction", "static_fricton"), "bad.yaml");
    FAIL() << "the unknown key was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.key(), "interactions[0].static_fricton");
  }
}

// The particle CSV reader (particles: - csv:, clod repose, clod density): a number field with
// text, a whole-number field out of range, a folder given as the file.
TEST(SceneErrors, ParticleCsvFieldsAreCheckedWithTheirLine) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("clod_csv_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "folder.csv");
  auto scene_with = [&](const std::string& rows) {
    std::ofstream(dir / "bed.csv") << "time,id,x,y,z,radius,material,tag\n" << rows;
    return error_of(replace(
        kGood, "  - {material: glass, radius: 0.005, position: [0, 0, 0], velocity: [0.5, 0, 0]}",
        "  - {csv: " + (dir / "bed.csv").string() + "}"));
  };
  std::string e = scene_with("0,1,0,0,zero,0.001,glass,0\n");
  expect_no_library_text(e);
  EXPECT_NE(e.find("bed.csv:2: column 'z': not a finite number: 'zero'"), std::string::npos) << e;
  e = scene_with("0,1,0,0,0,0.001,glass,1e300\n");
  EXPECT_NE(e.find("bed.csv:2: column 'tag': expected a whole number"), std::string::npos) << e;
  e = scene_with("0,2.5,0,0,0,0.001,glass,0\n");
  EXPECT_NE(e.find("bed.csv:2: column 'id': expected a whole number"), std::string::npos) << e;
  e = error_of(replace(
      kGood, "  - {material: glass, radius: 0.005, position: [0, 0, 0], velocity: [0.5, 0, 0]}",
      "  - {csv: " + (dir / "folder.csv").string() + "}"));
  EXPECT_NE(e.find("folder.csv: is a folder, not a particle CSV file"), std::string::npos) << e;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace clod
