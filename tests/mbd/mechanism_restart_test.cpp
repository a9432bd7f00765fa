// Restart of a run with a mechanism (issue 12, item 2): the checkpoint carries MuJoCo's state
// and the coupling's, and a run restarted from it ends bit for bit where the uninterrupted run
// ends: particles, joints, and the whole final checkpoint. A checkpoint is refused for a scene
// whose mechanism differs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mbd/mujoco_mechanism.hpp"

namespace fs = std::filesystem;

namespace clod {
namespace {

// A cart on a driven slide carries a flap on a hinge, sprung against its limit as the seeder's
// jaw is, and a second hinge tied to the first by an equality constraint, so that MuJoCo's
// constraint solver is at work. A box resting on a floor, with four frictional contacts, keeps
// that solver iterating to its tolerance, not to an exact answer, so that its warm start shows
// in the bits. Particles fall on the flap off its axis, lift it off the limit and turn it.
const char* kMjcf = R"(<mujoco>
  <option timestep="2e-5"/>
  <worldbody>
  <geom name="floor" type="plane" size="0.2 0.2 0.01" pos="0 0 -0.1" friction="0.6"/>
  <body name="puck" pos="0.1 0 -0.0985">
    <freejoint/>
    <geom type="box" size="0.003 0.003 0.0015" mass="0.001" friction="0.6"/>
  </body>
  <body name="cart">
    <joint name="travel" type="slide" axis="1 0 0"/>
    <geom type="box" size="0.002 0.002 0.002" pos="0 0 0.02" mass="0.05"/>
    <body name="flap">
      <joint name="hinge" type="hinge" axis="0 1 0" damping="0.0005" stiffness="0.02"
             springref="-0.05" limited="true" range="-0.005 0.5"/>
      <geom type="box" size="0.01 0.01 0.001" pos="0 0 -0.001" mass="0.01"/>
    </body>
    <body name="twin" pos="0 0 0.03">
      <joint name="follow" type="hinge" axis="0 1 0"/>
      <geom type="box" size="0.005 0.005 0.001" mass="0.002"/>
    </body>
  </body></worldbody>
  <equality><joint joint1="follow" joint2="hinge"/></equality>
</mujoco>)";

const char* kScene = R"(simulation: {time_step: 1.0e-5, end_time: 0.01, seed: 5}
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.3}
  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.3}
interactions:
  - {materials: [soil, soil], restitution: 0.5, static_friction: 0.5}
  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.5}
meshes:
  - {name: flap, shape: {kind: plate, length: 0.02, width: 0.02, thickness: 0.002}, material: steel}
particles:
  # Resting on the flap (just touching its top at z = 0) from the start, so that the flap
  # carries particles at every step, and any restart error in its pose or wrench shows.
  - {position: [0.002, 0.0, 0.00099], radius: 1.0e-3, material: soil}
  - {position: [0.005, 0.0, 0.00099], radius: 1.0e-3, material: soil}
  - {position: [0.008, 0.0, 0.00099], radius: 1.0e-3, material: soil}
  - {position: [0.003, 0.005, 0.00099], radius: 1.0e-3, material: soil}
  - {position: [0.006, -0.005, 0.00099], radius: 1.0e-3, material: soil}
  - {position: [-0.004, 0.0, 0.00099], radius: 1.0e-3, material: soil}
  - box: {min: [0.001, -0.008, 0.0025], max: [0.009, 0.008, 0.008]}
    count: 40
    material: soil
    radius: {distribution: uniform, min: 0.8e-3, max: 1.0e-3}
    velocity: [0, 0, -1]
mechanism:
  mjcf: flap.xml
  coupling_interval: 5.0e-5
  bodies: {flap: flap}
  drives: [{joint: travel, rate: 0.1}]
output: {interval: 0.0025, particles_csv: true}
)";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  return rows;
}

/// Rows of the last frame of a particles.csv, as text (bit-exact: shortest round-trip digits).
std::vector<std::string> last_frame(const fs::path& csv) {
  std::vector<std::string> rows, all = lines(csv);
  std::string time;
  for (std::size_t k = 1; k < all.size(); ++k) {
    const std::string t = all[k].substr(0, all[k].find(','));
    if (t != time) {
      rows.clear();
      time = t;
    }
    rows.push_back(all[k]);
  }
  return rows;
}

/// "" if the two lists of rows are the same, else the first row where they differ (a failure
/// then shows one row, not two files).
std::string first_difference(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
    const std::string x = k < a.size() ? a[k] : "(none)", y = k < b.size() ? b[k] : "(none)";
    if (x != y) return "row " + std::to_string(k) + ":\n  " + x + "\n  " + y;
  }
  return "";
}

class MechanismRestart : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("clod_mechanism_restart_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "flap.xml") << kMjcf;
    std::ofstream(dir_ / "scene.yaml") << kScene;
    ASSERT_EQ(run("--out " + (dir_ / "whole").string()), 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static int run(const std::string& args, const fs::path& scene = dir_ / "scene.yaml") {
    const std::string command = std::string(CLOD_BINARY) + " run " + scene.string() + " -q " +
                                args + " > " + (dir_ / "log.txt").string() + " 2>&1";
    return WEXITSTATUS(std::system(command.c_str()));
  }
  static std::string log() { return read(dir_ / "log.txt"); }

  // Runs to `split` s, restarts from there to the end, and checks the end against `whole`.
  static void expect_restart_matches(const std::string& name, const std::string& split) {
    const fs::path first = dir_ / (name + "_first"), second = dir_ / (name + "_second");
    ASSERT_EQ(run("--out " + first.string() + " --set simulation.end_time=" + split), 0) << log();
    ASSERT_EQ(run("--out " + second.string() + " --restart " +
                  (first / "checkpoint" / "final.ckpt").string()),
              0)
        << log();
    const fs::path whole = dir_ / "whole";
    const auto particles = last_frame(whole / "particles.csv");
    ASSERT_EQ(particles.size(), 46u);
    EXPECT_EQ(first_difference(particles, last_frame(second / "particles.csv")), "");
    // mechanism.csv: the restarted run's rows continue the interrupted run's, and together
    // they are the uninterrupted run's, joint positions and rates to the last bit.
    std::vector<std::string> joined = lines(first / "mechanism.csv");
    const std::vector<std::string> after = lines(second / "mechanism.csv");
    ASSERT_FALSE(after.empty());
    EXPECT_EQ(after.front(), joined.front());  // the same header
    joined.insert(joined.end(), after.begin() + 1, after.end());
    const std::vector<std::string> expected = lines(whole / "mechanism.csv");
    ASSERT_GT(expected.size(), 100u);
    EXPECT_EQ(first_difference(joined, expected), "");
    // The whole state, MuJoCo's included: the two final checkpoints are the same bytes.
    EXPECT_TRUE(read(whole / "checkpoint" / "final.ckpt") ==
                read(second / "checkpoint" / "final.ckpt"));
  }

  static fs::path dir_;
};

fs::path MechanismRestart::dir_;

TEST_F(MechanismRestart, TheFlapTurnsSoTheTestMeansSomething) {
  // The particles reach the flap and turn it, and the slide is driven: a restart that lost
  // any of that state would show.
  const std::vector<std::string> rows = lines(dir_ / "whole" / "mechanism.csv");
  ASSERT_GT(rows.size(), 2u);
  std::stringstream last(rows.back());
  std::vector<double> v;
  std::string cell;
  while (std::getline(last, cell, ',')) v.push_back(std::stod(cell));
  ASSERT_GE(v.size(), 7u);              // time, travel (2), hinge (2), follow (2), ...
  EXPECT_NEAR(v[1], 0.1 * v[0], 1e-9);  // the driven slide
  EXPECT_GT(std::abs(v[3]), 1e-4);      // the hinge turned
  EXPECT_NEAR(v[5], v[3], 1e-3);        // the twin follows through the equality constraint
}

TEST_F(MechanismRestart, AtAnExchangeEndsBitForBitAsTheUninterruptedRun) {
  expect_restart_matches("exchange", "0.005");
}

TEST_F(MechanismRestart, BetweenExchangesEndsBitForBitAsTheUninterruptedRun) {
  // 503 steps: 3 steps into a 5-step coupling interval, with the wrench sums half made and the
  // meshes moving on from the last exchange's sample.
  expect_restart_matches("between", "0.00503");
}

TEST_F(MechanismRestart, ACheckpointIsRefusedForADifferentMechanism) {
  const std::string ckpt = (dir_ / "whole" / "checkpoint" / "final.ckpt").string();
  // The scene's mechanism: section changed (the scene digest).
  EXPECT_EQ(run("--out " + (dir_ / "interval").string() + " --restart " + ckpt +
                " --set simulation.end_time=0.02 --set mechanism.coupling_interval=1.0e-4"),
            2)
      << log();
  EXPECT_FALSE(fs::exists(dir_ / "interval"));
  // The MJCF file changed, the scene not: the compiled model's digest, even with
  // --allow-scene-change, since no MuJoCo state of one model fits another.
  const fs::path other = dir_ / "other";
  fs::create_directories(other);
  std::string mjcf = kMjcf;
  mjcf.replace(mjcf.find("stiffness=\"0.02\""), 16, "stiffness=\"0.03\"");
  std::ofstream(other / "flap.xml") << mjcf;
  std::ofstream(other / "scene.yaml") << kScene;
  EXPECT_EQ(run("--out " + (dir_ / "edited").string() + " --restart " + ckpt +
                    " --set simulation.end_time=0.02 --allow-scene-change",
                other / "scene.yaml"),
            2);
  EXPECT_NE(log().find("another mechanism model"), std::string::npos) << log();
  EXPECT_FALSE(fs::exists(dir_ / "edited"));
  // A scene without the mechanism.
  std::string without = kScene;
  without.erase(without.find("mechanism:"), without.find("output:") - without.find("mechanism:"));
  std::ofstream(other / "plain.yaml") << without;
  EXPECT_EQ(run("--out " + (dir_ / "plain").string() + " --restart " + ckpt +
                    " --set simulation.end_time=0.02 --allow-scene-change",
                other / "plain.yaml"),
            2);
  EXPECT_NE(log().find("the scene has none"), std::string::npos) << log();
  EXPECT_FALSE(fs::exists(dir_ / "plain"));
}

TEST(MujocoMechanismState, RestoredIntoAFreshModelAdvancesToTheSameBits) {
  const fs::path dir =
      fs::temp_directory_path() / ("clod_mujoco_state_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "flap.xml") << kMjcf;
  const std::string file = (dir / "flap.xml").string();
  const std::vector<JointDrive> drives = {{"travel", 0.1, 0.0}};
  MujocoMechanism a(file, {0, 0, -9.81}, drives), b(file, {0, 0, -9.81}, drives);
  const int flap = a.body("flap");
  a.set_body_wrench(flap, {0, 0, -0.05}, {0, 0.001, 0});
  a.advance(1e-3);
  b.restore(a.save());
  for (MujocoMechanism* m : {&a, &b}) {
    m->set_body_wrench(flap, {0, 0, -0.02}, {0, -0.0005, 0});
    m->advance(1e-3);
  }
  const MujocoState sa = a.save(), sb = b.save();
  EXPECT_EQ(sa.time, sb.time);
  EXPECT_EQ(sa.qpos, sb.qpos);
  EXPECT_EQ(sa.qvel, sb.qvel);
  EXPECT_EQ(sa.qacc_warmstart, sb.qacc_warmstart);
  const BodyVelocity va = a.body_velocity(flap), vb = b.body_velocity(flap);
  EXPECT_EQ(va.angular.y, vb.angular.y);
  EXPECT_EQ(a.body_pose(flap).orientation.y, b.body_pose(flap).orientation.y);
  // Another model is refused.
  std::string mjcf = kMjcf;
  mjcf.replace(mjcf.find("mass=\"0.01\""), 11, "mass=\"0.02\"");
  std::ofstream(dir / "heavier.xml") << mjcf;
  MujocoMechanism c((dir / "heavier.xml").string(), {0, 0, -9.81}, drives);
  EXPECT_THROW(c.restore(sa), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace clod
