// Reproduction of the reference study's Table 8 (ANOVA of the quadratic
// model fitted to Table 7, a rotatable central composite design with six
// centre points) and of Eq. 9 (the reduced model).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "doe/anova.hpp"
#include "doe/equation.hpp"
#include "doe/reduction.hpp"
#include "doe/text_table.hpp"
#include "test_util.hpp"

namespace clod::doe {
namespace {

using test::matches_printed;

const std::vector<std::string> kFactors{"X2", "X3", "X5", "X7"};

struct Data {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
};

Data study_data() {
  const auto table = test::load_table("table7_central_composite.csv");
  return Data{numeric_columns(table, kFactors, "factor"),
              numeric_column(table, "angle", "response")};
}

struct Table8Row {
  const char* source;
  const char* ss;
  int df;
  const char* ms;
  const char* f;
  const char* p;
  const char* significance;
};

// Table 8 as printed. The study prints the SS of X3 as 16.8002 but its mean
// square (df 1, so the same number) as 16.8003; the data give 16.800267, so
// the SS entry is checked against the mean square's rounding (see kX3Ss).
const Table8Row kTerms[] = {
    {"X2", "20.6091", 1, "20.6091", "10.5514", "0.0054", "**"},
    {"X3", "16.8003", 1, "16.8003", "8.6014", "0.0103", "*"},
    {"X5", "52.9848", 1, "52.9848", "27.1271", "0.0001", "**"},
    {"X7", "319.3022", 1, "319.3022", "163.4758", "< 0.0001", "**"},
    {"X2*X3", "0.2862", 1, "0.2862", "0.1465", "0.7072", ""},
    {"X2*X5", "0.0420", 1, "0.0420", "0.0215", "0.8853", ""},
    {"X2*X7", "0.2256", 1, "0.2256", "0.1155", "0.7387", ""},
    {"X3*X5", "4.4944", 1, "4.4944", "2.3010", "0.1501", ""},
    {"X3*X7", "3.61", 1, "3.61", "1.8482", "0.1941", ""},
    {"X5*X7", "0.5776", 1, "0.5776", "0.2957", "0.5946", ""},
    {"X2^2", "0.7524", 1, "0.7524", "0.3852", "0.5441", ""},
    {"X3^2", "0.9579", 1, "0.9579", "0.4904", "0.4945", ""},
    {"X5^2", "18.1350", 1, "18.1350", "9.2847", "0.0082", "**"},
    {"X7^2", "0.0967", 1, "0.0967", "0.0495", "0.8269", ""},
};
constexpr const char* kX3SsAsPrinted = "16.8002";

TEST(StudyTable8, TermRows) {
  const Data d = study_data();
  const Analysis a = analyze(make_model(kFactors, ModelOrder::quadratic), d.x, d.y);
  ASSERT_EQ(a.terms.size(), 14u);
  for (std::size_t i = 0; i < 14; ++i) {
    const auto& row = a.terms[i];
    const auto& ref = kTerms[i];
    SCOPED_TRACE(ref.source);
    EXPECT_EQ(row.source, ref.source);
    EXPECT_TRUE(matches_printed(row.ss, ref.ss));
    EXPECT_EQ(row.df, ref.df);
    EXPECT_TRUE(matches_printed(row.ms, ref.ms));
    ASSERT_TRUE(row.f && row.p);
    EXPECT_TRUE(matches_printed(*row.f, ref.f));
    EXPECT_EQ(format_p(*row.p), ref.p);
    EXPECT_EQ(significance_stars(*row.p), ref.significance);
  }
  // The one printed number that is not the rounding of the data: X3's SS,
  // 16.800267 printed as 16.8002 (truncated) - within one unit of the 4th decimal.
  EXPECT_NEAR(a.terms[1].ss, std::stod(kX3SsAsPrinted), 1e-4);
  EXPECT_FALSE(matches_printed(a.terms[1].ss, kX3SsAsPrinted));
}

TEST(StudyTable8, ModelResidualLackOfFitTotal) {
  const Data d = study_data();
  const Analysis a = analyze(make_model(kFactors, ModelOrder::quadratic), d.x, d.y);
  EXPECT_TRUE(matches_printed(a.model.ss, "438.2817"));
  EXPECT_EQ(a.model.df, 14);
  EXPECT_TRUE(matches_printed(a.model.ms, "31.3058"));
  EXPECT_TRUE(matches_printed(*a.model.f, "16.0279"));
  EXPECT_EQ(format_p(*a.model.p), "< 0.0001");
  EXPECT_EQ(significance_stars(*a.model.p), "**");

  EXPECT_TRUE(matches_printed(a.residual.ss, "29.2981"));
  EXPECT_EQ(a.residual.df, 15);
  EXPECT_TRUE(matches_printed(a.residual.ms, "1.9532"));

  ASSERT_TRUE(a.lack_of_fit && a.pure_error);
  EXPECT_TRUE(matches_printed(a.lack_of_fit->ss, "24.4910"));
  EXPECT_EQ(a.lack_of_fit->df, 10);
  EXPECT_TRUE(matches_printed(a.lack_of_fit->ms, "2.4491"));
  EXPECT_TRUE(matches_printed(*a.lack_of_fit->f, "2.5474"));
  EXPECT_EQ(format_p(*a.lack_of_fit->p), "0.1569");

  EXPECT_TRUE(matches_printed(a.pure_error->ss, "4.8071"));
  EXPECT_EQ(a.pure_error->df, 5);
  EXPECT_TRUE(matches_printed(a.pure_error->ms, "0.9614"));

  EXPECT_TRUE(matches_printed(a.total.ss, "467.5798167"));
  EXPECT_EQ(a.total.df, 29);
  EXPECT_TRUE(matches_printed(a.r2, "0.9373"));
}

TEST(StudyTable8, PartialNotSequentialSumsOfSquares) {
  // Design-Expert reports Type III (partial) SS; sequential SS differ for
  // the squared terms, which are correlated in a CCD.
  const Data d = study_data();
  AnovaOptions seq;
  seq.ss = SumOfSquares::sequential;
  const Analysis s = analyze(make_model(kFactors, ModelOrder::quadratic), d.x, d.y, seq);
  EXPECT_FALSE(matches_printed(s.terms[10].ss, "0.7524"));  // X2^2
  // Linear and interaction columns are orthogonal: identical either way.
  for (std::size_t t = 0; t < 10; ++t) EXPECT_TRUE(matches_printed(s.terms[t].ss, kTerms[t].ss));
}

TEST(StudyEq9, BackwardEliminationGivesTheReducedModel) {
  const Data d = study_data();
  const auto full = make_model(kFactors, ModelOrder::quadratic);
  for (bool hierarchy : {true, false}) {
    SCOPED_TRACE(hierarchy ? "hierarchical" : "not hierarchical");
    ReductionOptions opt;
    opt.alpha = 0.05;
    opt.hierarchy = hierarchy;
    const Reduction r = reduce_backward(full, d.x, d.y, {}, opt);
    EXPECT_EQ(term_names(r.analysis.fit.spec),
              (std::vector<std::string>{"X2", "X3", "X5", "X7", "X5^2"}));
    std::vector<std::string> removed;
    for (const auto& t : r.removed) removed.push_back(t.term);
    EXPECT_EQ(removed, (std::vector<std::string>{"X2*X5", "X7^2", "X2*X7", "X2*X3", "X5*X7", "X2^2",
                                                 "X3^2", "X3*X7", "X3*X5"}));
    const auto& b = r.analysis.fit.ls.coefficients;
    // Eq. 9: Y = 41.86 - 0.93 X2 + 0.84 X3 + 1.49 X5 + 3.65 X7 - 0.78 X5^2
    EXPECT_EQ(format_fixed(b[0], 2), "41.86");
    EXPECT_EQ(format_fixed(b[1], 2), "-0.93");
    EXPECT_EQ(format_fixed(b[2], 2), "0.84");
    EXPECT_EQ(format_fixed(b[3], 2), "1.49");
    EXPECT_EQ(format_fixed(b[4], 2), "3.65");
    EXPECT_EQ(format_fixed(b[5], 2), "-0.78");
    EXPECT_EQ(format_equation(coded_polynomial(r.analysis.fit.spec, b), "Y", 2),
              "Y = 41.86 - 0.93*X2 + 0.84*X3 + 1.49*X5 + 3.65*X7 - 0.78*X5^2");
    for (std::size_t t = 0; t < r.analysis.terms.size(); ++t) {
      EXPECT_LE(*r.analysis.terms[t].p, 0.05);
    }
  }
}

TEST(StudyEq9, ActualUnitsWithTable6Coding) {
  // Table 6: X2 and X5: 0.4 +- 0.1 per coded unit; X3, X7: 0.2 +- 0.075.
  const Data d = study_data();
  const Reduction r = reduce_backward(make_model(kFactors, ModelOrder::quadratic), d.x, d.y);
  const std::vector<FactorLevels> levels{FactorLevels::from_centre_step("X2", 0.4, 0.1),
                                         FactorLevels::from_centre_step("X3", 0.2, 0.075),
                                         FactorLevels::from_centre_step("X5", 0.4, 0.1),
                                         FactorLevels::from_centre_step("X7", 0.2, 0.075)};
  const auto& spec = r.analysis.fit.spec;
  const auto& b = r.analysis.fit.ls.coefficients;
  const Polynomial actual = actual_polynomial(spec, b, levels);
  Eigen::VectorXd coded(4);
  coded << 0.9, 0.8, 0.6, -0.8;  // the study's optimum 0.49, 0.26, 0.46, 0.14
  const Eigen::VectorXd act = to_actual(levels, coded);
  EXPECT_NEAR(act[0], 0.49, 1e-12);
  EXPECT_NEAR(act[1], 0.26, 1e-12);
  EXPECT_NEAR(act[2], 0.46, 1e-12);
  EXPECT_NEAR(act[3], 0.14, 1e-12);
  EXPECT_NEAR(evaluate(actual, act), evaluate(coded_polynomial(spec, b), coded), 1e-10);
  // The study's optimum predicts close to its 39.37 target.
  EXPECT_NEAR(evaluate(actual, act), 39.37, 0.05);
}

}  // namespace
}  // namespace clod::doe
