// Nelder-Mead and the search for factor settings that reach a target.
#include <cmath>

#include <gtest/gtest.h>

#include "doe/nelder_mead.hpp"
#include "doe/optimize.hpp"
#include "doe/reduction.hpp"
#include "test_util.hpp"

namespace clod::doe {
namespace {

TEST(NelderMead, MinimisesRosenbrock) {
  auto rosen = [](const Eigen::VectorXd& x) {
    return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
  };
  Eigen::VectorXd start(2);
  start << -1.2, 1.0;
  NelderMeadOptions opt;
  opt.max_evaluations = 20000;
  const auto r = nelder_mead(rosen, start, Eigen::VectorXd::Constant(2, 0.1), opt);
  EXPECT_NEAR(r.x[0], 1.0, 1e-6);
  EXPECT_NEAR(r.x[1], 1.0, 1e-6);
  EXPECT_LT(r.value, 1e-12);
}

Reduction study_reduced_model() {
  const auto table = test::load_table("table7_central_composite.csv");
  const std::vector<std::string> f{"X2", "X3", "X5", "X7"};
  return reduce_backward(make_model(f, ModelOrder::quadratic), numeric_columns(table, f, "factor"),
                         numeric_column(table, "angle", "response"));
}

TEST(TargetSearch, StudyTargetOnReducedModel) {
  const Reduction r = study_reduced_model();
  const auto& spec = r.analysis.fit.spec;
  const Eigen::VectorXd b = r.analysis.fit.ls.coefficients;
  auto model = [&](const Eigen::VectorXd& x) { return predict(spec, b, x.transpose()); };
  TargetOptions opt;
  opt.target = 39.37;
  opt.tolerance = 0.01;
  opt.lower = Eigen::VectorXd::Constant(4, -2.0);
  opt.upper = Eigen::VectorXd::Constant(4, 2.0);
  opt.seed = 7;
  const TargetSearch s = solve_for_target(model, opt);
  ASSERT_FALSE(s.solutions.empty());
  EXPECT_GE(s.solutions.size(), 3u);
  EXPECT_NEAR(s.solutions.front().predicted, 39.37, 0.05);
  for (std::size_t i = 0; i < s.solutions.size(); ++i) {
    const auto& sol = s.solutions[i];
    EXPECT_NEAR(model(sol.coded), 39.37, 0.01);
    EXPECT_NEAR(sol.predicted, model(sol.coded), 1e-12);
    EXPECT_LE(sol.coded.maxCoeff(), 2.0);
    EXPECT_GE(sol.coded.minCoeff(), -2.0);
    EXPECT_NEAR(sol.distance, sol.coded.norm(), 1e-12);
    if (i > 0) {
      EXPECT_LE(s.solutions[i - 1].distance, sol.distance);
    }
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE((s.solutions[j].coded - sol.coded).norm(), opt.min_separation);
    }
  }
  // The nearest solution to the centre is (close to) the minimum-norm point
  // on the target surface: mostly a decrease of X7, the strongest factor.
  const auto& best = s.solutions.front().coded;
  EXPECT_LT(best[3], 0.0);
  EXPECT_LT(s.solutions.front().distance, 1.0);
  // Deterministic for a given seed.
  const TargetSearch again = solve_for_target(model, opt);
  ASSERT_EQ(again.solutions.size(), s.solutions.size());
  for (std::size_t i = 0; i < s.solutions.size(); ++i) {
    EXPECT_EQ(again.solutions[i].coded, s.solutions[i].coded);
  }
}

TEST(TargetSearch, UnreachableTargetReportsClosest) {
  auto model = [](const Eigen::VectorXd& x) { return 1.0 + x[0] + x[1]; };
  TargetOptions opt;
  opt.target = 10.0;
  opt.lower = Eigen::VectorXd::Constant(2, -1.0);
  opt.upper = Eigen::VectorXd::Constant(2, 1.0);
  const TargetSearch s = solve_for_target(model, opt);
  EXPECT_TRUE(s.solutions.empty());
  EXPECT_NEAR(s.closest.predicted, 3.0, 1e-9);
  EXPECT_NEAR(s.closest.coded[0], 1.0, 1e-9);
}

TEST(TargetSearch, LinearModelMinimumNormSolution) {
  // f = x0 + 2 x1, target 1: the closest point to the origin is (0.2, 0.4).
  auto model = [](const Eigen::VectorXd& x) { return x[0] + 2 * x[1]; };
  TargetOptions opt;
  opt.target = 1.0;
  opt.tolerance = 1e-6;
  opt.lower = Eigen::VectorXd::Constant(2, -2.0);
  opt.upper = Eigen::VectorXd::Constant(2, 2.0);
  const TargetSearch s = solve_for_target(model, opt);
  ASSERT_FALSE(s.solutions.empty());
  EXPECT_NEAR(s.solutions.front().coded[0], 0.2, 1e-3);
  EXPECT_NEAR(s.solutions.front().coded[1], 0.4, 1e-3);
}

}  // namespace
}  // namespace clod::doe
