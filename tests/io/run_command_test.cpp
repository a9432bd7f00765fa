// End to end: the clod executable on the acceptance scenes, its outputs, and its
// refusal to write anything for a bad scene.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/particle_csv.hpp"

namespace fs = std::filesystem;

namespace clod {
namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("clod_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

int run(const std::string& args) {
  const std::string command = std::string(CLOD_BINARY) + " run " + args + " > /dev/null 2>&1";
  return WEXITSTATUS(std::system(command.c_str()));
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RunCommand, HeadOnGlassSceneRunsAsWritten) {
  const fs::path out = scratch("head_on");
  ASSERT_EQ(run(std::string(CLOD_SOURCE_DIR) + "/scenes/examples/head_on_glass.yaml --out " + out.string()), 0);
  const nlohmann::json record = nlohmann::json::parse(read(out / "run.json"));
  EXPECT_EQ(record["status"], "finished");
  EXPECT_EQ(record["final"]["particle_count"], 2);
  EXPECT_EQ(record["planned_steps"], 2000);
  EXPECT_TRUE(record.contains("scene_digest"));
  EXPECT_TRUE(record.contains("clod_version"));
  EXPECT_TRUE(record["phase_seconds"].contains("pair_forces"));
  EXPECT_GT(record["rayleigh_time"].get<double>(), 0.0);
  const std::string csv = read(out / "particles.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), kParticleCsvHeader);
  // 201 frames x 2 particles + header
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 403);
  // The last frame, read back: the spheres rebounded with e = 0.5.
  const auto last = read_particle_csv_last_time((out / "particles.csv").string());
  ASSERT_EQ(last.size(), 2u);
  EXPECT_NEAR(last[1].velocity.x - last[0].velocity.x, 0.5, 0.01);
  fs::remove_all(out);
}

TEST(RunCommand, WallSceneWritesVtkSeries) {
  const fs::path out = scratch("wall");
  ASSERT_EQ(run(std::string(CLOD_SOURCE_DIR) + "/scenes/examples/head_on_glass_wall.yaml --out " + out.string()), 0);
  EXPECT_TRUE(fs::exists(out / "particles.pvd"));
  EXPECT_TRUE(fs::exists(out / "particles" / "particles_000000.vtu"));
  const std::string vtu = read(out / "particles" / "particles_000200.vtu");
  EXPECT_NE(vtu.find("NumberOfPoints=\"2\""), std::string::npos);
  EXPECT_NE(read(out / "particles.pvd").find("particles/particles_000200.vtu"), std::string::npos);
  // A second run into the same folder is refused: nothing of the first is lost.
  EXPECT_EQ(run(std::string(CLOD_SOURCE_DIR) + "/scenes/examples/head_on_glass_wall.yaml --out " + out.string()), 3);
  EXPECT_TRUE(fs::exists(out / "particles" / "particles_000200.vtu"));
  fs::remove_all(out);
}

TEST(RunCommand, BadSceneExitsBeforeWritingAnything) {
  const fs::path dir = scratch("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << "simulation: {end_time: 1}\nmaterials: {}\ninteractions: []\nparticles: []\nbogus: 1\n";
  const fs::path out = dir / "out";
  EXPECT_EQ(run((dir / "bad.yaml").string() + " --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace clod
