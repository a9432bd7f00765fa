// Design generators: Plackett-Burman, factorials, central composite,
// Box-Behnken, randomisation, coded/actual levels.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "doe/box_behnken.hpp"
#include "doe/central_composite.hpp"
#include "doe/error.hpp"
#include "doe/factorial.hpp"
#include "doe/plackett_burman.hpp"
#include "doe/regression.hpp"
#include "test_util.hpp"

namespace clod::doe {
namespace {

// Every column has as many +1 as -1 and all columns are orthogonal.
void expect_balanced_orthogonal(const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd g = x.transpose() * x;
  const double n = static_cast<double>(x.rows());
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    EXPECT_DOUBLE_EQ(x.col(j).sum(), 0.0) << "column " << j << " unbalanced";
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      EXPECT_DOUBLE_EQ(g(j, k), j == k ? n : 0.0) << "columns " << j << ", " << k;
    }
  }
}

std::multiset<std::vector<double>> row_set(const Eigen::MatrixXd& m) {
  std::multiset<std::vector<double>> s;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::vector<double> r(static_cast<std::size_t>(m.cols()));
    for (Eigen::Index j = 0; j < m.cols(); ++j) r[static_cast<std::size_t>(j)] = m(i, j);
    s.insert(r);
  }
  return s;
}

TEST(PlackettBurman, StandardSizesAreBalancedAndOrthogonal) {
  for (int n : plackett_burman_sizes()) {
    const Design d = plackett_burman(n - 1, n);
    ASSERT_EQ(d.runs(), n);
    ASSERT_EQ(d.factor_count(), n - 1);
    expect_balanced_orthogonal(d.coded);
    // Row 1 is the generator, the last row all -1.
    const auto g = plackett_burman_generator(n);
    for (int j = 0; j < n - 1; ++j) EXPECT_EQ(d.coded(0, j), g[static_cast<std::size_t>(j)]);
    EXPECT_EQ(d.coded.row(n - 1).sum(), -(n - 1));
  }
}

TEST(PlackettBurman, TwelveRunsEqualStudyTable4) {
  // The study's Table 4 (Design-Expert 12): first row + + - + + + - - - + -,
  // each next row shifted cyclically right. Same run order as ours.
  const auto table = test::load_table("table4_plackett_burman.csv");
  const std::vector<std::string> names{"X1", "X2", "X3", "X4",  "X5", "X6",
                                       "X7", "X8", "X9", "X10", "X11"};
  const Eigen::MatrixXd study = numeric_columns(table, names, "factor");
  const Design d = plackett_burman(11, 12, names);
  EXPECT_EQ(d.factors, names);
  EXPECT_TRUE(d.coded.isApprox(study)) << d.coded;
}

TEST(PlackettBurman, AutomaticSizeAndErrors) {
  EXPECT_EQ(plackett_burman(7).runs(), 8);
  EXPECT_EQ(plackett_burman(8).runs(), 12);
  EXPECT_EQ(plackett_burman(11).runs(), 12);
  EXPECT_EQ(plackett_burman(19).runs(), 20);
  EXPECT_EQ(plackett_burman(23).runs(), 24);
  EXPECT_EQ(plackett_burman(5, 16).runs(), 16);
  EXPECT_THROW(plackett_burman(12, 12), Error);
  EXPECT_THROW(plackett_burman(3, 10), Error);
  EXPECT_THROW(plackett_burman(24), Error);
  EXPECT_THROW(plackett_burman(3, 12, {"A", "A", "B"}), Error);
}

TEST(Factorial, FullFactorialStandardOrder) {
  const Design d = full_factorial(3);
  ASSERT_EQ(d.runs(), 8);
  // Yates order: A alternates fastest.
  const double expected[8][3] = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
                                 {-1, -1, 1},  {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}};
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_EQ(d.coded(i, j), expected[i][j]);
  }
  expect_balanced_orthogonal(d.coded);
  EXPECT_EQ(d.factors, (std::vector<std::string>{"X1", "X2", "X3"}));
}

TEST(Factorial, StandardFractionsHaveTabulatedResolution) {
  // (k, p) -> resolution of the standard (maximum-resolution) fraction.
  const std::map<std::pair<int, int>, int> expected{
      {{3, 1}, 3},  {{4, 1}, 4},  {{5, 1}, 5},  {{5, 2}, 3},  {{6, 1}, 6},
      {{6, 2}, 4},  {{6, 3}, 3},  {{7, 1}, 7},  {{7, 2}, 4},  {{7, 3}, 4},
      {{7, 4}, 3},  {{8, 2}, 5},  {{8, 3}, 4},  {{8, 4}, 4},  {{9, 2}, 6},
      {{9, 3}, 4},  {{9, 4}, 4},  {{9, 5}, 3},  {{10, 3}, 5}, {{10, 4}, 4},
      {{10, 5}, 4}, {{10, 6}, 3}, {{11, 5}, 4}, {{11, 6}, 4}, {{11, 7}, 3}};
  for (const auto& [kp, res] : expected) {
    const auto [k, p] = kp;
    const auto gens = standard_generators(k, p);
    EXPECT_EQ(static_cast<int>(gens.size()), p);
    EXPECT_EQ(resolution(k, gens), res) << "2^(" << k << "-" << p << ")";
    EXPECT_EQ(static_cast<int>(defining_relation(k, gens).size()), (1 << p) - 1);
    const Design d = fractional_factorial(k, p);
    EXPECT_EQ(d.runs(), 1 << (k - p));
    expect_balanced_orthogonal(d.coded);
  }
}

TEST(Factorial, DefiningRelationOfHalfAndQuarterFractions) {
  EXPECT_EQ(defining_relation(5, {"E=ABCD"}), (std::vector<std::string>{"ABCDE"}));
  EXPECT_EQ(defining_relation(6, {"E=ABC", "F=BCD"}),
            (std::vector<std::string>{"ABCE", "ADEF", "BCDF"}));
  EXPECT_EQ(resolution(4, {}), 5);
  // A custom resolution III generator.
  EXPECT_EQ(resolution(4, {"D=AB"}), 3);
  const Design d = fractional_factorial_with(4, {"D=AB"});
  for (int i = 0; i < d.runs(); ++i) EXPECT_EQ(d.coded(i, 3), d.coded(i, 0) * d.coded(i, 1));
}

TEST(Factorial, GeneratorErrors) {
  EXPECT_THROW(fractional_factorial_with(4, {"D=AD"}), Error);
  EXPECT_THROW(fractional_factorial_with(4, {"D=AZ"}), Error);
  EXPECT_THROW(fractional_factorial_with(4, {"B=AC"}), Error);
  EXPECT_THROW(fractional_factorial_with(4, {"DAB"}), Error);
  EXPECT_THROW(fractional_factorial(10, 2), Error);  // not tabulated
  EXPECT_THROW(fractional_factorial(3, 2), Error);   // too few base factors
}

TEST(CentralComposite, RotatableFourFactorsIsStudyTable7Design) {
  const Design d = central_composite(4, Alpha::rotatable(), 6, 0, {"X2", "X3", "X5", "X7"});
  EXPECT_EQ(d.runs(), 30);
  EXPECT_DOUBLE_EQ(alpha_value(Alpha::rotatable(), 16), 2.0);
  // Same runs as Table 7 (up to run order).
  const auto table = test::load_table("table7_central_composite.csv");
  const Eigen::MatrixXd study = numeric_columns(table, {"X2", "X3", "X5", "X7"}, "factor");
  EXPECT_EQ(row_set(d.coded), row_set(study));
  int axial = 0;
  int centre = 0;
  for (auto t : d.point_types) {
    axial += t == PointType::axial;
    centre += t == PointType::centre;
  }
  EXPECT_EQ(axial, 8);
  EXPECT_EQ(centre, 6);
}

TEST(CentralComposite, RunCountsAndAlpha) {
  for (int k = 2; k <= 6; ++k) {
    const Design d = central_composite(k, Alpha::rotatable(), 5);
    EXPECT_EQ(d.runs(), (1 << k) + 2 * k + 5);
    EXPECT_NEAR(d.coded.maxCoeff(), std::pow(std::pow(2.0, k), 0.25), 1e-12);
    // The full quadratic model is estimable.
    EXPECT_NO_THROW(fit_model(make_model(d.factors, ModelOrder::quadratic), d.coded,
                              Eigen::VectorXd::LinSpaced(d.runs(), 0.0, 1.0)));
  }
  EXPECT_NEAR(central_composite(3, Alpha::rotatable(), 6).coded.maxCoeff(), 1.6817928305, 1e-9);
  EXPECT_EQ(central_composite(3, Alpha::face(), 6).coded.maxCoeff(), 1.0);
  EXPECT_EQ(central_composite(3, Alpha::of(1.5), 0).coded.maxCoeff(), 1.5);
  EXPECT_EQ(central_composite(3, Alpha::face(), 0).runs(), 14);
  // Half-fraction core: 2^(5-1) = 16 factorial points, rotatable alpha 2.
  const Design half = central_composite(5, Alpha::rotatable(), 6, 1);
  EXPECT_EQ(half.runs(), 16 + 10 + 6);
  EXPECT_DOUBLE_EQ(half.coded.maxCoeff(), 2.0);
  EXPECT_THROW(parse_alpha("sideways"), Error);
  EXPECT_EQ(parse_alpha("face").kind, Alpha::Kind::face);
  EXPECT_EQ(parse_alpha("1.25").value, 1.25);
}

TEST(BoxBehnken, StandardRunCounts) {
  const std::map<int, int> runs{{3, 15}, {4, 27}, {5, 46}, {6, 54}, {7, 62}};
  for (const auto& [k, n] : runs) {
    const Design d = box_behnken(k);
    EXPECT_EQ(d.runs(), n) << k << " factors";
    EXPECT_EQ(d.coded.cwiseAbs().maxCoeff(), 1.0);
    // Every pair of factors varies together in some block, so the quadratic
    // model is estimable.
    EXPECT_NO_THROW(fit_model(make_model(d.factors, ModelOrder::quadratic), d.coded,
                              Eigen::VectorXd::LinSpaced(d.runs(), 0.0, 1.0)));
    const auto blocks = box_behnken_blocks(k);
    for (int a = 0; a < k; ++a) {
      for (int b = a + 1; b < k; ++b) {
        bool together = false;
        for (const auto& blk : blocks) {
          together = together || (std::count(blk.begin(), blk.end(), a) &&
                                  std::count(blk.begin(), blk.end(), b));
        }
        EXPECT_TRUE(together) << k << " factors: " << a << "," << b;
      }
    }
    // Each column is balanced.
    for (int j = 0; j < k; ++j) EXPECT_DOUBLE_EQ(d.coded.col(j).sum(), 0.0);
  }
  EXPECT_EQ(box_behnken(3, 5).runs(), 17);
  EXPECT_THROW(box_behnken(2), Error);
  EXPECT_THROW(box_behnken(8), Error);
}

TEST(Randomization, DeterministicPermutationOfRuns) {
  const Design d = central_composite(3, Alpha::rotatable(), 6);
  const Design r1 = randomized(d, 42);
  const Design r2 = randomized(d, 42);
  const Design r3 = randomized(d, 43);
  EXPECT_EQ(r1.coded, r2.coded);
  EXPECT_EQ(r1.standard_order, r2.standard_order);
  EXPECT_NE(r1.standard_order, r3.standard_order);
  EXPECT_EQ(row_set(r1.coded), row_set(d.coded));
  for (int i = 0; i < r1.runs(); ++i) {
    EXPECT_EQ(r1.coded.row(i), d.coded.row(r1.standard_order[static_cast<std::size_t>(i)] - 1));
  }
  auto sorted = r1.standard_order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < r1.runs(); ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i + 1);
}

TEST(Levels, CodedActualMaps) {
  const auto x2 = FactorLevels::from_low_high("X2", 0.3, 0.5);
  EXPECT_DOUBLE_EQ(x2.centre, 0.4);
  EXPECT_DOUBLE_EQ(x2.step, 0.1);
  EXPECT_NEAR(x2.to_actual(-2), 0.2, 1e-15);
  EXPECT_NEAR(x2.to_coded(0.6), 2.0, 1e-12);
  const auto parsed = parse_levels("X2:0.3:0.5, X3@0.2:0.075");
  ASSERT_EQ(parsed.size(), 2u);
  EXPECT_EQ(parsed[1].name, "X3");
  EXPECT_DOUBLE_EQ(parsed[1].to_actual(2), 0.35);
  EXPECT_THROW(parse_levels("X2:0.3"), Error);
  EXPECT_THROW(parse_levels("X2:a:0.5"), Error);
  EXPECT_THROW(parse_levels("X2:0.5:0.5"), Error);
  EXPECT_THROW(levels_for({"X1"}, parsed), Error);
  const auto all = levels_for({"X2", "X3", "X5"}, parsed);
  EXPECT_DOUBLE_EQ(all[2].to_actual(1.5), 1.5);  // identity for X5

  Eigen::VectorXd coded(5);
  coded << -2, -1, 0, 1, 2;
  const Eigen::VectorXd actual = (0.2 + 0.075 * coded.array()).matrix();
  const auto inferred = infer_levels("X7", coded, actual);
  EXPECT_NEAR(inferred.centre, 0.2, 1e-12);
  EXPECT_NEAR(inferred.step, 0.075, 1e-12);
  Eigen::VectorXd bent = actual;
  bent[4] += 0.01;
  EXPECT_THROW(infer_levels("X7", coded, bent), Error);

  const Design d = box_behnken(3, 3, {"A", "B", "C"});
  const auto lv = levels_for(d.factors, parse_levels("A:10:20,B:0:1,C:-5:5"));
  const Eigen::MatrixXd act = actual_levels(d, lv);
  EXPECT_DOUBLE_EQ(act.col(0).minCoeff(), 10.0);
  EXPECT_DOUBLE_EQ(act.col(0).maxCoeff(), 20.0);
  EXPECT_DOUBLE_EQ(act(d.runs() - 1, 2), 0.0);
}

}  // namespace
}  // namespace clod::doe
