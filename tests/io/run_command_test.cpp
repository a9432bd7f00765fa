// End to end: the clod executable on the issue's acceptance scenes, its outputs, and its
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
  const fs::path p =
      fs::temp_directory_path() / ("clod_test_" + name + "_" + std::to_string(::getpid()));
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
  ASSERT_EQ(run(std::string(CLOD_SOURCE_DIR) + "/scenes/examples/head_on_glass.yaml --out " +
                out.string()),
            0);
  const nlohmann::json record = nlohmann::json::parse(read(out / "run.json"));
  EXPECT_EQ(record["status"], "finished");
  EXPECT_EQ(record["final"]["particle_count"], 2);
  EXPECT_EQ(record["planned_steps"], 2000);
  EXPECT_TRUE(record.contains("scene_digest"));
  EXPECT_TRUE(record.contains("clod_version"));
  EXPECT_TRUE(record["phase_seconds"].contains("pair_forces"));
  EXPECT_TRUE(record["phase_seconds"].contains("insert"));
  EXPECT_GT(record["rayleigh_time"].get<double>(), 0.0);
  // The process's peak memory: more than the binary alone, far less than a large run.
  EXPECT_GT(record["memory"]["peak_rss_bytes"].get<double>(), 1e6);
  EXPECT_LT(record["memory"]["peak_rss_bytes"].get<double>(), 1e9);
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
  ASSERT_EQ(run(std::string(CLOD_SOURCE_DIR) + "/scenes/examples/head_on_glass_wall.yaml --out " +
                out.string()),
            0);
  EXPECT_TRUE(fs::exists(out / "particles.pvd"));
  EXPECT_TRUE(fs::exists(out / "particles" / "particles_000000.vtu"));
  const std::string vtu = read(out / "particles" / "particles_000200.vtu");
  EXPECT_NE(vtu.find("NumberOfPoints=\"2\""), std::string::npos);
  EXPECT_NE(read(out / "particles.pvd").find("particles/particles_000200.vtu"), std::string::npos);
  // A second run into the same folder is refused: nothing of the first is lost.
  EXPECT_EQ(run(std::string(CLOD_SOURCE_DIR) + "/scenes/examples/head_on_glass_wall.yaml --out " +
                out.string()),
            3);
  EXPECT_TRUE(fs::exists(out / "particles" / "particles_000200.vtu"));
  fs::remove_all(out);
}

TEST(RunCommand, VtkFramesOnTheirOwnSchedule) {
  // vtk_interval: VTK frames every 5e-5 s (0, 5e-5, ..., 2e-4: five) while particles.csv keeps
  // its own frames (the first and last state only).
  const fs::path out = scratch("vtk_interval");
  ASSERT_EQ(run(std::string(CLOD_SOURCE_DIR) + "/scenes/examples/head_on_glass_wall.yaml --out " +
                out.string() + " --set output.interval=0 --set output.vtk_interval=5.0e-5"),
            0);
  const std::string pvd = read(out / "particles.pvd");
  std::size_t frames = 0;
  for (std::size_t at = pvd.find("particles_"); at != std::string::npos;
       at = pvd.find("particles_", at + 1))
    ++frames;
  EXPECT_EQ(frames, 5u) << pvd;
  EXPECT_TRUE(fs::exists(out / "particles" / "particles_000004.vtu"));
  EXPECT_FALSE(fs::exists(out / "particles" / "particles_000005.vtu"));
  EXPECT_NE(pvd.find("timestep=\"0.0002"), std::string::npos) << pvd;
  std::ifstream csv(out / "particles.csv");
  std::string line;
  std::size_t rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 1u + 2u * 2u);  // header, two particles at the first and the last state
  fs::remove_all(out);
}

TEST(RunCommand, BadSceneExitsBeforeWritingAnything) {
  const fs::path dir = scratch("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "bad.yaml")
      << "simulation: {end_time: 1}\nmaterials: {}\ninteractions: []\nparticles: []\nbogus: 1\n";
  const fs::path out = dir / "out";
  EXPECT_EQ(run((dir / "bad.yaml").string() + " --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST(RunCommand, SceneNamedInLatin1WritesItsRunJson) {
  // A file name may hold any byte on Linux: the JSON writer threw on 0xE9 (Latin-1 e-acute) in
  // run.json's scene_file, and the finished run ended with an internal error. It is written as
  // U+FFFD.
  const fs::path dir = scratch("latin1");
  fs::create_directories(dir);
  const fs::path scene = dir / "sc\xe9ne.yaml";
  fs::copy_file(fs::path(CLOD_SOURCE_DIR) / "scenes/examples/head_on_glass.yaml", scene);
  const fs::path out = dir / "out";
  ASSERT_EQ(
      run("'" + scene.string() + "' --out " + out.string() + " --set simulation.end_time=1e-6"), 0);
  const nlohmann::json record = nlohmann::json::parse(read(out / "run.json"));
  EXPECT_NE(record["scene_file"].get<std::string>().find("sc\xef\xbf\xbdne.yaml"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace clod

namespace clod {
namespace {

/// Rows of the last frame of a particles.csv, as text (bit-exact comparison).
std::vector<std::string> last_frame(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::string> rows;
  std::string line, time;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const std::string t = line.substr(0, line.find(','));
    if (t != time) {
      rows.clear();
      time = t;
    }
    rows.push_back(line);
  }
  return rows;
}

TEST(RunCommand, RestartFromACheckpointIsBitForBitTheUninterruptedRun) {
  const fs::path dir = scratch("restart");
  fs::create_directories(dir);
  // A cohesive, frictional, rolling granular column in a periodic box: contact history matters.
  std::ofstream(dir / "scene.yaml")
      << R"(simulation: {time_step: 2.0e-5, end_time: 0.04, gravity: [0, 0, -9.81], seed: 3}
domain: {min: [0, 0, -0.01], max: [0.02, 0.02, 0.2], periodic: [true, true, false]}
materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}
interactions:
  - {materials: [soil, soil], restitution: 0.4, static_friction: 0.5, rolling_friction: 0.2, surface_energy: 0.14, rolling_model: epsd}
walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: soil}
particles:
  - box: {min: [0, 0, 0], max: [0.02, 0.02, 0.1]}
    count: 1500
    material: soil
    radius: {distribution: uniform, min: 0.8e-3, max: 1.2e-3}
    velocity: [0.05, 0, -0.3]
output: {interval: 0.01, particles_csv: true, checkpoint_interval: 0.02}
)";
  const std::string scene = (dir / "scene.yaml").string();
  ASSERT_EQ(run(scene + " --out " + (dir / "whole").string()), 0);
  ASSERT_EQ(run(scene + " --out " + (dir / "first").string() + " --set simulation.end_time=0.02"),
            0);
  ASSERT_TRUE(fs::exists(dir / "first" / "checkpoint" / "final.ckpt"));
  ASSERT_TRUE(fs::exists(dir / "whole" / "checkpoint" / "latest.ckpt"));
  ASSERT_EQ(run(scene + " --out " + (dir / "second").string() + " --restart " +
                (dir / "first" / "checkpoint" / "final.ckpt").string()),
            0);
  const auto whole = last_frame(dir / "whole" / "particles.csv");
  const auto resumed = last_frame(dir / "second" / "particles.csv");
  ASSERT_EQ(whole.size(), 1500u);
  EXPECT_EQ(whole, resumed);
  // A restart that changes more than end_time and output is refused before anything is
  // written, unless asked for.
  const std::string ckpt = (dir / "first" / "checkpoint" / "final.ckpt").string();
  EXPECT_EQ(run(scene + " --out " + (dir / "changed").string() + " --restart " + ckpt +
                " --set interactions.0.static_friction=0.3"),
            2);
  EXPECT_FALSE(fs::exists(dir / "changed"));
  EXPECT_EQ(run(scene + " --out " + (dir / "changed").string() + " --restart " + ckpt +
                " --set interactions.0.static_friction=0.3 --allow-scene-change"),
            0);
  // --overwrite of a finished run with a scene that has no step to run keeps the old run.
  const std::string before = read(dir / "whole" / "particles.csv");
  EXPECT_EQ(run(scene + " --out " + (dir / "whole").string() +
                " --overwrite --set simulation.end_time=1e-9"),
            2);
  EXPECT_EQ(read(dir / "whole" / "particles.csv"), before);
  EXPECT_TRUE(fs::exists(dir / "whole" / "run.json"));
  EXPECT_TRUE(fs::exists(dir / "whole" / "checkpoint" / "latest.ckpt"));
  // One flipped bit anywhere in the payload is refused (the checksum), nothing is run.
  {
    fs::copy_file(dir / "first" / "checkpoint" / "final.ckpt", dir / "flipped.ckpt");
    std::fstream f(dir / "flipped.ckpt", std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(0, std::ios::end);
    const auto middle = static_cast<std::streamoff>(f.tellg()) / 2;
    f.seekg(middle);
    char byte = 0;
    f.read(&byte, 1);
    byte = static_cast<char>(byte ^ 0x10);
    f.seekp(middle);
    f.write(&byte, 1);
  }
  const std::string flipped_log = (dir / "flipped.log").string();
  const std::string command = std::string(CLOD_BINARY) + " run " + scene + " --out " +
                              (dir / "flipped").string() + " --restart " +
                              (dir / "flipped.ckpt").string() + " > " + flipped_log + " 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(command.c_str())), 2);
  EXPECT_NE(read(flipped_log).find("checksum does not match"), std::string::npos)
      << read(flipped_log);
  EXPECT_FALSE(fs::exists(dir / "flipped" / "run.json"));
  // A checkpoint of another format version is refused (byte 8 holds the format number).
  {
    std::fstream f(dir / "first" / "checkpoint" / "final.ckpt",
                   std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(8);
    const std::uint32_t other = 99;
    f.write(reinterpret_cast<const char*>(&other), sizeof other);
  }
  // It is told as another format, not as damage (its checksum no longer matches either).
  const std::string format_log = (dir / "format.log").string();
  const std::string format_command = std::string(CLOD_BINARY) + " run " + scene + " --out " +
                                     (dir / "fourth").string() + " --restart " +
                                     (dir / "first" / "checkpoint" / "final.ckpt").string() +
                                     " > " + format_log + " 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(format_command.c_str())), 2);
  EXPECT_NE(read(format_log).find("checkpoint in format 99"), std::string::npos)
      << read(format_log);
  EXPECT_EQ(read(format_log).find("damaged"), std::string::npos) << read(format_log);
  EXPECT_FALSE(fs::exists(dir / "fourth" / "run.json"));
  // A damaged checkpoint is refused with a clear error, nothing is run.
  std::ofstream(dir / "bad.ckpt") << "CLODCKPT garbage";
  EXPECT_EQ(run(scene + " --out " + (dir / "third").string() + " --restart " +
                (dir / "bad.ckpt").string()),
            2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace clod

namespace clod {
namespace {

TEST(RunCommand, BedThenToolWorkflow) {
  // A small bed settled by one run is the starting state of the next, where a square punch
  // moves down into it: forces.csv records the soil's resistance, rising as the punch goes in.
  const fs::path dir = scratch("workflow");
  fs::create_directories(dir);
  const std::string common = R"(materials:
  soil: {density: 2600, shear_modulus: 1.0e6, poisson: 0.36}
  steel: {density: 7800, shear_modulus: 7.0e10, poisson: 0.30}
interactions:
  - {materials: [soil, soil], restitution: 0.4, static_friction: 0.49, rolling_friction: 0.26, surface_energy: 0.14}
  - {materials: [soil, steel], restitution: 0.5, static_friction: 0.46, rolling_friction: 0.15, surface_energy: 0.14}
walls:
  - {type: box, min: [0, 0, 0], max: [0.05, 0.05, 0.1], material: steel}
)";
  std::ofstream(dir / "bed.yaml")
      << "simulation: {time_step: auto, end_time: 1.5, seed: 5, stop: "
         "{kinetic_energy_per_particle: 1.0e-9, after: 0.3}}\n"
      << common
      << "factories:\n  - {region: {box: {min: [0, 0, 0], max: [0.05, 0.05, 0.03]}}, material: "
         "soil, count: 2500, radius: {distribution: volume_factor, nominal: 1.0e-3, min: 0.8, max: "
         "1.2}, tag: 1}\n"
         "output: {interval: 0.5}\n";
  ASSERT_EQ(run((dir / "bed.yaml").string() + " --out " + (dir / "bed").string()), 0);
  const nlohmann::json bed = nlohmann::json::parse(read(dir / "bed" / "run.json"));
  EXPECT_EQ(bed["stop_reason"], "settled");
  EXPECT_EQ(bed["final"]["particle_count"], 2500);

  std::ofstream(dir / "punch.yaml")
      << "simulation: {time_step: auto, end_time: 0.12}\n"
      << common
      << "meshes:\n  - name: punch\n    shape: {kind: punch-square, length: 0.03, width: 0.012, "
         "thickness: 0.012, tip_length: 0.01}\n"
         "    translate: [0.025, 0.025, 0.045]\n    material: steel\n"
         "    motion: {type: translation, velocity: [0, 0, -0.15]}\n"
         "particles:\n  - {csv: bed/particles.csv}\n"
         "output: {interval: 0.02, particles_csv: false}\n";
  ASSERT_EQ(run((dir / "punch.yaml").string() + " --out " + (dir / "punch").string()), 0);
  std::ifstream forces(dir / "punch" / "forces.csv");
  std::string line;
  std::getline(forces, line);
  EXPECT_EQ(line, "time,mesh,fx,fy,fz,tx,ty,tz");
  std::vector<double> fz;
  while (std::getline(forces, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 8u);
    EXPECT_EQ(cells[1], "punch");
    fz.push_back(std::stod(cells[4]));
  }
  ASSERT_EQ(fz.size(), 7u);  // t = 0, 0.02, ..., 0.12
  EXPECT_EQ(fz.front(), 0.0) << "the punch starts above the bed";
  EXPECT_GT(fz.back(), 0.01) << "the soil pushes the punch up once it is in (N)";
  EXPECT_GT(fz.back(), fz[fz.size() - 2]) << "deeper, harder";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace clod
