// `clod doe analyze` and `clod doe design` through CLI11, as a user runs them.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cmd_doe.hpp"
#include "app/exit_status.hpp"
#include "test_util.hpp"

namespace {

struct Result {
  int code = 0;
  std::string out;
  std::string err;
};

Result run(std::vector<std::string> args) {
  CLI::App app{"clod"};
  app.require_subcommand(1);
  clod::register_doe_command(app);
  args.insert(args.begin(), "clod");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out;
  std::ostringstream err;
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  auto* old_err = std::cerr.rdbuf(err.rdbuf());
  Result r;
  r.code = clod::run_command_line(app, static_cast<int>(argv.size()), argv.data());
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("clod_doe_test_" + name)).string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kTable7 = clod::doe::test::data_path("table7_central_composite.csv");
const std::string kTable4 = clod::doe::test::data_path("table4_plackett_burman.csv");

TEST(Cli, AnalyzeQuadraticReducedWithTargetAsJson) {
  const Result r =
      run({"doe", "analyze", kTable7, "--factors", "X2,X3,X5,X7", "--response", "angle", "--model",
           "quadratic", "--reduce", "--target", "39.37", "--bounds", "-2,2", "--levels",
           "X2@0.4:0.1,X3@0.2:0.075,X5@0.4:0.1,X7@0.2:0.075", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["terms"].size(), 5u);
  EXPECT_EQ(j["terms"][4]["term"], "X5^2");
  EXPECT_NEAR(j["coefficients"]["1"].get<double>(), 41.86, 0.005);
  EXPECT_NEAR(j["coefficients"]["X5^2"].get<double>(), -0.78, 0.005);
  ASSERT_FALSE(j["solutions"].empty());
  const auto& s = j["solutions"][0];
  EXPECT_NEAR(s["predicted"].get<double>(), 39.37, 0.05);
  EXPECT_NEAR(s["actual"]["X2"].get<double>(), 0.4 + 0.1 * s["coded"]["X2"].get<double>(), 1e-12);
}

TEST(Cli, AnalyzeFullQuadraticMarkdown) {
  const Result r = run({"doe", "analyze", kTable7, "--factors", "X2,X3,X5,X7", "--response",
                        "angle", "--model", "quadratic"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| Model | 438.2817 | 14 | 31.3058 | 16.0279 | < 0.0001 | ** |"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| Lack of Fit | 24.4910 | 10 | 2.4491 | 2.5474 | 0.1569 |"),
            std::string::npos);
  EXPECT_NE(r.out.find("| R² | 0.9373 |"), std::string::npos);
}

TEST(Cli, AnalyzeScreeningWithDummyError) {
  const Result r =
      run({"doe", "analyze", kTable4, "--factors", "X1,X2,X3,X4,X5,X6,X7", "--response", "angle",
           "--model", "linear", "--error-from", "X8,X9,X10,X11", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["terms"][1]["f"].get<double>(), 44.02, 0.005);
  EXPECT_NEAR(j["terms"][0]["p"].get<double>(), 0.0613, 5e-5);
  EXPECT_EQ(j["residual"]["df"], 4);
  EXPECT_TRUE(j["lack_of_fit"].is_null());
}

TEST(Cli, AnalyzeErrorsNameFileColumnAndRemedy) {
  Result r = run({"doe", "analyze", kTable7, "--factors", "X2,X4", "--response", "angle"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(kTable7), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'X4'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the columns are"), std::string::npos) << r.err;

  r = run({"doe", "analyze", kTable4, "--factors", "X1,X2,X3,X4,X5", "--response", "angle",
           "--model", "quadratic"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(kTable4), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("21 coefficients"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("only 12 runs"), std::string::npos) << r.err;

  const std::string bad = temp_path("bad.csv");
  {
    std::ofstream f(bad);
    f << "X2,angle\n1,30\n-1,abc\n0,31\n";
  }
  r = run({"doe", "analyze", bad, "--factors", "X2", "--response", "angle"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(bad + ": row 2 (line 3), column 'angle': 'abc' is not a number"),
            std::string::npos)
      << r.err;
  std::remove(bad.c_str());

  r = run({"doe", "analyze", "/nonexistent/t.csv", "--factors", "X2", "--response", "angle"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent/t.csv: cannot open"), std::string::npos) << r.err;
}

TEST(Cli, AnalyzeSaysNoVariationAndRefusesNonFiniteTargets) {
  // All responses equal: round-off must not come out as significant terms.
  const std::string flat = temp_path("flat.csv");
  {
    std::ofstream f(flat);
    f << "X2,X3,angle\n-1,-1,39.37\n1,-1,39.37\n-1,1,39.37\n1,1,39.37\n0,0,39.37\n";
  }
  Result r = run({"doe", "analyze", flat, "--factors", "X2,X3", "--response", "angle"});
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("no variation"), std::string::npos) << r.err << r.out;
  EXPECT_EQ(r.out.find("F"), std::string::npos) << r.out;
  std::remove(flat.c_str());

  // Responses too large to square.
  const std::string huge = temp_path("huge.csv");
  {
    std::ofstream f(huge);
    f << "X2,angle\n-1,1e301\n1,-1e301\n0,2e301\n";
  }
  r = run({"doe", "analyze", huge, "--factors", "X2", "--response", "angle"});
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("too large to square"), std::string::npos) << r.err;
  std::remove(huge.c_str());

  for (const char* bad : {"nan", "inf"}) {
    r = run({"doe", "analyze", kTable7, "--factors", "X2,X3,X5,X7", "--response", "angle",
             "--model", "quadratic", "--target", bad});
    EXPECT_NE(r.code, 0) << bad;
    EXPECT_NE(r.err.find("--target must be a finite number"), std::string::npos) << r.err;
  }
  r = run({"doe", "analyze", kTable7, "--factors", "X2,X3,X5,X7", "--response", "angle", "--model",
           "quadratic", "--target", "39.37", "--solutions", "0"});
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("--solutions must lie in 1..1000"), std::string::npos) << r.err;
}

TEST(Cli, AnalyzeReadsActualLevelsFromActualColumns) {
  // y = 10 + 2 A exactly, A coded -1..1 <-> A_actual 100..300.
  const std::string path = temp_path("actual.csv");
  {
    std::ofstream f(path);
    f << "run,A,A_actual,y\n1,-1,100,8\n2,0,200,10.1\n3,1,300,12\n4,0,200,9.9\n5,1,300,12\n";
  }
  const Result r = run(
      {"doe", "analyze", path, "--factors", "A", "--response", "y", "--target", "11", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_FALSE(j["solutions"].empty());
  EXPECT_NEAR(j["solutions"][0]["coded"]["A"].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(j["solutions"][0]["actual"]["A"].get<double>(), 250.0, 1e-4);
  EXPECT_EQ(j["pure_error"]["df"], 2);
  std::remove(path.c_str());
}

TEST(Cli, AnalyzeAsJsonOfColumnsNamedInLatin1) {
  // Found by fuzz/doe_table.cpp: a factor named in Latin-1 (0xB0, the degree sign) made the JSON
  // writer throw, and analyze end with an internal error. Such bytes are written as U+FFFD.
  const std::string path = temp_path("latin1.csv");
  {
    std::ofstream f(path);
    f << "T\xb0,X2,y\n-1,-1,2\n1,-1,5\n-1,1,4\n1,1,7\n0,0,4.4\n";
  }
  const Result r =
      run({"doe", "analyze", path, "--factors", "T\xb0,X2", "--response", "y", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["coefficients"].contains("T\xef\xbf\xbd")) << r.out;
  std::remove(path.c_str());
}

TEST(Cli, DesignWritesCsvWithActualColumns) {
  const std::string out = temp_path("ccd.csv");
  Result r = run({"doe", "design", "ccd", "--factors", "X2,X3,X5,X7", "--center", "6", "--levels",
                  "X2:0.3:0.5,X7@0.2:0.075", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = slurp(out);
  const auto t = clod::doe::parse_csv(csv, out);
  EXPECT_EQ(t.header,
            (std::vector<std::string>{"run", "X2", "X3", "X5", "X7", "X2_actual", "X7_actual"}));
  EXPECT_EQ(t.rows.size(), 30u);
  // First axial point of X2: coded -2 -> 0.2.
  EXPECT_EQ(t.rows[16][1], "-2");
  EXPECT_EQ(t.rows[16][5], "0.2");

  // Plackett-Burman with a seed: randomised, 12 runs of 11 columns.
  r = run({"doe", "design", "pb", "--factors", "11", "--runs", "12", "--seed", "5", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto pb = clod::doe::parse_csv(slurp(out), out);
  EXPECT_EQ(pb.rows.size(), 12u);
  EXPECT_EQ(pb.header.size(), 12u);

  r = run({"doe", "design", "bbd", "--factors", "3", "--alpha", "face", "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--alpha does not apply to bbd"), std::string::npos) << r.err;

  // std::stoi said "stoi" (exit 1) for a count beyond int.
  r = run({"doe", "design", "ccd", "--factors", "99999999999", "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("clod doe design: error: --factors 99999999999: at most 1000 factors"),
            std::string::npos)
      << r.err;

  r = run({"doe", "design", "factorial", "--factors", "7", "--fraction", "4", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("resolution 3"), std::string::npos) << r.out;
  std::remove(out.c_str());
}

}  // namespace
