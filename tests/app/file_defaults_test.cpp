// A key a hole-forming experiment or a calibration file leaves out takes the default of the
// struct that owns it: minimal files read as default-constructed structs.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "holeform/experiment_keys.hpp"
#include "support/table_defaults.hpp"
#ifdef CLOD_HAVE_CALIBRATE
#include "calibrate/config_keys.hpp"
#endif

namespace fs = std::filesystem;

namespace clod {
namespace {

const std::string kSource = CLOD_SOURCE_DIR;

class FileDefaults : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("clod_file_defaults_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

TEST_F(FileDefaults, AMinimalExperimentIsTheStructs) {
  const HoleformExperiment x = load_holeform_experiment(
      write("x.yaml", "bed: " + kSource +
                          "/tests/mbd/data/tiny_bed.yaml\n"
                          "bin: {}\nseeder: {jaw: {}}\nanalysis: {}\noutput: {}\n"));
  const HoleformExperiment fresh{};
  test::expect_table_defaults(experiment_keys(), x, {}, "experiment");
  EXPECT_EQ(x.threads, fresh.threads);
  test::expect_table_defaults(seeder_keys(), x.seeder, {}, "seeder");
  test::expect_table_defaults(jaw_keys(), x.seeder.jaw, {}, "seeder.jaw");
  // The exact members too: a value read back through degrees would differ by a rounding.
  EXPECT_EQ(x.seeder.inclination, fresh.seeder.inclination);
  EXPECT_EQ(x.seeder.jaw.opening_limit, fresh.seeder.jaw.opening_limit);
  EXPECT_EQ(x.analysis.jaw_open_angle, fresh.analysis.jaw_open_angle);
  EXPECT_EQ(x.analysis.displacement_threshold, fresh.analysis.displacement_threshold);
  test::expect_table_defaults(holeform_output_keys(), x.output, {}, "output");
  EXPECT_FALSE(x.bin.resizes());
  EXPECT_EQ(x.bin.scene_depth, fresh.bin.scene_depth);
  ASSERT_EQ(x.devices.size(), 3u);  // the study's three
  EXPECT_EQ(x.devices[0].stl_scale, HoleformDevice{}.stl_scale);
}

#ifdef CLOD_HAVE_CALIBRATE
TEST_F(FileDefaults, AMinimalCalibrationIsTheStructs) {
  using namespace calibrate;
  const CalibrationConfig c = load_calibration(write(
      "cal.yaml", "scene: " + kSource +
                      "/tests/calibrate/data/tiny_pile.yaml\n"
                      "factors:\n"
                      "  - {name: X1, key: interactions.0.static_friction, low: 0.3, high: 0.7}\n"
                      "  - {name: X2, key: interactions.0.rolling_friction, low: 0.1, high: 0.5}\n"
                      "target: {angle: 35}\n"));
  const CalibrationConfig fresh{};
  test::expect_table_defaults(calibration_keys(), c, {}, "calibration");
  EXPECT_EQ(c.vary_seeds, fresh.vary_seeds);
  EXPECT_EQ(c.retry, fresh.retry);
  test::expect_table_defaults(scale_keys(), c.scale, {}, "scale");
  EXPECT_EQ(c.scale.keep_bond_number, fresh.scale.keep_bond_number);
  test::expect_table_defaults(screening_keys(), c.screening, {}, "screening");
  test::expect_table_defaults(selection_keys(), c.selection, {}, "selection");
  test::expect_table_defaults(surface_keys(), c.surface, {}, "response_surface");
  EXPECT_EQ(c.surface.centre_points, fresh.surface.centre_points);  // ccd
  test::expect_table_defaults(target_keys(), c.target, {"angle"}, "target");
  test::expect_table_defaults(measure_keys(), c.measure, {}, "measure");
  ASSERT_EQ(c.factors.size(), 2u);
  EXPECT_EQ(c.factors[0].description, "X1");  // the name
  EXPECT_DOUBLE_EQ(c.factors[0].fixed, 0.5);  // mid level
}
#endif

}  // namespace
}  // namespace clod
