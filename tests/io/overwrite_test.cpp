// clod run --overwrite replaces an earlier run only once the new one is known to be runnable
// and has started (issue 12, item 1). A scene that cannot run (no step to make, a time step that
// overflows, a restart whose end_time is not after its checkpoint) exits 2 and leaves the
// earlier run byte for byte as it was; so does a new run that fails before its first state is
// written (it is written into a sibling folder). A run that starts replaces the folder, keeps
// the caller's files in it, and leaves no sibling behind. clod validate refuses the same scenes
// and reports the steps a run would make.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/shell_command.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace clod {
namespace {

using Result = test::CommandResult;
using test::read_text;

/// Every file and folder under `dir`, with the files' bytes: what "untouched" compares.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(e.path(), dir).string();
    files[name] = e.is_directory() ? std::string("<folder>") : read_text(e.path());
  }
  return files;
}

/// The entries that differ between two snapshots (added, removed or changed), for the message.
std::string differences(const std::map<std::string, std::string>& before,
                        const std::map<std::string, std::string>& after) {
  std::string names;
  for (const auto& [name, bytes] : before) {
    const auto it = after.find(name);
    if (it == after.end())
      names += " -" + name;
    else if (it->second != bytes)
      names += " ~" + name;
  }
  for (const auto& [name, bytes] : after)
    if (!before.count(name)) names += " +" + name;
  return names;
}

// Two spheres of a soft material in a head-on impact: a time step of about 17 us (time_step:
// auto), 118 steps to end_time.
constexpr const char* kScene =
    R"(simulation: {time_step: auto, end_time: 2.0e-3, gravity: [0, 0, 0]}
materials:
  soil: {density: 2500, shear_modulus: 1.0e8, poisson: 0.25}
interactions:
  - {materials: [soil, soil], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.0, surface_energy: 0.0}
particles:
  - {material: soil, radius: 0.005, position: [0, 0, 0], velocity: [0.5, 0, 0]}
  - {material: soil, radius: 0.005, position: [0.01001, 0, 0], velocity: [-0.5, 0, 0]}
output: {interval: 1.0e-4, particles_csv: true}
)";

class Overwrite : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("clod_overwrite_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "scene.yaml") << kScene;
    scene_ = (dir_ / "scene.yaml").string();
    out_ = dir_ / "run";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // `clod ARGS` in a shell (ARGS as written, after `prefix`), with its status, stdout, stderr.
  Result clod(const std::string& args, const std::string& prefix = "") const {
    return test::run_shell(prefix + std::string(CLOD_BINARY) + " " + args, dir_ / "stdout",
                           dir_ / "stderr");
  }
  // clod run of the scene into run/, with `extra` options.
  Result run(const std::string& extra = "") const {
    return clod("run " + scene_ + " --out " + out_.string() + " -q " + extra);
  }
  // The entries beside run/ other than the scene, run/ and the captured output: siblings left
  // behind by an overwrite.
  std::vector<std::string> siblings() const {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
      const std::string name = e.path().filename().string();
      if (name != "scene.yaml" && name != "run" && name != "stdout" && name != "stderr" &&
          name != "ckpt")
        names.push_back(name);
    }
    return names;
  }
  nlohmann::json record() const { return nlohmann::json::parse(read_text(out_ / "run.json")); }

  fs::path dir_, out_;
  std::string scene_;
};

TEST_F(Overwrite, ARunWithNoStepKeepsTheEarlierRun) {
  ASSERT_EQ(run().code, 0);
  const auto before = snapshot(out_);
  ASSERT_TRUE(before.count("checkpoint/final.ckpt"));
  // 1e-6 s is a sixteenth of the time step: not one step to run.
  const Result r = run("--overwrite --set simulation.end_time=1e-6");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("no step"), std::string::npos) << r.err;
  EXPECT_EQ(differences(before, snapshot(out_)), "");
  EXPECT_TRUE(siblings().empty());
}

TEST_F(Overwrite, ATimeStepThatOverflowsKeepsTheEarlierRun) {
  ASSERT_EQ(run().code, 0);
  const auto before = snapshot(out_);
  // A shear modulus of 1e308 makes the Rayleigh time, and with it the time step, 1e-155 s.
  Result r = run("--overwrite --set materials.soil.shear_modulus=1e308");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("time step"), std::string::npos) << r.err;
  EXPECT_EQ(differences(before, snapshot(out_)), "");
  // A density of 1e-300 with a shear modulus of 1e300: the time step underflows to 0.
  r = run(
      "--overwrite --set materials.soil.shear_modulus=1e300 --set materials.soil.density=1e-300");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("time step"), std::string::npos) << r.err;
  EXPECT_EQ(differences(before, snapshot(out_)), "");
  EXPECT_TRUE(siblings().empty());
}

TEST_F(Overwrite, ARestartWithNoStepLeftKeepsTheEarlierRun) {
  ASSERT_EQ(run("--set simulation.end_time=1e-3").code, 0);
  const auto before = snapshot(out_);
  const std::string ckpt = (out_ / "checkpoint" / "final.ckpt").string();
  // At, then before, the checkpoint's time: nothing to run.
  for (const char* end : {"1e-3", "5e-4"}) {
    const Result r =
        run("--overwrite --restart " + ckpt + " --set simulation.end_time=" + std::string(end));
    EXPECT_EQ(r.code, 2) << end << ": " << r.err;
    EXPECT_NE(r.err.find("already at t = "), std::string::npos) << r.err;
    EXPECT_EQ(differences(before, snapshot(out_)), "") << end;
  }
  // A restart that changes the physics is refused before the folder is touched, too.
  const Result changed =
      run("--overwrite --restart " + ckpt + " --set interactions.0.static_friction=0.5");
  EXPECT_EQ(changed.code, 2) << changed.err;
  EXPECT_EQ(differences(before, snapshot(out_)), "");
  EXPECT_TRUE(siblings().empty());
  // The restart that can run replaces the folder it was read from.
  const Result r = run("--overwrite --restart " + ckpt);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(record()["status"], "finished");
  EXPECT_EQ(record()["restarted_from"], ckpt);
  EXPECT_EQ(record()["final"]["steps"], record()["planned_steps"]);
  EXPECT_TRUE(siblings().empty());
}

TEST_F(Overwrite, ARunThatFailsBeforeItsFirstStateKeepsTheEarlierRun) {
  ASSERT_EQ(run().code, 0);
  std::ofstream(out_ / "notes.txt") << "the caller's file\n";
  const auto before = snapshot(out_);
  // A file size limit of 512 bytes (SIGXFSZ ignored, so writes fail instead of killing the
  // process): the new run's first files cannot be written, it fails with exit 4 (a fault of the
  // machine), and nothing of the earlier run is lost.
  const Result r = clod("run " + scene_ + " --out " + out_.string() + " -q --overwrite",
                        "trap '' XFSZ; ulimit -f 1; ");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_EQ(differences(before, snapshot(out_)), "");
  EXPECT_TRUE(siblings().empty());
}

TEST_F(Overwrite, AnOverwriteReplacesTheFolderAndLeavesNoSibling) {
  ASSERT_EQ(run("--set output.vtk=true").code, 0);
  ASSERT_TRUE(fs::exists(out_ / "particles" / "particles_000000.vtu"));
  std::ofstream(out_ / "notes.txt") << "the caller's file\n";
  // The caller's log in the folder, open while the run replaces it (as clod calibrate's and
  // clod holeform's run.log are).
  const std::string command = std::string(CLOD_BINARY) + " run " + scene_ + " --out " +
                              out_.string() + " --overwrite --set simulation.end_time=1e-3 > " +
                              (out_ / "run.log").string() + " 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(command.c_str())), 0) << read_text(out_ / "run.log");
  EXPECT_EQ(record()["status"], "finished");
  EXPECT_EQ(record()["end_time"], 1e-3);
  // Nothing of the earlier run is left: its VTK frames are gone, the checkpoint is the new one.
  EXPECT_FALSE(fs::exists(out_ / "particles"));
  EXPECT_FALSE(fs::exists(out_ / "particles.pvd"));
  EXPECT_TRUE(fs::exists(out_ / "checkpoint" / "final.ckpt"));
  EXPECT_TRUE(fs::exists(out_ / "scene.yaml"));
  // What is not Clod's stays, the log with the whole run's output in it.
  EXPECT_EQ(read_text(out_ / "notes.txt"), "the caller's file\n");
  EXPECT_NE(read_text(out_ / "run.log").find("clod run: "), std::string::npos)
      << read_text(out_ / "run.log");
  EXPECT_TRUE(siblings().empty()) << siblings().front();
  // --overwrite of a folder that does not exist yet is a plain run.
  fs::remove_all(out_);
  ASSERT_EQ(run("--overwrite").code, 0);
  EXPECT_EQ(record()["status"], "finished");
  EXPECT_TRUE(siblings().empty());
}

TEST_F(Overwrite, AFolderThatCannotBeReplacedIsRefusedBeforeTheRun) {
  ASSERT_EQ(run().code, 0);
  const auto before = snapshot(out_);
  // Without --overwrite: refused, exit 3.
  EXPECT_EQ(run().code, 3);
  // The working directory inside the folder: replacing it would leave the shell in a deleted
  // folder.
  const Result inside =
      clod("run " + scene_ + " --out . -q --overwrite", "cd " + out_.string() + " && ");
  EXPECT_EQ(inside.code, 2) << inside.err;
  EXPECT_NE(inside.err.find("working directory"), std::string::npos) << inside.err;
  EXPECT_EQ(differences(before, snapshot(out_)), "");
  // A file as --out.
  std::ofstream(dir_ / "ckpt") << "not a folder\n";
  const Result file = clod("run " + scene_ + " --out " + (dir_ / "ckpt").string() + " --overwrite");
  EXPECT_EQ(file.code, 2) << file.err;
  EXPECT_EQ(read_text(dir_ / "ckpt"), "not a folder\n");
  EXPECT_TRUE(siblings().empty());
}

TEST_F(Overwrite, ValidateRefusesWhatRunRefusesAndCountsTheSteps) {
  Result r = clod("validate " + scene_);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(run().code, 0);
  const long long whole = record()["planned_steps"].get<long long>();
  EXPECT_NE(r.out.find(", " + std::to_string(whole) + " steps"), std::string::npos) << r.out;
  ASSERT_EQ(run("--overwrite --set simulation.end_time=1e-3").code, 0);
  const long long half = record()["planned_steps"].get<long long>();
  for (const char* bad :
       {"--set simulation.end_time=1e-6", "--set materials.soil.shear_modulus=1e308",
        "--set materials.soil.shear_modulus=1e300 --set materials.soil.density=1e-300"}) {
    r = clod("validate " + scene_ + " " + bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
    EXPECT_EQ(r.out.find("valid"), std::string::npos) << bad << ": " << r.out;
  }
  // A restart: the steps left after the checkpoint; none left is refused.
  const std::string ckpt = (out_ / "checkpoint" / "final.ckpt").string();
  r = clod("validate " + scene_ + " --restart " + ckpt);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find(", " + std::to_string(whole - half) + " steps (from the checkpoint's step " +
                       std::to_string(half)),
            std::string::npos)
      << r.out;
  r = clod("validate " + scene_ + " --restart " + ckpt + " --set simulation.end_time=5e-4");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.err.find("already at t = "), std::string::npos) << r.err;
  r = clod("validate " + scene_ + " --restart " + ckpt +
           " --set interactions.0.static_friction=0.5");
  EXPECT_EQ(r.code, 2) << r.out;
  // The output folder, checked as clod run checks it, and left as it was.
  const auto before = snapshot(out_);
  EXPECT_EQ(clod("validate " + scene_ + " --out " + out_.string()).code, 3);
  EXPECT_EQ(clod("validate " + scene_ + " --out " + out_.string() + " --overwrite").code, 0);
  EXPECT_EQ(differences(before, snapshot(out_)), "");
  EXPECT_TRUE(siblings().empty());
}

}  // namespace
}  // namespace clod
