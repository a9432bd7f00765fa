// CSV parsing (with its error messages), text tables and the JSON layout.
#include <string>

#include <gtest/gtest.h>

#include "doe/anova.hpp"
#include "doe/csv.hpp"
#include "doe/error.hpp"
#include "doe/json_report.hpp"
#include "doe/report.hpp"
#include "doe/screening.hpp"
#include "test_util.hpp"

namespace clod::doe {
namespace {

// Runs `f`, expects a clod::doe::Error whose message contains every needle.
template <class F>
void expect_error(F&& f, const std::vector<std::string>& needles) {
  try {
    f();
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    const std::string what = e.what();
    for (const auto& n : needles) {
      EXPECT_NE(what.find(n), std::string::npos) << "'" << n << "' not in: " << what;
    }
  }
}

TEST(Csv, ParsesQuotesBlanksCrlfAndBom) {
  const std::string text =
      "\xEF\xBB\xBFrun, \"X 1\" ,angle\r\n"
      "1, -1 ,\"28.5\"\r\n"
      "\r\n"
      "2,\xE2\x88\x92"
      "1,3e1\r\n"
      "3,+1,\"4\"\"\"\n";
  const CsvTable t = parse_csv(text, "t.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{"run", "X 1", "angle"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.lines, (std::vector<int>{2, 4, 5}));
  const Eigen::VectorXd x = numeric_column(t, "X 1", "factor");
  EXPECT_EQ(x[0], -1.0);
  EXPECT_EQ(x[1], -1.0);  // Unicode minus
  EXPECT_EQ(x[2], 1.0);
  EXPECT_EQ(t.rows[2][2], "4\"");
  EXPECT_EQ(split_list(" X2, X3 ,,X5 "), (std::vector<std::string>{"X2", "X3", "X5"}));
}

TEST(Csv, ErrorsNameFileRowColumnAndRemedy) {
  const std::string good = "run,X2,angle\n1,-1,30.5\n2,1,31\n";
  const CsvTable t = parse_csv(good, "runs.csv");
  expect_error([&] { numeric_column(t, "X9", "factor"); },
               {"runs.csv", "'X9'", "run, X2, angle", "check"});
  const CsvTable bad = parse_csv("run,X2,angle\n1,-1,30.5\n2,one,31\n", "bad.csv");
  expect_error([&] { numeric_column(bad, "X2", "factor"); },
               {"bad.csv", "row 2", "line 3", "'X2'", "'one'", "not a number", "coded level"});
  const CsvTable empty_cell = parse_csv("X2,angle\n1,\n", "e.csv");
  expect_error([&] { numeric_column(empty_cell, "angle", "response"); },
               {"e.csv", "row 1", "'angle'", "empty"});
  expect_error([&] { parse_csv("X2,angle\n1,2,3\n", "f.csv"); },
               {"f.csv", "line 2", "3 fields", "2 columns"});
  expect_error([&] { parse_csv("", "g.csv"); }, {"g.csv", "empty", "header"});
  expect_error([&] { parse_csv("X2,angle\n", "h.csv"); }, {"h.csv", "no data rows"});
  expect_error([&] { parse_csv("X2,X2\n1,2\n", "i.csv"); }, {"i.csv", "'X2' twice"});
  expect_error([&] { parse_csv("X2,angle\n\"1,2\n", "j.csv"); }, {"j.csv", "not closed"});
  expect_error([&] { parse_csv("X2,\n1,2\n", "k.csv"); }, {"k.csv", "no name"});
}

TEST(TextTable, CsvAndMarkdown) {
  TextTable t;
  t.header = {"Source", "Value"};
  t.rows = {{"a,b", "1"}, {"x|y", "2"}};
  EXPECT_EQ(to_csv(t), "Source,Value\n\"a,b\",1\nx|y,2\n");
  EXPECT_EQ(to_markdown(t), "| Source | Value |\n| --- | ---: |\n| a,b | 1 |\n| x\\|y | 2 |\n");
  EXPECT_EQ(format_p(0.00005), "< 0.0001");
  EXPECT_EQ(format_p(0.15694), "0.1569");
  EXPECT_EQ(format_fixed(-0.00001), "0.0000");
  EXPECT_EQ(format_data(-1.0), "-1");
  EXPECT_EQ(format_data(1.41421356237309), "1.41421356237");
}

TEST(Json, AnalysisLayout) {
  const auto table = test::load_table("table7_central_composite.csv");
  const std::vector<std::string> f{"X2", "X3", "X5", "X7"};
  const Analysis a =
      analyze(make_model(f, ModelOrder::quadratic), numeric_columns(table, f, "factor"),
              numeric_column(table, "angle", "response"));
  std::vector<TargetSolution> sols{TargetSolution{Eigen::VectorXd::Constant(4, 0.5), 40.0, 1.0}};
  const auto levels = levels_for(f, parse_levels("X2@0.4:0.1"));
  const auto j = analysis_json(a, levels, &sols);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"terms", "model", "residual", "lack_of_fit",
                                            "pure_error", "r2", "r2_adjusted", "r2_predicted",
                                            "coefficients", "solutions"}));
  ASSERT_EQ(j["terms"].size(), 14u);
  EXPECT_EQ(j["terms"][0]["term"], "X2");
  EXPECT_EQ(j["terms"][4]["term"], "X2*X3");
  EXPECT_EQ(j["terms"][13]["term"], "X7^2");
  for (const char* k : {"ss", "df", "ms", "f", "p"}) EXPECT_TRUE(j["terms"][0].contains(k)) << k;
  EXPECT_NEAR(j["terms"][0]["ss"].get<double>(), 20.6091, 1e-4);
  EXPECT_EQ(j["model"]["df"], 14);
  EXPECT_TRUE(j["model"].contains("p"));
  EXPECT_FALSE(j["residual"].contains("f"));
  EXPECT_EQ(j["residual"]["df"], 15);
  EXPECT_NEAR(j["lack_of_fit"]["p"].get<double>(), 0.1569, 5e-5);
  EXPECT_EQ(j["pure_error"]["df"], 5);
  EXPECT_FALSE(j["pure_error"].contains("f"));
  EXPECT_NEAR(j["r2"].get<double>(), 0.9373, 5e-5);
  EXPECT_TRUE(j["r2_predicted"].is_number());
  EXPECT_TRUE(j["coefficients"].contains("1"));
  EXPECT_NEAR(j["coefficients"]["X7"].get<double>(), 3.6475, 1e-4);
  EXPECT_EQ(j["coefficients"].size(), 15u);
  ASSERT_EQ(j["solutions"].size(), 1u);
  EXPECT_DOUBLE_EQ(j["solutions"][0]["coded"]["X2"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["solutions"][0]["actual"]["X2"].get<double>(), 0.45);
  EXPECT_DOUBLE_EQ(j["solutions"][0]["actual"]["X3"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["solutions"][0]["predicted"].get<double>(), 40.0);
  EXPECT_FALSE(analysis_json(a, levels).contains("solutions"));
}

TEST(Json, ScreeningWithoutReplicatesHasNullLackOfFit) {
  const auto table = test::load_table("table4_plackett_burman.csv");
  const std::vector<std::string> f{"X1", "X2", "X3", "X4", "X5", "X6", "X7"};
  const std::vector<std::string> d{"X8", "X9", "X10", "X11"};
  const Screening s = analyze_screening(f, d, numeric_columns(table, f, "factor"),
                                        numeric_columns(table, d, "dummy factor"),
                                        numeric_column(table, "angle", "response"));
  const auto j = analysis_json(s.analysis, identity_levels(f));
  EXPECT_TRUE(j["lack_of_fit"].is_null());
  EXPECT_TRUE(j["pure_error"].is_null());
  EXPECT_EQ(j["residual"]["df"], 4);
  EXPECT_NEAR(j["terms"][6]["f"].get<double>(), 816.51, 5e-3);
}

TEST(Reports, AnovaAndDesignTables) {
  const auto table = test::load_table("table7_central_composite.csv");
  const std::vector<std::string> f{"X2", "X3", "X5", "X7"};
  const Analysis a =
      analyze(make_model(f, ModelOrder::quadratic), numeric_columns(table, f, "factor"),
              numeric_column(table, "angle", "response"));
  const TextTable t = anova_table(a);
  ASSERT_EQ(t.rows.size(), 1u + 14u + 4u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"Model", "438.2817", "14", "31.3058", "16.0279",
                                                 "< 0.0001", "**"}));
  EXPECT_EQ(t.rows[16][0], "Lack of Fit");
  EXPECT_EQ(t.rows[16][5], "0.1569");
  EXPECT_EQ(t.rows.back()[0], "Cor Total");
  EXPECT_EQ(t.rows.back()[1], "467.5798");
  const TextTable c = coefficient_table(a);
  EXPECT_EQ(c.rows[0][0], "Intercept");
  EXPECT_EQ(c.rows[0][1], "42.1233");
}

}  // namespace
}  // namespace clod::doe
