// The scene's mechanism: section: what it reads, and the errors a user gets for a missing
// MJCF file, a mesh that does not exist, a mesh that also has a motion of its own, and names
// the MJCF model does not have (from clod run, with the model's own names listed).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/scene_error.hpp"
#include "io/scene_spec.hpp"
#include "support/scratch_path.hpp"

namespace fs = std::filesystem;

namespace clod {
namespace {

const char* kMjcf = R"(<mujoco><worldbody><body name="flap" pos="0 0 0.01">
  <joint name="hinge" type="hinge" axis="0 1 0" damping="0.01"/>
  <geom type="box" size="0.01 0.01 0.001" mass="0.01"/></body></worldbody></mujoco>)";

std::string scene(const std::string& mechanism, const std::string& motion = "") {
  return "simulation: {time_step: 1.0e-6, end_time: 1.0e-5}\n"
         "materials: {soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.3},"
         " steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.3}}\n"
         "interactions: [{materials: [soil, soil], restitution: 0.5},"
         " {materials: [soil, steel], restitution: 0.5}]\n"
         "meshes: [{name: flap, shape: {kind: plate, length: 0.02, width: 0.02, thickness: "
         "0.002}, material: steel" +
         motion + "}]\n" +
         "particles: [{position: [0, 0, 0.02], radius: 0.001, material: soil}]\n" + mechanism;
}

std::string error_of(const std::string& text, const std::string& file) {
  try {
    parse_scene(text, file);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

class MechanismScene : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_path("mechanism_scene");
    fs::create_directories(dir_);
    std::ofstream(dir_ / "flap.xml") << kMjcf;
    file_ = (dir_ / "scene.yaml").string();
  }
  fs::path dir_;
  std::string file_;
};

TEST_F(MechanismScene, ReadsTheSection) {
  const SceneSpec s = parse_scene(
      scene("mechanism: {mjcf: flap.xml, coupling_interval: 2.0e-6, bodies: {flap: flap},"
            " drives: [{joint: hinge, rate: 0.5, start_time: 1.0e-6}]}\n"),
      file_);
  ASSERT_TRUE(s.mechanism);
  EXPECT_EQ(s.mechanism->mjcf_path, (dir_ / "flap.xml").string());
  EXPECT_DOUBLE_EQ(s.mechanism->coupling_interval, 2e-6);
  ASSERT_EQ(s.mechanism->bodies.size(), 1u);
  EXPECT_EQ(s.mechanism->bodies[0].second, "flap");
  ASSERT_EQ(s.mechanism->drives.size(), 1u);
  EXPECT_DOUBLE_EQ(s.mechanism->drives[0].rate, 0.5);
}

TEST_F(MechanismScene, ErrorsNameTheKeyAndTheFix) {
  std::string e = error_of(scene("mechanism: {mjcf: none.xml, bodies: {flap: flap}}\n"), file_);
  EXPECT_NE(e.find("mjcf"), std::string::npos) << e;
  EXPECT_NE(e.find("none.xml"), std::string::npos) << e;
  e = error_of(scene("mechanism: {mjcf: flap.xml, bodies: {lid: flap}}\n"), file_);
  EXPECT_NE(e.find("no mesh named 'lid'"), std::string::npos) << e;
  EXPECT_NE(e.find("flap"), std::string::npos) << e;
  e = error_of(scene("mechanism: {mjcf: flap.xml, bodies: {flap: flap}}\n",
                     ", motion: {translation: {velocity: [1, 0, 0]}}"),
               file_);
  EXPECT_NE(e.find("motion"), std::string::npos) << e;
  e = error_of(scene("mechanism: {mjcf: flap.xml, bodies: {flap: flap}, gears: 2}\n"), file_);
  EXPECT_NE(e.find("gears"), std::string::npos) << e;
}

TEST_F(MechanismScene, RunNamesTheModelsBodiesForAWrongOne) {
  std::ofstream(file_) << scene("mechanism: {mjcf: flap.xml, bodies: {flap: lid}}\n");
  const fs::path log = dir_ / "run.log";
  const std::string command = std::string(CLOD_BINARY) + " run " + file_ + " --out " +
                              (dir_ / "out").string() + " --overwrite -q > " + log.string() +
                              " 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(command.c_str())), 2);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("no body named 'lid'; the mechanism has world, flap"),
            std::string::npos)
      << text.str();
}

}  // namespace
}  // namespace clod
