// clod holeform end to end on a tiny bed (tests/mbd/data): the bed is built once, the pass
// runs through MuJoCo, the metrics are consistent with the run's own files (the jaw's opening
// from mechanism.csv, the force peak from forces.csv, the hole inside the bin and no deeper
// than the punch went), a second invocation reruns nothing, and the report is drawn; and an
// STL device in a bin resized by the experiment.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/scratch_path.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string run(const std::string& args, int& status) {
  // One log per call and test: ctest runs the tests of this file in parallel processes.
  static int calls = 0;
  const fs::path log = clod::test::scratch_path(std::to_string(++calls) + ".log");
  const std::string command =
      std::string(CLOD_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  status = std::system(command.c_str());
  return read_text(log);
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(HoleformCommand, TinyBedEndToEnd) {
  const fs::path out = clod::test::scratch_path("holeform_tiny");
  fs::remove_all(out);
  const std::string experiment =
      std::string(CLOD_SOURCE_DIR) + "/tests/mbd/data/tiny_holeform.yaml";
  // A longer jaw with a weak spring, so that the 20 mm deep pass opens it.
  const std::string args = "holeform " + experiment + " --out " + out.string() +
                           " --device bionic --set seeder.jaw.length=0.065"
                           " --set seeder.jaw.pretension=0.002 -j 2";
  int status = 0;
  const std::string log = run(args + " --no-report", status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("building the bed"), std::string::npos);
  const nlohmann::json all = read_json(out / "metrics.json");
  const nlohmann::json& m = all["devices"]["bionic"];
  const double enter = all["layout"]["enter_time"], exit = all["layout"]["exit_time"];
  const double start = all["layout"]["start_time"];

  // The jaw: opening detected where mechanism.csv first exceeds 1 degree.
  ASSERT_FALSE(m["jaw"]["opens"].is_null()) << m.dump(2);
  std::ifstream mech(out / "bionic" / "mechanism.csv");
  std::string line;
  std::getline(mech, line);
  int column = 0;
  {
    std::stringstream h(line);
    for (std::string c; std::getline(h, c, ',') && c != "jaw0_hinge.position";) ++column;
  }
  double first_open = -1.0, previous_time = 0.0;
  while (first_open < 0.0 && std::getline(mech, line)) {
    std::stringstream row(line);
    std::vector<double> v;
    for (std::string c; std::getline(row, c, ',');) v.push_back(std::stod(c));
    if (v[column] > 1.0 * M_PI / 180.0) first_open = v[0] + start;
    previous_time = v[0] + start;
  }
  const double opens = m["jaw"]["opens"];
  EXPECT_LE(opens, first_open + 1e-12);
  EXPECT_GE(opens, first_open - 2.5e-4) << "within one coupling interval before the sample";
  EXPECT_GT(opens, enter) << "the soil opens it, so not before the punch is in the soil";
  (void)previous_time;
  // What opened it: the soil's torque about the hinge (opening positive) rose above the
  // 0.002 N m pre-tension while the jaw was shut, in the soil, before the jaw had turned 1 deg.
  const nlohmann::json& soil = m["jaw"]["soil_torque"];
  EXPECT_GT(soil["max_while_shut"].get<double>(), 0.002) << soil.dump();
  ASSERT_FALSE(soil["exceeds_pretension"].is_null()) << soil.dump();
  EXPECT_GT(soil["exceeds_pretension"].get<double>(), enter) << soil.dump();
  EXPECT_LE(soil["exceeds_pretension"].get<double>(), opens) << soil.dump();
  EXPECT_EQ(m["jaw"]["pretension"].get<double>(), 0.002);

  // Force: a peak while the punch is in the soil.
  const double peak_time = m["force"]["device"]["time"];
  EXPECT_GT(m["force"]["device"]["max"].get<double>(), 0.1);
  EXPECT_GT(peak_time, enter);
  EXPECT_LT(peak_time, exit + 0.01);
  // The hole: inside the bin, no deeper than the tip went (plus a particle), and some soil moved.
  const double depth = m["surface"]["hole"]["depth"];
  EXPECT_GT(depth, 0.003);
  EXPECT_LT(depth, 0.020 + 0.006);
  EXPECT_GT(m["disturbance"]["displaced"].get<int>(), 10);
  EXPECT_GT(m["velocity"]["at_exit"]["max_speed"].get<double>(), 0.01);
  // The soil's speed (in the bed) and the particles riding above it make up all of them.
  for (const char* event : {"at_jaw_open", "at_exit"}) {
    const nlohmann::json& v = m["velocity"][event];
    EXPECT_DOUBLE_EQ(
        std::max(v["max_speed"].get<double>(), v["above_surface"]["max_speed"].get<double>()),
        v["max_speed_all"].get<double>())
        << event;
  }

  // A second run with the same inputs measures again without rerunning anything: it says so,
  // and no run record is rewritten (a wall-clock bound would fail on a busy machine).
  std::map<std::string, fs::file_time_type> written;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (e.path().filename() == "run.json") written[e.path().string()] = e.last_write_time();
  }
  ASSERT_FALSE(written.empty());
  const std::string again = run(args + " --no-report", status);
  ASSERT_EQ(status, 0) << again;
  EXPECT_NE(again.find("reusing the bed"), std::string::npos) << again;
  EXPECT_NE(again.find("pass already done"), std::string::npos) << again;
  for (const auto& [path, time] : written) {
    EXPECT_EQ(fs::last_write_time(path), time) << path << " was rewritten";
  }

  // The report (needs Debian's python3-matplotlib and python3-markdown).
  if (std::system("/usr/bin/python3 -c 'import matplotlib, markdown' 2>/dev/null") == 0) {
    const std::string report = run("report " + out.string(), status);
    ASSERT_EQ(status, 0) << report;
    for (const char* f :
         {"report.md", "report.html", "figures/force_time.png", "figures/max_force.png",
          "figures/jaw_angle.png", "figures/section_side.png", "figures/section_top.png",
          "figures/velocity_jaw_open.png", "figures/velocity_exit.png"}) {
      EXPECT_TRUE(fs::exists(out / f)) << f;
    }
    // Every picture and link of report.html that is a file resolves, relative to the report
    // (captions with "(" once cut five of seven <img> short).
    const std::string html = read_text(out / "report.html");
    std::size_t links = 0;
    for (const std::string attribute : {"src=\"", "href=\""}) {
      for (std::size_t at = html.find(attribute); at != std::string::npos;
           at = html.find(attribute, at + 1)) {
        const std::size_t begin = at + attribute.size();
        const std::string target = html.substr(begin, html.find('"', begin) - begin);
        if (target.empty() || target[0] == '#' || target.find("://") != std::string::npos) continue;
        ++links;
        EXPECT_TRUE(fs::exists(out / target)) << "report.html links " << target;
      }
    }
    EXPECT_GE(links, 7u) << "the seven figures above, at least";
  }
}

TEST(HoleformCommand, BadExperimentNamesTheKey) {
  const fs::path file = clod::test::scratch_path("bad_holeform.yaml");
  std::ofstream(file) << "bed: " << CLOD_SOURCE_DIR << "/tests/mbd/data/tiny_bed.yaml\n"
                      << "seeder: {tip_radius: 0.3, wheel_speed: 2}\n";
  int status = 0;
  std::string log = run(
      "holeform " + file.string() + " --out " + clod::test::scratch_path("bad").string(), status);
  EXPECT_NE(status, 0);
  EXPECT_NE(log.find("wheel_speed"), std::string::npos) << log;
  std::ofstream(file) << "bed: " << CLOD_SOURCE_DIR << "/tests/mbd/data/tiny_bed.yaml\n"
                      << "seeder: {insertion_depth: 0.09}\n";
  log = run("holeform " + file.string() + " --out " + clod::test::scratch_path("bad").string(),
            status);
  EXPECT_NE(status, 0);
  EXPECT_NE(log.find("insertion_depth"), std::string::npos) << log;
}

TEST(HoleformCommand, StlDeviceInAResizedBin) {
  // A punch of one's own (here the cone, written by clod shape in millimetres) in a bin the
  // experiment makes smaller than the bed scene's: the bed is built from the resized scene, the
  // pass reads the device's mesh from its folder, and a changed bin builds a new bed.
  const fs::path dir = clod::test::scratch_path("holeform_stl");
  fs::remove_all(dir);
  fs::create_directories(dir);
  int status = 0;
  std::string log =
      run("shape punch-cone --ascii --scale 1000 --out " + (dir / "mine.stl").string(), status);
  ASSERT_EQ(status, 0) << log;
  std::ofstream(dir / "experiment.yaml")
      << "bed: " << CLOD_SOURCE_DIR << "/tests/mbd/data/tiny_bed.yaml\n"
      << "bin: {length: 0.08, width: 0.04, scene_depth: 0.025}\n"
      << "devices: [{name: mine, stl: mine.stl, scale: 0.001, study: cone}]\n"
      << "seeder: {insertion_depth: 0.015, coupling_interval: 2.0e-4}\n"
      << "output: {forces_interval: 0.002, section_interval: 0.02, section_half_width: 0.008, "
         "vtk: false}\n";
  const fs::path out = dir / "out";
  const std::string args =
      "holeform " + (dir / "experiment.yaml").string() + " --out " + out.string() + " -j 2";
  log = run(args + " --no-report", status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_TRUE(fs::exists(out / "bed.yaml"));
  EXPECT_TRUE(fs::exists(out / "mine" / "punch.stl"));
  const nlohmann::json all = read_json(out / "metrics.json");
  const auto& bin = all["bed"]["bin"];
  EXPECT_NEAR(bin["max"][0].get<double>() - bin["min"][0].get<double>(), 0.08, 1e-12);
  EXPECT_NEAR(bin["max"][1].get<double>() - bin["min"][1].get<double>(), 0.04, 1e-12);
  EXPECT_EQ(all["bed"]["particles"].get<int>(), 3 * 275);  // 430 x 0.8 x 0.8, rounded
  const nlohmann::json& m = all["devices"]["mine"];
  EXPECT_EQ(m["shape"]["kind"], "stl");
  EXPECT_NEAR(m["shape"]["envelope"]["length"].get<double>(), 0.074, 1e-9);
  EXPECT_GT(m["study"]["max_force"].get<double>(), 7.0);  // the study's cone beside it
  EXPECT_GT(m["force"]["device"]["max"].get<double>(), 0.0);
  EXPECT_GE(m["events"]["tip_enters_soil"].get<double>(),
            m["events"]["punch_enters_soil"].get<double>());
  // Another bin: a new bed.
  log = run(args + " --no-report --set bin.length=0.06", status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("building the bed"), std::string::npos) << log;
  // No bin: the bed scene's own, so a new bed again and no resized scene left behind.
  std::ofstream(dir / "experiment.yaml")
      << "bed: " << CLOD_SOURCE_DIR << "/tests/mbd/data/tiny_bed.yaml\n"
      << "devices: [{name: mine, stl: mine.stl, scale: 0.001}]\n"
      << "seeder: {insertion_depth: 0.015, coupling_interval: 2.0e-4}\n";
  log = run(args + " --no-report", status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("building the bed"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "bed.yaml"));
  EXPECT_EQ(read_json(out / "metrics.json")["devices"]["mine"]["study"]["max_force"], 0.0);
}

}  // namespace

// The last frame of a particles.csv, as text (a restart writes the same numbers or fails this).
std::string last_frame(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line, time, frame;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const std::string t = line.substr(0, line.find(','));
    if (t != time) frame.clear(), time = t;
    frame += line + '\n';
  }
  return frame;
}

TEST(HoleformCommand, AnInterruptedBedResumesFromItsCheckpoint) {
  // A full-size bed takes hours: a build that was stopped continues from its latest checkpoint
  // and ends where an uninterrupted build ends, bit for bit. The interruption is made as a kill
  // leaves it: a run folder whose run.json still says "running", with a checkpoint at 0.25 s
  // and a particles.csv that stops before the bed is at rest.
  const fs::path dir = clod::test::scratch_path("holeform_resume");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string bed = std::string(CLOD_SOURCE_DIR) + "/tests/mbd/data/tiny_bed.yaml";
  std::ofstream(dir / "experiment.yaml") << "bed: " << bed << "\ndevices: [square]\n";
  const fs::path out = dir / "out";
  int status = 0;
  std::string log = run("run " + bed + " --out " + (out / "bed").string() +
                            " --set simulation.end_time=0.4 --set output.checkpoint_interval=0.25"
                            " -q -j 2",
                        status);
  ASSERT_EQ(status, 0) << log;
  ASSERT_TRUE(fs::exists(out / "bed" / "checkpoint" / "latest.ckpt"));
  nlohmann::json record = read_json(out / "bed" / "run.json");
  record["status"] = "running";
  std::ofstream(out / "bed" / "run.json") << record.dump(2);

  const std::string experiment = (dir / "experiment.yaml").string();
  log = run("holeform " + experiment + " --out " + out.string() + " --bed-only -j 1", status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("resuming the bed"), std::string::npos) << log;
  EXPECT_EQ(log.find("building the bed"), std::string::npos) << log;
  const nlohmann::json resumed = read_json(out / "bed" / "run.json");
  EXPECT_EQ(resumed["status"], "finished");
  EXPECT_NE(resumed["restarted_from"].get<std::string>().find("bed-resume.ckpt"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(out / "bed-resume.ckpt"));  // used up
  EXPECT_FALSE(fs::exists(out / "square"));           // --bed-only: no pass

  const fs::path straight = dir / "straight";
  log = run("holeform " + experiment + " --out " + straight.string() + " --bed-only -j 2", status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("building the bed"), std::string::npos) << log;
  const std::string expected = last_frame(straight / "bed" / "particles.csv");
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(last_frame(out / "bed" / "particles.csv"), expected);
  EXPECT_GT(resumed["final"]["time"].get<double>(), 0.5);  // past the interruption and `after`

  // A finished bed is reused, not resumed.
  log = run("holeform " + experiment + " --out " + out.string() + " --bed-only -j 1", status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("reusing the bed"), std::string::npos) << log;
}

TEST(HoleformCommand, ReplicatesAreBedsOfSuccessiveSeeds) {
  // --replicates 2: the experiment folder is replicate 1 (the bed scene's seed, 5), replicate-2
  // has a bed of seed 6; the metrics give both, the orderings judge their means, the report has
  // the orderings figure, and a second call runs nothing again.
  const fs::path out = clod::test::scratch_path("holeform_replicates");
  fs::remove_all(out);
  const std::string experiment =
      std::string(CLOD_SOURCE_DIR) + "/tests/mbd/data/tiny_holeform.yaml";
  const std::string args = "holeform " + experiment + " --out " + out.string() +
                           " --set devices=[square,cone,bionic] --replicates 2 -j 2";
  int status = 0;
  const std::string log = run(args, status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_EQ(read_json(out / "bed" / "run.json")["seed"].get<int>(), 5);
  EXPECT_EQ(read_json(out / "replicate-2" / "bed" / "run.json")["seed"].get<int>(), 6);
  // Each bed's blank pass (no seeder) measures the bed's own creep.
  EXPECT_EQ(read_json(out / "blank" / "run.json")["status"], "finished");
  EXPECT_TRUE(fs::exists(out / "replicate-2" / "blank" / "particles.csv"));
  const nlohmann::json all = read_json(out / "metrics.json");
  EXPECT_EQ(all["replicates"]["count"].get<int>(), 2);
  EXPECT_GE(all["bed"]["creep"]["median"].get<double>(), 0.0);
  EXPECT_LE(all["bed"]["creep"]["fraction_over_threshold"].get<double>(), 1.0);
  EXPECT_EQ(all["replicates"]["bed_seeds"], nlohmann::json::parse("[5, 6]"));
  const nlohmann::json second = read_json(out / "replicate-2" / "metrics.json");
  const nlohmann::json& force = all["orderings"][0];
  ASSERT_EQ(force["metric"], "max resultant force on the device");
  double sum[3] = {0, 0, 0};
  int holding = 1;
  const char* names[3] = {"square", "cone", "bionic"};
  for (const nlohmann::json* r : {&all, &second}) {
    double f[3];
    for (int d = 0; d < 3; ++d) {
      f[d] = (*r)["devices"][names[d]]["force"]["device"]["max"].get<double>();
      sum[d] += f[d];
    }
    holding += (f[0] > f[1] && f[1] > f[2]) ? 1 : 0;
  }
  --holding;
  for (int d = 0; d < 3; ++d) {
    EXPECT_DOUBLE_EQ(force["devices"][names[d]]["mean"].get<double>(), 0.5 * sum[d]) << names[d];
  }
  EXPECT_EQ(force["replicates_holding"].get<int>(), holding);
  EXPECT_EQ(force["reproduced"].get<bool>(), sum[0] > sum[1] && sum[1] > sum[2]);
  // Two beds of different seeds are different beds.
  EXPECT_NE(last_frame(out / "bed" / "particles.csv"),
            last_frame(out / "replicate-2" / "bed" / "particles.csv"));
  EXPECT_NE(log.find("The study's orderings:"), std::string::npos) << log;
  // The tiny bin confines the square's zone: that is said in the log and in the report.
  const nlohmann::json& reaches = all["devices"]["square"]["disturbance"]["reaches"];
  ASSERT_TRUE(reaches.is_array());
  EXPECT_EQ(log.find("warning: square: the disturbed zone reaches") != std::string::npos,
            !reaches.empty())
      << log;
  EXPECT_NE(log.find("of 2 replicates"), std::string::npos) << log;
  const std::string table = read_text(out / "comparison.md");
  EXPECT_NE(table.find(" ± "), std::string::npos) << table;
  EXPECT_TRUE(fs::exists(out / "figures" / "orderings.png"));
  EXPECT_TRUE(fs::exists(out / "figures" / "surface_height.png"));
  // The tools' outline in the section, at the section's frames: punch and jaw both cut.
  const std::string outline = read_text(out / "square" / "section_meshes.csv");
  EXPECT_NE(outline.find(",punch0,"), std::string::npos);
  EXPECT_NE(outline.find(",jaw0,"), std::string::npos);
  const std::string report = read_text(out / "report.md");
  EXPECT_NE(report.find("figures/orderings.png"), std::string::npos);
  EXPECT_NE(report.find("Black: the punch's outline"), std::string::npos);
  EXPECT_NE(report.find("2 beds (seeds 5, 6)"), std::string::npos) << report;
  EXPECT_EQ(report.find("**Bin boundaries.**") != std::string::npos, !reaches.empty());

  const std::string again = run(args + " --no-report", status);
  ASSERT_EQ(status, 0) << again;
  EXPECT_EQ(again.find("running the pass"), std::string::npos) << again;
  EXPECT_EQ(again.find("building the bed"), std::string::npos) << again;
  // The folder can be moved: its passes name the bed relative to themselves, so nothing is run
  // again in the new place.
  const std::string pass_text = read_text(out / "cone" / "pass.yaml");
  EXPECT_NE(pass_text.find("csv: ../bed/particles.csv"), std::string::npos) << pass_text;
  const fs::path moved = out.string() + "_moved";
  fs::remove_all(moved);
  fs::rename(out, moved);
  const std::string there =
      run("holeform " + experiment + " --out " + moved.string() +
              " --set devices=[square,cone,bionic] --replicates 2 -j 2 --no-report",
          status);
  ASSERT_EQ(status, 0) << there;
  EXPECT_EQ(there.find("running the pass"), std::string::npos) << there;
  EXPECT_EQ(there.find("building the bed"), std::string::npos) << there;
  fs::rename(moved, out);
  // --bed gives one bed to every replicate: refused.
  const std::string both = run(args + " --bed " + (out / "bed" / "particles.csv").string(), status);
  EXPECT_EQ(WEXITSTATUS(status), 2) << both;
  EXPECT_NE(both.find("give --bed or --replicates"), std::string::npos) << both;
}

TEST(HoleformCommand, SensitivityRunsADesignOverTheUnknownsAndTheMainJobPrintsIt) {
  // Two unknowns: a 2^2 design, four comparisons over the experiment's one bed; the verdicts
  // count the points where each ordering held, and a plain run afterwards prints them.
  const fs::path out = clod::test::scratch_path("holeform_sensitivity");
  fs::remove_all(out);
  const std::string experiment =
      std::string(CLOD_SOURCE_DIR) + "/tests/mbd/data/tiny_holeform.yaml";
  const std::string base = "holeform " + experiment + " --out " + out.string() +
                           " --set devices=[square,cone,bionic] -j 2";
  int status = 0;
  std::string log = run(base +
                            " --sensitivity --factor seeder.forward_speed=0.6:1.1"
                            " --factor seeder.insertion_depth=0.015:0.025",
                        status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_EQ(log.find("building the bed") != std::string::npos, true) << log;
  const nlohmann::json s = read_json(out / "sensitivity" / "sensitivity.json");
  ASSERT_EQ(s["points"].size(), 4u);
  EXPECT_EQ(
      s["points"][3]["overrides"],
      nlohmann::json::parse(R"(["seeder.forward_speed=1.1", "seeder.insertion_depth=0.025"])"));
  // Every point shares the one bed.
  for (int p = 1; p <= 4; ++p) {
    EXPECT_FALSE(fs::exists(out / "sensitivity" / ("point-" + std::to_string(p)) / "bed"));
    EXPECT_TRUE(fs::exists(out / "sensitivity" / ("point-" + std::to_string(p)) / "square"));
  }
  const nlohmann::json& v = s["verdicts"];
  ASSERT_EQ(v.size(), 7u);
  for (std::size_t k = 0; k < v.size(); ++k) {
    int holds = 0;
    for (const auto& point : s["points"]) holds += point["orderings"][k]["reproduced"].get<bool>();
    EXPECT_EQ(v[k]["holds"].get<int>(), holds) << v[k]["metric"];
  }
  EXPECT_NE(log.find("Sensitivity to the unknowns"), std::string::npos) << log;
  // A factor that is not KEY=LOW:HIGH is refused before anything runs.
  const std::string bad = run(base + " --sensitivity --factor seeder.slip=1", status);
  EXPECT_EQ(WEXITSTATUS(status), 2) << bad;
  EXPECT_NE(bad.find("KEY=LOW:HIGH"), std::string::npos) << bad;

  log = run(base + " --no-report", status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("Sensitivity to the unknowns"), std::string::npos) << log;
  EXPECT_EQ(read_json(out / "metrics.json")["sensitivity"], v);
}

TEST(HoleformCommand, APassWithVtkFramesIsAnimatedByParaView) {
  // output.vtk_interval gives the pass VTK frames; tools/animate_pass.py (pvpython, under
  // xvfb-run without a display) renders one picture per frame. Skipped where ParaView is not
  // installed (it is optional: apt-get install paraview xvfb).
  if (std::system("command -v pvpython > /dev/null && command -v xvfb-run > /dev/null") != 0)
    GTEST_SKIP() << "pvpython or xvfb-run not installed";
  const fs::path out = clod::test::scratch_path("holeform_animation");
  fs::remove_all(out);
  const std::string experiment =
      std::string(CLOD_SOURCE_DIR) + "/tests/mbd/data/tiny_holeform.yaml";
  int status = 0;
  std::string log = run("holeform " + experiment + " --out " + out.string() +
                            " --device square --set output.vtk=true --set output.vtk_interval=0.1"
                            " --no-report -j 2",
                        status);
  ASSERT_EQ(status, 0) << log;
  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(out / "square" / "particles"))
    frames += e.path().filename().string().rfind("particles_", 0) == 0 ? 1 : 0;
  EXPECT_GE(frames, 4u);  // 0, 0.1, 0.2, 0.3 s and the last state
  const std::string command = "xvfb-run -a pvpython " + std::string(CLOD_SOURCE_DIR) +
                              "/tools/animate_pass.py " + (out / "square").string() +
                              " --size 320 180 > " + (out / "animate.log").string() + " 2>&1";
  // xvfb-run -a can hand out a display whose server is still going down from a run just before
  // ("bad X server connection"): that race is the X server's, so it gets three tries.
  int rendered = -1;
  for (int attempt = 0; attempt < 3 && rendered != 0; ++attempt)
    rendered = std::system(command.c_str());
  if (rendered != 0) {
    // The last try's log, which says why (it went once under a fully loaded sanitizer suite,
    // exit status 134 three times, and passed alone).
    std::ifstream in(out / "animate.log");
    const std::string why((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    FAIL() << command << " exited with status " << rendered << ":\n" << why;
  }
  for (std::size_t k = 0; k < frames; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "pass_%04zu.png", k);
    EXPECT_GT(fs::file_size(out / "square" / "animation" / name), 1000u) << name;
  }
}
