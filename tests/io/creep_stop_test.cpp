// simulation.stop.creep_speed end to end. A cohesive soil sphere on a steel plane under gravity
// tilted by 20 degrees, held by twice the rolling resistance the slope needs: with the explicit
// rolling torque it creeps downhill at about 0.12 mm/s with almost no kinetic energy
// (tests/validation/rolling_stick_test.cpp), so the kinetic-energy criterion alone calls it
// settled; with creep_speed it runs on to end_time. With rolling_stick it truly stands still and
// settles under both.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace clod {
namespace {

std::string slope_scene(bool stick, double creep_speed) {
  std::ostringstream s;
  s << "simulation: {time_step: 1.0e-5, end_time: 0.6, gravity: [3.3552, 0, -9.2184], stop: "
       "{kinetic_energy_per_particle: 1.0e-9, after: 0.3, check_interval: 0.05, creep_speed: "
    << creep_speed << "}}\n"
    << "materials:\n  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}\n"
    << "  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.30}\n"
    << "interactions:\n  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.46, "
       "rolling_friction: 0.02, surface_energy: 0.14, rolling_stick: "
    << (stick ? "true" : "false") << "}\n"
    << "  - {materials: [soil, soil], restitution: 0.5, static_friction: 0.5}\n"
    << "walls:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}\n"
    << "particles:\n  - {material: soil, radius: 1.0e-3, position: [0, 0, 0.000998]}\n"
    << "output: {interval: 0, particles_csv: true, vtk: false}\n";
  return s.str();
}

nlohmann::json run_scene(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / ("clod_test_creep_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scene.yaml") << text;
  const std::string command = std::string(CLOD_BINARY) + " run " + (dir / "scene.yaml").string() +
                              " --out " + (dir / "out").string() + " > " + (dir / "log").string() +
                              " 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(command.c_str())), 0) << name;
  std::ifstream in(dir / "out" / "run.json");
  nlohmann::json record = nlohmann::json::parse(in);
  fs::remove_all(dir);
  return record;
}

TEST(CreepStop, KineticEnergyAloneCallsACreepingSphereSettled) {
  const nlohmann::json r = run_scene("explicit_ke", slope_scene(false, 0.0));
  EXPECT_EQ(r["stop_reason"], "settled");
  EXPECT_FALSE(r.contains("creep"));
}

TEST(CreepStop, CreepSpeedKeepsItRunning) {
  const nlohmann::json r = run_scene("explicit_creep", slope_scene(false, 2.0e-5));
  EXPECT_EQ(r["stop_reason"], "end_time");
  const double speed = r["creep"]["median_speed_at_last_check"];
  EXPECT_GT(speed, 2.0e-5);
  EXPECT_LT(speed, 1.0e-3);
}

TEST(CreepStop, ASphereHeldByDryRollingSettlesUnderBoth) {
  const nlohmann::json r = run_scene("stick_creep", slope_scene(true, 2.0e-5));
  EXPECT_EQ(r["stop_reason"], "settled");
  EXPECT_LT(r["creep"]["median_speed_at_last_check"].get<double>(), 2.0e-5);
  EXPECT_LT(r["final"]["time"].get<double>(), 0.5);
}

}  // namespace
}  // namespace clod
