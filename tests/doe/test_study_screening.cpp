// Reproduction of the reference study's Table 5: the Plackett-Burman
// screening ANOVA of Table 4 (Design-Expert 12), with the error estimated
// from the four dummy factors X8..X11.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "doe/screening.hpp"
#include "doe/text_table.hpp"
#include "test_util.hpp"

namespace clod::doe {
namespace {

using test::matches_printed;

struct Table5Row {
  const char* factor;
  const char* ms;
  const char* f;
  const char* p;  // "< 0.0001" or 4 decimals
  const char* significance;
};

// Table 5 as printed (df = 1 for every factor).
const Table5Row kTable5[] = {
    {"X1", "7.47", "6.66", "0.0613", ""},         {"X2", "49.41", "44.02", "0.0027", "**"},
    {"X3", "115.51", "102.91", "0.0005", "**"},   {"X4", "0.3234", "0.2881", "0.6199", ""},
    {"X5", "141.93", "126.45", "0.0004", "**"},   {"X6", "0.3367", "0.3000", "0.6130", ""},
    {"X7", "916.48", "816.51", "< 0.0001", "**"},
};

Screening study_screening() {
  const auto table = test::load_table("table4_plackett_burman.csv");
  const std::vector<std::string> factors{"X1", "X2", "X3", "X4", "X5", "X6", "X7"};
  const std::vector<std::string> dummies{"X8", "X9", "X10", "X11"};
  return analyze_screening(factors, dummies, numeric_columns(table, factors, "factor"),
                           numeric_columns(table, dummies, "dummy factor"),
                           numeric_column(table, "angle", "response"));
}

TEST(StudyTable5, EveryPrintedNumber) {
  const Screening s = study_screening();
  ASSERT_EQ(s.analysis.terms.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    const auto& row = s.analysis.terms[i];
    const auto& ref = kTable5[i];
    SCOPED_TRACE(ref.factor);
    EXPECT_EQ(row.source, ref.factor);
    EXPECT_EQ(row.df, 1);
    EXPECT_TRUE(matches_printed(row.ms, ref.ms));
    ASSERT_TRUE(row.f && row.p);
    EXPECT_TRUE(matches_printed(*row.f, ref.f));
    EXPECT_EQ(format_p(*row.p), ref.p);
    EXPECT_EQ(significance_stars(*row.p), ref.significance);
  }
}

TEST(StudyTable5, ErrorIsThePooledDummyFactors) {
  const Screening s = study_screening();
  // Residual of the main-effects model of X1..X7 = SS of X8..X11, 4 df.
  EXPECT_EQ(s.analysis.residual.df, 4);
  EXPECT_EQ(s.dummy_error.df, 4);
  EXPECT_NEAR(s.analysis.residual.ss, s.dummy_error.ss, 1e-9);
  EXPECT_NEAR(s.analysis.residual.ss, 4.4897, 5e-5);
  EXPECT_NEAR(s.analysis.residual.ms, 1.122425, 1e-6);
  // The individual dummy sums of squares, (sum x y)^2 / 12.
  const double dummy_ss[] = {0.114075, 0.63020833, 2.548408333, 1.197008333};
  for (int j = 0; j < 4; ++j) {
    EXPECT_TRUE(s.effects[7 + static_cast<std::size_t>(j)].dummy);
    EXPECT_NEAR(s.effects[7 + static_cast<std::size_t>(j)].ss, dummy_ss[j], 1e-7);
  }
  // Effects: X7 (JKR surface energy) dominates: effect = 2 * 8.739167.
  EXPECT_NEAR(s.effects[6].effect, 17.478333, 1e-6);
  // No replicated runs: no pure error, no lack-of-fit test.
  EXPECT_FALSE(s.analysis.pure_error.has_value());
  // Model: 7 df, F = MS_model / MS_error.
  EXPECT_EQ(s.analysis.model.df, 7);
  EXPECT_NEAR(s.analysis.model.ss + s.analysis.residual.ss, 1235.9502917, 1e-6);
}

}  // namespace
}  // namespace clod::doe
