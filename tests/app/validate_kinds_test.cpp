// clod validate on the files that are not scenes: a calibration file and a hole-forming
// experiment are checked as clod calibrate and clod holeform check them before their first run
// (exit 0 and a summary, or exit 2 naming the file, line and key), without running anything.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/validate_kinds.hpp"
#include "support/shell_command.hpp"

namespace fs = std::filesystem;

namespace clod {
namespace {

using Result = test::CommandResult;
using test::read_text;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const std::string kSource = CLOD_SOURCE_DIR;
const std::string kCalibration = kSource + "/tests/calibrate/data/tiny_calibration.yaml";
const std::string kPile = kSource + "/tests/calibrate/data/tiny_pile.yaml";
const std::string kExperiment = kSource + "/tests/mbd/data/tiny_holeform.yaml";
const std::string kBed = kSource + "/tests/mbd/data/tiny_bed.yaml";

class ValidateKinds : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("clod_validate_kinds_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result validate(const std::string& args) const {
    return test::run_shell(std::string(CLOD_BINARY) + " validate " + args, dir_ / "out",
                           dir_ / "err");
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }

  fs::path dir_;
};

TEST_F(ValidateKinds, TellsTheKindOfFileByItsKeys) {
  EXPECT_EQ(input_file_kind(kCalibration), InputFileKind::kCalibration);
  EXPECT_EQ(input_file_kind(kExperiment), InputFileKind::kExperiment);
  EXPECT_EQ(input_file_kind(kPile), InputFileKind::kScene);
  // An experiment without devices: still one (bed:); broken YAML is the scene reader's to name.
  EXPECT_EQ(input_file_kind(write("x.yaml", "bed: " + kBed + "\n")), InputFileKind::kExperiment);
  EXPECT_EQ(input_file_kind(write("broken.yaml", "factors: [\n")), InputFileKind::kScene);
  EXPECT_EQ(input_file_kind((dir_ / "missing.yaml").string()), InputFileKind::kScene);
}

#ifdef CLOD_HAVE_CALIBRATE
TEST_F(ValidateKinds, AValidCalibrationFileIsValid) {
  const Result r = validate(kCalibration);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "valid calibration file; 3 factors (X1, X2, X3)")) << r.out;
  EXPECT_TRUE(contains(r.out, "tiny_pile.yaml (valid)")) << r.out;
  EXPECT_TRUE(contains(r.out, "screening 8 runs, response surface ccd, target 35 deg")) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(ValidateKinds, ABadCalibrationFileExits2NamingTheKey) {
  const std::string file = write(
      "cal.yaml", "scene: " + kPile +
                      "\n"
                      "factors:\n"
                      "  - {name: X1, key: interactions.0.static_friction, low: 0.3, high: 0.7}\n"
                      "  - {name: X2, key: interactions.0.rolling_fricton, low: 0.1, high: 0.5}\n"
                      "target: {angle: 35}\n");
  const Result r = validate(file);
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "cal.yaml:4")) << r.err;
  EXPECT_TRUE(contains(r.err, "rolling_fricton")) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;

  // A value the scene refuses, found before any run (as clod calibrate finds it).
  const Result refused = validate(write(
      "cal2.yaml", "scene: " + kPile +
                       "\n"
                       "factors:\n"
                       "  - {name: X1, key: interactions.0.static_friction, low: 0.3, high: 0.7}\n"
                       "  - {name: X2, key: interactions.0.restitution, low: 0.5, high: 1.2}\n"
                       "target: {angle: 35}\n"));
  EXPECT_EQ(refused.code, 2) << refused.err;
  EXPECT_TRUE(contains(refused.err, "restitution: must lie in (0, 1]")) << refused.err;
}

TEST_F(ValidateKinds, ACalibrationFileTakesNoSet) {
  const Result r = validate(kCalibration + " --set target.angle=30");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(contains(r.err, "--set: a calibration file takes none")) << r.err;
}
#endif

TEST_F(ValidateKinds, AValidExperimentIsValid) {
  const Result r = validate(kExperiment);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "valid hole-forming experiment; 2 devices (square, bionic)"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "tiny_bed.yaml (valid, 3 factories)")) << r.out;
  // Resized to a bin, the bed scene is checked as clod holeform would write it.
  const Result resized = validate(kExperiment + " --set bin.width=0.06");
  EXPECT_EQ(resized.code, 0) << resized.err;
  EXPECT_TRUE(contains(resized.out, "resized to the bin")) << resized.out;
}

TEST_F(ValidateKinds, ABadExperimentExits2NamingTheKey) {
  const Result r = validate(write("x.yaml", "bed: " + kBed + "\nseeder: {punches: 0}\n"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(contains(r.err, "x.yaml:2")) << r.err;
  EXPECT_TRUE(contains(r.err, "seeder.punches: must be >= 1")) << r.err;

  const Result set = validate(kExperiment + " --set seeder.jaw.stifness=0.1");
  EXPECT_EQ(set.code, 2) << set.out;
  EXPECT_TRUE(contains(set.err, "did you mean 'stiffness'")) << set.err;
}

TEST_F(ValidateKinds, AnExperimentWithABadBedSceneExits2NamingTheBed) {
  std::string bed = read_text(kBed);
  const std::string good = "restitution: 0.4";
  bed.replace(bed.find(good), good.size(), "restitution: 1.4");
  write("bed.yaml", bed);
  const Result r = validate(write("x.yaml", "bed: bed.yaml\n"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(contains(r.err, "bed.yaml")) << r.err;
  EXPECT_TRUE(contains(r.err, "restitution: must lie in (0, 1]")) << r.err;
}

}  // namespace
}  // namespace clod
