// Regression and ANOVA on data with known answers.
#include <cmath>

#include <gtest/gtest.h>

#include "doe/anova.hpp"
#include "doe/central_composite.hpp"
#include "doe/distributions.hpp"
#include "doe/equation.hpp"
#include "doe/error.hpp"
#include "doe/factorial.hpp"
#include "doe/reduction.hpp"
#include "doe/regression.hpp"

namespace clod::doe {
namespace {

// 3^2 grid in coded units.
Eigen::MatrixXd grid3x3() {
  Eigen::MatrixXd x(9, 2);
  int r = 0;
  for (int a = -1; a <= 1; ++a) {
    for (int b = -1; b <= 1; ++b, ++r) {
      x(r, 0) = a;
      x(r, 1) = b;
    }
  }
  return x;
}

TEST(TermNames, OrderAndNaming) {
  const auto spec = make_model({"X2", "X3", "X5"}, ModelOrder::quadratic);
  EXPECT_EQ(term_names(spec), (std::vector<std::string>{"X2", "X3", "X5", "X2*X3", "X2*X5", "X3*X5",
                                                        "X2^2", "X3^2", "X5^2"}));
  EXPECT_EQ(make_model({"A", "B"}, ModelOrder::interaction).terms.size(), 3u);
  EXPECT_EQ(make_model({"A", "B"}, ModelOrder::linear).terms.size(), 2u);
  const Term t = parse_term("X3*X5", spec.factors);
  EXPECT_EQ(t.powers, (std::vector<int>{0, 1, 1}));
  EXPECT_EQ(term_name(parse_term("X2^2*X5", spec.factors), spec.factors), "X2^2*X5");
  EXPECT_THROW(parse_term("X4", spec.factors), Error);
  EXPECT_TRUE(contains(parse_term("X2^2", spec.factors), parse_term("X2", spec.factors)));
  EXPECT_TRUE(contains(parse_term("X2*X3", spec.factors), parse_term("X3", spec.factors)));
  EXPECT_FALSE(contains(parse_term("X2*X3", spec.factors), parse_term("X5", spec.factors)));
  EXPECT_THROW(parse_model_order("cubic"), Error);
}

TEST(Regression, ExactQuadraticPolynomialIsRecovered) {
  // y = 3 + 2 A - B + 0.5 A B + 1.5 A^2 - 0.25 B^2 exactly.
  const Eigen::MatrixXd x = grid3x3();
  Eigen::VectorXd y(9);
  for (int i = 0; i < 9; ++i) {
    const double a = x(i, 0);
    const double b = x(i, 1);
    y[i] = 3 + 2 * a - b + 0.5 * a * b + 1.5 * a * a - 0.25 * b * b;
  }
  const auto fit = fit_model(make_model({"A", "B"}, ModelOrder::quadratic), x, y);
  const double expected[] = {3, 2, -1, 0.5, 1.5, -0.25};
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(fit.ls.coefficients[j], expected[j], 1e-12);
  EXPECT_NEAR(fit.ls.sse, 0.0, 1e-20);
  Eigen::RowVectorXd p(2);
  p << 0.3, -0.7;
  EXPECT_NEAR(predict(fit.spec, fit.ls.coefficients, p),
              3 + 0.6 + 0.7 + 0.5 * 0.3 * -0.7 + 1.5 * 0.09 - 0.25 * 0.49, 1e-12);
}

TEST(Anova, SimpleLinearRegressionKnownAnswer) {
  // x = 1..5, y = 2, 4, 5, 4, 5: b0 = 2.2, b1 = 0.6, SST = 6, SSR = 3.6,
  // SSE = 2.4, F = 3.6 / 0.8 = 4.5 on (1, 3) df.
  Eigen::MatrixXd x(5, 1);
  x << 1, 2, 3, 4, 5;
  Eigen::VectorXd y(5);
  y << 2, 4, 5, 4, 5;
  const Analysis a = analyze(make_model({"x"}, ModelOrder::linear), x, y);
  EXPECT_NEAR(a.fit.ls.coefficients[0], 2.2, 1e-12);
  EXPECT_NEAR(a.fit.ls.coefficients[1], 0.6, 1e-12);
  EXPECT_NEAR(a.total.ss, 6.0, 1e-12);
  EXPECT_NEAR(a.model.ss, 3.6, 1e-12);
  EXPECT_NEAR(a.residual.ss, 2.4, 1e-12);
  EXPECT_EQ(a.residual.df, 3);
  EXPECT_NEAR(*a.model.f, 4.5, 1e-12);
  EXPECT_NEAR(*a.model.p, f_upper_tail(4.5, 1, 3), 1e-15);
  EXPECT_NEAR(*a.model.p, 0.12402706, 1e-7);
  EXPECT_NEAR(a.r2, 0.6, 1e-12);
  EXPECT_NEAR(a.r2_adjusted, 1 - (2.4 / 3) / (6.0 / 4), 1e-12);
  // se(b1) = sqrt(MSE / Sxx) = sqrt(0.8 / 10)
  EXPECT_NEAR(a.std_errors[1], std::sqrt(0.08), 1e-12);
  EXPECT_FALSE(a.pure_error.has_value());
  EXPECT_FALSE(a.lack_of_fit.has_value());
}

TEST(Anova, PressMatchesLeaveOneOut) {
  const Design d = central_composite(2, Alpha::rotatable(), 3);
  Eigen::VectorXd y(d.runs());
  for (int i = 0; i < d.runs(); ++i) {
    y[i] = 10 + d.coded(i, 0) - 2 * d.coded(i, 1) * d.coded(i, 1) + std::sin(3.0 * i);
  }
  const auto spec = make_model(d.factors, ModelOrder::quadratic);
  const Analysis a = analyze(spec, d.coded, y);
  double press = 0.0;
  for (int i = 0; i < d.runs(); ++i) {
    Eigen::MatrixXd xi(d.runs() - 1, 2);
    Eigen::VectorXd yi(d.runs() - 1);
    for (int r = 0, k = 0; r < d.runs(); ++r) {
      if (r == i) continue;
      xi.row(k) = d.coded.row(r);
      yi[k++] = y[r];
    }
    const auto f = fit_model(spec, xi, yi);
    const double e = y[i] - predict(spec, f.ls.coefficients, d.coded.row(i));
    press += e * e;
  }
  ASSERT_TRUE(a.press.has_value());
  EXPECT_NEAR(*a.press, press, 1e-9);
  EXPECT_NEAR(*a.r2_predicted, 1 - press / a.total.ss, 1e-12);
}

TEST(Anova, SequentialSumsAddUpAndEqualPartialWhenOrthogonal) {
  const Design d = full_factorial(3);
  Eigen::VectorXd y(8);
  y << 5, 7, 4, 9, 6, 8, 5, 12;
  const auto spec = make_model(d.factors, ModelOrder::interaction);
  AnovaOptions seq;
  seq.ss = SumOfSquares::sequential;
  const Analysis s = analyze(spec, d.coded, y, seq);
  const Analysis p = analyze(spec, d.coded, y);
  double sum = 0.0;
  for (std::size_t t = 0; t < spec.terms.size(); ++t) {
    sum += s.terms[t].ss;
    EXPECT_NEAR(s.terms[t].ss, p.terms[t].ss, 1e-10);
    // Orthogonal +-1 columns: SS = (sum x y)^2 / N
    const Eigen::VectorXd col = model_matrix(spec, d.coded).col(static_cast<Eigen::Index>(t) + 1);
    EXPECT_NEAR(p.terms[t].ss, std::pow(col.dot(y), 2) / 8.0, 1e-10);
  }
  EXPECT_NEAR(sum, s.model.ss, 1e-10);
}

TEST(Anova, SequentialDiffersFromPartialForCorrelatedTerms) {
  const Design d = central_composite(2, Alpha::rotatable(), 3);
  Eigen::VectorXd y(d.runs());
  for (int i = 0; i < d.runs(); ++i) y[i] = 1 + d.coded(i, 0) * d.coded(i, 0) + 0.1 * (i % 3);
  const auto spec = make_model(d.factors, ModelOrder::quadratic);
  AnovaOptions seq;
  seq.ss = SumOfSquares::sequential;
  const Analysis s = analyze(spec, d.coded, y, seq);
  const Analysis p = analyze(spec, d.coded, y);
  // The squared terms are correlated with each other (and the intercept).
  EXPECT_GT(std::fabs(s.terms[3].ss - p.terms[3].ss), 1e-3);
  double sum = 0.0;
  for (const auto& r : s.terms) sum += r.ss;
  EXPECT_NEAR(sum, s.model.ss, 1e-10);
}

TEST(Anova, PureErrorAndLackOfFit) {
  // Straight-line model on curved data with replicates at each x.
  Eigen::MatrixXd x(9, 1);
  x << -1, -1, -1, 0, 0, 0, 1, 1, 1;
  Eigen::VectorXd y(9);
  y << 1.0, 1.2, 0.8, 2.9, 3.0, 3.1, 1.1, 0.9, 1.0;
  const Analysis a = analyze(make_model({"x"}, ModelOrder::linear), x, y);
  ASSERT_TRUE(a.pure_error && a.lack_of_fit);
  // Group means 1, 3, 1: SS_pe = 0.08 + 0.02 + 0.02.
  EXPECT_NEAR(a.pure_error->ss, 0.12, 1e-12);
  EXPECT_EQ(a.pure_error->df, 6);
  EXPECT_EQ(a.lack_of_fit->df, 1);
  EXPECT_NEAR(a.lack_of_fit->ss + a.pure_error->ss, a.residual.ss, 1e-12);
  EXPECT_NEAR(*a.lack_of_fit->f, a.lack_of_fit->ms / (0.12 / 6), 1e-9);
  EXPECT_LT(*a.lack_of_fit->p, 1e-4);
  const PureError pe = pure_error(x, y);
  EXPECT_EQ(pe.groups, 3);
}

TEST(Anova, TooFewRunsAndAliasedTermsAreReported) {
  const Design d = full_factorial(2);
  Eigen::VectorXd y(4);
  y << 1, 2, 3, 5;
  try {
    analyze(make_model(d.factors, ModelOrder::quadratic), d.coded, y);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("only 4 runs"), std::string::npos) << e.what();
  }
  // Eight runs of a 2^2 replicated twice: squares are aliased with the intercept.
  Eigen::MatrixXd x(8, 2);
  x << d.coded, d.coded;
  Eigen::VectorXd y8(8);
  y8 << 1, 2, 3, 5, 1.1, 2.1, 2.9, 5.2;
  try {
    analyze(make_model(d.factors, ModelOrder::quadratic), x, y8);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("^2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("aliased"), std::string::npos) << e.what();
  }
}

TEST(Reduction, HierarchyKeepsParentsOfSignificantTerms) {
  // Strong curvature in A, no linear A effect, nothing in B.
  const Design d = central_composite(2, Alpha::rotatable(), 5);
  Eigen::VectorXd y(d.runs());
  for (int i = 0; i < d.runs(); ++i) {
    y[i] = 5 + 3 * d.coded(i, 0) * d.coded(i, 0) + 0.05 * std::sin(7.0 * i);
  }
  const auto spec = make_model({"A", "B"}, ModelOrder::quadratic);
  ReductionOptions keep;
  keep.hierarchy = true;
  const auto with = reduce_backward(spec, d.coded, y, {}, keep);
  EXPECT_EQ(term_names(with.analysis.fit.spec), (std::vector<std::string>{"A", "A^2"}));
  ReductionOptions drop;
  drop.hierarchy = false;
  const auto without = reduce_backward(spec, d.coded, y, {}, drop);
  EXPECT_EQ(term_names(without.analysis.fit.spec), (std::vector<std::string>{"A^2"}));
  for (const auto& r : without.removed) EXPECT_GT(r.p, 0.05);
}

TEST(Equation, ActualUnitsAgreeWithCodedUnits) {
  const auto spec = make_model({"P", "Q"}, ModelOrder::quadratic);
  Eigen::VectorXd b(6);
  b << 10, -1, 2, 0.5, -0.7, 0.3;
  const std::vector<FactorLevels> levels{FactorLevels::from_low_high("P", 0.3, 0.5),
                                         FactorLevels::from_centre_step("Q", 0.2, 0.075)};
  const Polynomial coded = coded_polynomial(spec, b);
  const Polynomial actual = actual_polynomial(spec, b, levels);
  for (double u : {-2.0, -0.3, 0.0, 1.0, 1.7}) {
    for (double v : {-1.5, 0.0, 0.4, 2.0}) {
      Eigen::VectorXd c(2);
      c << u, v;
      EXPECT_NEAR(evaluate(actual, to_actual(levels, c)), evaluate(coded, c), 1e-10);
    }
  }
  EXPECT_EQ(format_equation(coded, "y", 2),
            "y = 10.00 - 1.00*P + 2.00*Q + 0.50*P*Q - 0.70*P^2 + 0.30*Q^2");
  // P^2 / 0.1^2 = -70 P^2 in actual units.
  EXPECT_NEAR(actual.monomials.back().coefficient, 0.3 / (0.075 * 0.075), 1e-9);
}

}  // namespace
}  // namespace clod::doe
