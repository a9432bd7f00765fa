// `clod repose` through CLI11 on particles.csv files written here: a two-frame file whose
// last frame is the pile, a run folder, the JSON fields, the table, the errors and the picture.
#include <gtest/gtest.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/repose_angle.hpp"
#include "app/cmd_repose.hpp"
#include "app/exit_status.hpp"
#include "io/particle_csv.hpp"
#include "io/scene_error.hpp"
#include "synthetic_piles.hpp"

namespace fs = std::filesystem;

namespace clod {
namespace {

using test::kDeg;

struct Result {
  int code = 0;
  std::string out, err;
};

Result run(std::vector<std::string> args) {
  CLI::App app{"clod"};
  app.require_subcommand(1);
  register_repose_command(app);
  args.insert(args.begin(), "clod");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  auto* old_err = std::cerr.rdbuf(err.rdbuf());
  Result r;
  r.code = run_command_line(app, static_cast<int>(argv.size()), argv.data());
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("clod_repose_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void write_frame(std::ostream& out, double time, const std::vector<PileSphere>& spheres) {
  long id = 0;
  for (const auto& s : spheres) {
    out << time << ',' << id++ << ',' << s.centre.x << ',' << s.centre.y << ',' << s.centre.z
        << ",0,0,0,0,0,0,0,0,0," << s.radius << ",soil,0\n";
  }
}

// Frame 1 (t = 0): the particles still as a thin layer, which is no pile; frame 2 (t = 0.5):
// a 35 deg cone. Only the last frame may be measured.
constexpr double kAngle = 35.0;
constexpr double kBase = 0.055;

fs::path write_two_frame_csv(const fs::path& folder) {
  const double height = kBase * std::tan(kAngle * kDeg);
  test::PackingSpec s;
  s.half_extent = s.max_height = kBase + 2e-3;
  s.seed = 4;
  const auto pile = test::random_packing(test::cone(kAngle, height), s);
  const auto layer = test::random_packing([](double, double) { return 2.5e-3; }, s);
  const fs::path csv = folder / "particles.csv";
  std::ofstream out(csv);
  out.precision(17);
  out << kParticleCsvHeader << '\n';
  write_frame(out, 0.0, layer);
  write_frame(out, 0.5, pile);
  return csv;
}

TEST(ReposeCommand, CsvRoundTripUsesTheLastFrame) {
  const fs::path dir = scratch("round_trip");
  const fs::path csv = write_two_frame_csv(dir);
  const auto rows = read_particle_csv_last_time(csv.string());
  std::vector<PileSphere> spheres;
  for (const auto& row : rows) spheres.push_back({row.position, row.radius});
  EXPECT_EQ(rows.front().time, 0.5);
  EXPECT_NEAR(measure_repose_angle(spheres).summary.mean, kAngle, 0.5);

  const Result r = run({"repose", csv.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["mean_angle"].get<double>(), kAngle, 0.5);
  ASSERT_EQ(j["angles"].size(), 4u);
  for (const auto& a : j["angles"]) EXPECT_NEAR(a.get<double>(), kAngle, 1.0);
  EXPECT_GE(j["spread"].get<double>(), 0.0);
  EXPECT_LT(j["spread"].get<double>(), 1.0);
  EXPECT_EQ(j["directions"].get<int>(), 4);
  EXPECT_LE(j["particles_used"].get<std::size_t>(), rows.size());
  EXPECT_GE(j["particles_used"].get<std::size_t>(), rows.size() - rows.size() / 1000);
  EXPECT_EQ(j["particles_used"].get<std::size_t>() + j["particles_ignored"].get<std::size_t>(),
            rows.size());
  EXPECT_NEAR(j["pile_height"].get<double>(), kBase * std::tan(kAngle * kDeg), 3e-3);
  EXPECT_NEAR(j["pile_radius"].get<double>(), kBase, 4e-3);
  EXPECT_EQ(j["time"].get<double>(), 0.5);
  EXPECT_EQ(j["per_direction"].size(), 4u);
  fs::remove_all(dir);
}

TEST(ReposeCommand, RunFolderAndTable) {
  const fs::path dir = scratch("run_folder");
  write_two_frame_csv(dir);
  const Result j = run({"repose", dir.string(), "--json", "--directions", "8"});
  ASSERT_EQ(j.code, 0) << j.err;
  const auto parsed = nlohmann::json::parse(j.out);
  EXPECT_EQ(parsed["directions"].get<int>(), 8);
  EXPECT_EQ(parsed["angles"].size(), 8u);
  EXPECT_NEAR(parsed["mean_angle"].get<double>(), kAngle, 0.5);

  const Result t = run({"repose", dir.string()});
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("angle of repose"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("direction"), std::string::npos) << t.out;
  fs::remove_all(dir);
}

TEST(ReposeCommand, ErrorsAreReportedWithCode2) {
  const fs::path dir = scratch("errors");
  const Result missing = run({"repose", (dir / "nothing_here").string()});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("no such run folder or file"), std::string::npos) << missing.err;
  const Result no_csv = run({"repose", dir.string()});
  EXPECT_EQ(no_csv.code, 2);
  EXPECT_NE(no_csv.err.find("particles.csv"), std::string::npos) << no_csv.err;

  {  // only a layer two spheres thick: no pile
    std::vector<PileSphere> layer;
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j)
        for (int k = 0; k < 2; ++k) layer.push_back({{2e-3 * i, 2e-3 * j, 1e-3 + 2e-3 * k}, 1e-3});
    std::ofstream out(dir / "particles.csv");
    out.precision(17);
    out << kParticleCsvHeader << '\n';
    write_frame(out, 1.0, layer);
  }
  const Result flat = run({"repose", dir.string(), "--json"});
  EXPECT_EQ(flat.code, 2);
  EXPECT_NE(flat.err.find("flat layer"), std::string::npos) << flat.err;
  EXPECT_TRUE(flat.out.empty()) << flat.out;

  const Result three = run({"repose", dir.string(), "--directions", "3"});
  EXPECT_EQ(three.code, 2);
  EXPECT_NE(three.err.find("at least 4"), std::string::npos) << three.err;
  // 2e9 directions ran for hours.
  const Result many = run({"repose", dir.string(), "--directions", "2000000000"});
  EXPECT_EQ(many.code, 2);
  EXPECT_NE(many.err.find("at most 3600"), std::string::npos) << many.err;

  {
    std::ofstream out(dir / "particles.csv");
    out << kParticleCsvHeader << "\n0,0,1,2,3,0,0,0,0,0,0,0,0,0,nan,soil,0\n";
  }
  const Result bad = run({"repose", dir.string()});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("particles.csv:2:"), std::string::npos) << bad.err;
  fs::remove_all(dir);
}

bool have_matplotlib() {
  const char* python = std::getenv("CLOD_PYTHON");
  const std::string interpreter = python ? python : "/usr/bin/python3";
  return std::system(("'" + interpreter + "' -c 'import matplotlib' > /dev/null 2>&1").c_str()) ==
         0;
}

TEST(ReposeCommand, PlotWritesAPng) {
  if (!have_matplotlib()) GTEST_SKIP() << "python3 with matplotlib not installed";
  const fs::path dir = scratch("plot");
  write_two_frame_csv(dir);
  const fs::path png = dir / "pile.png";
  const Result r = run({"repose", dir.string(), "--plot", png.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["plot"].get<std::string>(), png.string());
  std::ifstream in(png, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
  EXPECT_GT(fs::file_size(png), 10000u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace clod
