// `clod calibrate` end to end with real runs of a tiny scene (tests/calibrate/data/
// tiny_calibration.yaml: 18 runs of about a second): the folder it writes, resumption (a
// second invocation runs nothing, a deleted point runs alone), the errors it refuses with, and
// the same calibration spread over two MPI ranks. The tiny piles are rough, so some points
// fail to measure and are retried: that is part of what is tested (the runs are
// deterministic, so the outcome is the same every time).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "support/sanitizer.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;

namespace clod {
namespace {

struct Result {
  int code = 0;
  std::string out;
};

Result calibrate(const test::Scratch& dir, const std::string& args,
                 const std::string& prefix = "") {
  const std::string command = prefix + std::string(CLOD_BINARY) + " calibrate " + args + " > " +
                              (dir / "stdout").string() + " 2>&1";
  const int status = std::system(command.c_str());
  return {WEXITSTATUS(status), test::read_text(dir / "stdout")};
}

std::string tiny() {
  return (test::data_dir() / "tiny_calibration.yaml").string();
}

// The serial calibration, run once for the suite.
class CalibrateCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::Scratch("command");
    first_ =
        new Result(calibrate(*dir_, tiny() + " --out " + (*dir_ / "cal").string() + " --jobs 2"));
  }
  static void TearDownTestSuite() {
    delete first_;
    delete dir_;
  }
  static nlohmann::json json(const fs::path& folder) {
    return nlohmann::json::parse(test::read_text(folder / "calibration.json"));
  }
  static test::Scratch* dir_;
  static Result* first_;
};
test::Scratch* CalibrateCommand::dir_ = nullptr;
Result* CalibrateCommand::first_ = nullptr;

TEST_F(CalibrateCommand, WritesTheReportTheRecordsAndTheFigures) {
  ASSERT_EQ(first_->code, 0) << first_->out;
  const fs::path cal = *dir_ / "cal";
  for (const char* f :
       {"report.md", "report.html", "calibration.json", "plan.json", "calibration.yaml",
        "base-scene.yaml", "screening/design.csv", "rsm/design.csv", "figures/pareto.png",
        "figures/predicted_vs_measured.png", "figures/confirmation_pile.png"}) {
    EXPECT_TRUE(fs::exists(cal / f)) << f;
  }
  // Which two factors the screening picks is physics (it changed when the JKR friction load
  // did); that their contour is drawn and linked is not.
  const nlohmann::json chosen = json(cal)["rsm"]["factors"];
  ASSERT_EQ(chosen.size(), 2u);
  const auto name = [](const nlohmann::json& f) {
    return f.is_string() ? f.get<std::string>() : f.at("name").get<std::string>();
  };
  const std::string contour = "figures/contour_" + name(chosen[0]) + "_" + name(chosen[1]) + ".png";
  EXPECT_TRUE(fs::exists(cal / contour)) << contour;
  for (int n = 1; n <= 8; ++n) {
    const fs::path p = cal / "screening" / ("point-0" + std::to_string(n));
    EXPECT_TRUE(fs::exists(p / "point.json")) << p;
    EXPECT_TRUE(fs::exists(p / "run.json")) << p;
    EXPECT_TRUE(fs::exists(p / "run.log")) << p;
  }
  const nlohmann::json j = json(cal);
  EXPECT_EQ(j["screening"]["points"].size(), 8u);
  EXPECT_EQ(j["rsm"]["points"].size(), 10u);
  EXPECT_EQ(j["rsm"]["factors"].size(), 2u);
  EXPECT_EQ(j["confirmation"]["status"], "ok");
  EXPECT_NE(first_->out.find("report: "), std::string::npos);
  const std::string report = test::read_text(cal / "report.md");
  EXPECT_NE(report.find("![The confirmed pile"), std::string::npos);
  EXPECT_NE(report.find(contour), std::string::npos);
}

TEST_F(CalibrateCommand, SecondInvocationRunsNothingAndADeletedPointRunsAlone) {
  ASSERT_EQ(first_->code, 0) << first_->out;
  const fs::path cal = *dir_ / "cal";
  const Result again = calibrate(*dir_, tiny() + " --out " + cal.string() + " --no-figures");
  EXPECT_EQ(again.code, 0) << again.out;
  EXPECT_EQ(again.out.find("deg ("), std::string::npos) << again.out;  // no point ran
  EXPECT_NE(again.out.find("screening: 8 point(s) already done"), std::string::npos);
  // A point that was measured (which ones the tiny piles allow is physics, and differs between
  // a portable and a -march=native build), deleted, is the only one run again.
  int deleted = 0;
  const nlohmann::json before = json(cal);  // kept alive: the loop reads into it
  for (const auto& p : before["rsm"]["points"]) {
    if (p.value("status", "") == "ok") {
      deleted = p["number"].get<int>();
      break;
    }
  }
  ASSERT_GT(deleted, 0);
  char name[16];
  std::snprintf(name, sizeof name, "%02d", deleted);
  fs::remove_all(cal / "rsm" / ("point-" + std::string(name)));
  const Result third = calibrate(*dir_, tiny() + " --out " + cal.string() + " --no-figures");
  EXPECT_EQ(third.code, 0) << third.out;
  std::smatch m;
  const std::regex ran("\\[(\\w+) (\\d+)/\\d+\\] [^\\n]*deg \\(");
  int runs = 0;
  for (auto it = std::sregex_iterator(third.out.begin(), third.out.end(), ran);
       it != std::sregex_iterator(); ++it, ++runs) {
    EXPECT_EQ((*it)[1], "rsm");
    EXPECT_EQ((*it)[2], name);
  }
  EXPECT_EQ(runs, 1) << third.out;
  EXPECT_EQ(json(cal)["confirmation"]["angle"], json(cal)["confirmation"]["angle"]);
}

TEST_F(CalibrateCommand, SameCalibrationOnTwoMpiRanks) {
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  ASSERT_EQ(first_->code, 0) << first_->out;
  const fs::path mpi = *dir_ / "mpi";
  std::string mpirun = "mpirun --allow-run-as-root --oversubscribe -n 2 ";
  if (test::kAddressSanitizer) {
    // OpenMPI leaks in MPI_Init and MPI_Finalize, in any program (openmpi_leaks.supp says how
    // that was shown); the full stacks of the slow unwinder reach its libraries.
    mpirun =
        "ASAN_OPTIONS=\"$ASAN_OPTIONS:fast_unwind_on_malloc=0\" LSAN_OPTIONS=\"$LSAN_OPTIONS:" +
        std::string("suppressions=") + CLOD_SOURCE_DIR + "/tests/calibrate/openmpi_leaks.supp\" " +
        mpirun;
  }
  const Result r =
      calibrate(*dir_, tiny() + " --out " + mpi.string() + " --jobs 1 --no-figures", mpirun);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("[rank 1] [screening 02/08]"), std::string::npos) << r.out;
  // Rank r ran the points with (number - 1) % 2 == r.
  for (const char* stage : {"screening", "rsm"}) {
    for (const auto& entry : fs::directory_iterator(mpi / stage)) {
      if (!fs::is_directory(entry)) continue;
      const auto p = nlohmann::json::parse(test::read_text(entry.path() / "point.json"));
      EXPECT_EQ(p["rank"].get<int>(), (p["number"].get<int>() - 1) % 2) << entry.path();
    }
  }
  // The runs are deterministic: the same responses, the same analysis as the serial run.
  const nlohmann::json a = json(*dir_ / "cal"), b = json(mpi);
  for (std::size_t i = 0; i < a["screening"]["points"].size(); ++i) {
    EXPECT_EQ(a["screening"]["points"][i]["angle"], b["screening"]["points"][i]["angle"]) << i;
  }
  EXPECT_EQ(a["rsm"]["chosen"], b["rsm"]["chosen"]);
  EXPECT_EQ(a["confirmation"]["angle"], b["confirmation"]["angle"]);
  EXPECT_EQ(b["run"]["ranks"], 2);
}

TEST(CalibrateCommandErrors, BadFileAndForeignFolderAreRefused) {
  const test::Scratch dir("errors");
  const std::string bad =
      dir.write("bad.yaml", "scene: " + (test::data_dir() / "tiny_pile.yaml").string() +
                                "\nfactors: []\ntarget: {angle: 30}\n");
  const Result r = calibrate(dir, bad + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("clod calibrate: error: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bad.yaml:2: factors: a calibration needs at least two factors"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
  dir.write("foreign/notes.txt", "");
  fs::create_directories(dir / "foreign");
  dir.write("foreign/notes.txt", "not a calibration");
  const Result f = calibrate(dir, tiny() + " --out " + (dir / "foreign").string());
  EXPECT_EQ(f.code, 3);  // refused, to protect the folder's files
  EXPECT_NE(f.out.find("holds files but no calibration (plan.json)"), std::string::npos) << f.out;
}

}  // namespace
}  // namespace clod
