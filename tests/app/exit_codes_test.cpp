// The exit codes of the clod executable, the same for every subcommand (README.md, "Exit
// codes"): 0 success, 1 the result failed, 2 bad input or usage, 3 refused to protect existing
// data, 4 internal error. Each is checked on several subcommands, with the message's wording.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/sanitizer.hpp"
#include "support/shell_command.hpp"

namespace fs = std::filesystem;

namespace clod {
namespace {

using Result = test::CommandResult;
using test::read_text;

class ExitCodes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("clod_exit_codes_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // `clod ARGS` in a shell (ARGS as written), with its exit status, stdout and stderr.
  Result clod(const std::string& args, const std::string& prefix = "") const {
    return test::run_shell(prefix + std::string(CLOD_BINARY) + " " + args, dir_ / "out",
                           dir_ / "err");
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

const std::string kScenes = std::string(CLOD_SOURCE_DIR) + "/scenes/examples/";

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(ExitCodes, VersionAndHelpAre0) {
  const Result v = clod("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_TRUE(std::regex_search(v.out, std::regex(R"(^clod \d+\.\d+\.\d+ \(\S+\)\n$)"))) << v.out;
  for (const char* help : {"--help", "run --help", "doe analyze --help", "calibrate --help"}) {
    EXPECT_EQ(clod(help).code, 0) << help;
  }
  EXPECT_EQ(clod("validate " + kScenes + "head_on_glass.yaml").code, 0);
}

TEST_F(ExitCodes, UsageErrorsAre2NotCli11Codes) {
  // CLI11 alone exits with 104 to 109 for these.
  for (const std::string& args : std::vector<std::string>{
           "", "run", "run " + kScenes + "head_on_glass.yaml --out x --threads abc",
           "validate " + kScenes + "head_on_glass.yaml --no-such-option", "doe analyze", "doe",
           "shape sphere --out x.stl", "repose", "density", "holeform", "report", "calibrate",
           "repose x --directions many"}) {
    const Result r = clod(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "error: ")) << args << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "--help")) << args << "\n" << r.err;
  }
}

TEST_F(ExitCodes, UnknownSubcommandIs2AndNamesTheCommands) {
  Result r = clod("bogus scene.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "unknown command 'bogus'")) << r.err;
  EXPECT_TRUE(contains(r.err, "run validate shape")) << r.err;
  r = clod("rnu scene.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "did you mean 'run'?")) << r.err;
}

TEST_F(ExitCodes, BadInputIs2ForEverySubcommand) {
  const std::string bad = write("bad.yaml", "simulation: {end_time: 1}\nbogus: 1\n");
  const std::string csv = write("bad.csv", "time,id,x,y,z,radius,material\n0,1,0,0,abc,1e-3,s\n");
  const std::string table = write("table.csv", "X2,angle\n1,30\n-1,abc\n");
  // Today (before the common policy) repose, doe and density gave 1, shape 2 or 3.
  for (const std::string& args : std::vector<std::string>{
           "validate " + bad, "run " + bad + " --out " + path("o"), "repose " + path("none"),
           "repose " + csv, "density " + csv + " --particle-density 2600",
           "doe analyze " + table + " --factors X2 --response angle",
           "doe design ccd --factors 99999999999 --out -",
           "shape cylinder --segments 10 --out " + path("c.stl"),
           "holeform " + bad + " --out " + path("h"), "report " + path("none"),
           "calibrate " + bad + " --out " + path("cal")}) {
    const Result r = clod(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_TRUE(std::regex_search(r.err, std::regex("^clod [a-z ]+: error: "))) << r.err;
  }
  EXPECT_FALSE(fs::exists(path("o")));
}

TEST_F(ExitCodes, ABedSceneReadAsPlainYamlHasItsLine) {
  // clod holeform's bin: reads the bed scene as a YAML tree before the scene reader does:
  // yaml-cpp's "bad conversion" and its syntax errors were internal errors (exit 4).
  write("bed.yaml", "simulation: {end_time: 1}\nwalls: [{type: [box], min: [0, 0, 0]}]\n");
  write("broken.yaml", "simulation: {end_time: 1\n");
  Result r = clod("holeform " + write("a.yaml", "bed: bed.yaml\nbin: {length: 0.2}\n") + " --out " +
                  path("a"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "bed.yaml:2: a list or mapping where a single value belongs"))
      << r.err;
  EXPECT_FALSE(contains(r.err, "conversion")) << r.err;
  r = clod("holeform " + write("b.yaml", "bed: broken.yaml\nbin: {length: 0.2}\n") + " --out " +
           path("b"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "broken.yaml:2: YAML syntax error")) << r.err;
}

TEST_F(ExitCodes, RefusingToOverwriteIs3) {
  const std::string scene = kScenes + "head_on_glass.yaml";
  ASSERT_EQ(clod("run " + scene + " --out " + path("run") + " -q").code, 0);
  Result r = clod("run " + scene + " --out " + path("run") + " -q");
  EXPECT_EQ(r.code, 3);
  EXPECT_TRUE(contains(r.err, "clod run: refused: ")) << r.err;
  EXPECT_TRUE(contains(r.err, "pass --overwrite")) << r.err;

  ASSERT_EQ(clod("shape plate --out " + path("p.stl")).code, 0);
  r = clod("shape plate --out " + path("p.stl"));
  EXPECT_EQ(r.code, 3);  // today 2
  EXPECT_TRUE(contains(r.err, "already exists")) << r.err;

  fs::create_directories(dir_ / "foreign");
  write("foreign/notes.txt", "not a calibration");
  const std::string calibration =
      std::string(CLOD_SOURCE_DIR) + "/tests/calibrate/data/tiny_calibration.yaml";
  r = clod("calibrate " + calibration + " --out " + path("foreign"));
  EXPECT_EQ(r.code, 3);  // today 2
  EXPECT_TRUE(contains(r.err, "holds files but no calibration")) << r.err;
}

TEST_F(ExitCodes, AFailedRunIs1) {
  // Two glass spheres pressed 10 % into each other with a time step 100 times the stable one
  // (allowed on request): the first step flings them apart faster than a step can resolve, and
  // the run stops (a start at 1e200 m/s is now refused before the run, as bad input).
  const std::string scene = write(
      "nan.yaml", R"(simulation: {time_step: 1.0e-4, allow_large_time_step: true, end_time: 1.0e-2}
materials: {glass: {density: 2500, shear_modulus: 2.6e10, poisson: 0.25}}
interactions: [{materials: [glass, glass], restitution: 0.5}]
particles:
  - {material: glass, radius: 0.005, position: [0, 0, 0]}
  - {material: glass, radius: 0.005, position: [0.0095, 0, 0]}
)");
  const Result r = clod("run " + scene + " --out " + path("nan") + " -q");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "clod run: failed: particle 0")) << r.err;
  EXPECT_EQ(nlohmann::json::parse(read_text(dir_ / "nan" / "run.json"))["status"], "failed");
}

TEST_F(ExitCodes, OutOfMemoryIs4WithoutStdBadAlloc) {
  if (test::kAddressSanitizer) {
    // Its shadow memory needs terabytes of address space, which ulimit -v refuses, and a failed
    // new ends the program with a report instead of throwing std::bad_alloc: the path under
    // test does not exist in that build.
    GTEST_SKIP() << "not under AddressSanitizer";
  }
  // 5 x 10^6 funnel cells (10^7 triangles, the most a shape may have) need about 250 MB; the
  // address space is limited to 200 MB.
  const Result r = clod("shape funnel --segments 1000 --rings 5000 --out " + path("f.stl"),
                        "ulimit -v 200000; ");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_TRUE(contains(r.err, "clod shape: error: out of memory")) << r.err;
  EXPECT_FALSE(contains(r.err, "bad_alloc")) << r.err;
}

}  // namespace
}  // namespace clod
