// Regularized incomplete beta function and F / t tail probabilities against
// closed forms (accuracy 1e-10 or better) and printed table values.
#include <cmath>

#include <gtest/gtest.h>

#include "doe/distributions.hpp"
#include "doe/error.hpp"

namespace clod::doe {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Exact I_x(a, b) for integer a, b: the binomial tail
//   I_x(a, b) = sum_(j=a)^(a+b-1) C(a+b-1, j) x^j (1-x)^(a+b-1-j).
double binomial_tail(int a, int b, double x) {
  const int n = a + b - 1;
  double sum = 0.0;
  for (int j = a; j <= n; ++j) {
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(j + 1.0) - std::lgamma(n - j + 1.0)) *
           std::pow(x, j) * std::pow(1.0 - x, n - j);
  }
  return sum;
}

TEST(IncompleteBeta, EndPointsAndUniform) {
  EXPECT_EQ(regularized_incomplete_beta(2.0, 3.0, 0.0), 0.0);
  EXPECT_EQ(regularized_incomplete_beta(2.0, 3.0, 1.0), 1.0);
  for (double x : {0.01, 0.2, 0.5, 0.77, 0.999}) {
    EXPECT_NEAR(regularized_incomplete_beta(1.0, 1.0, x), x, 1e-14);
  }
}

TEST(IncompleteBeta, PowerForms) {
  for (double a : {0.3, 1.0, 2.5, 7.0, 40.0}) {
    for (double x : {0.05, 0.3, 0.5, 0.8, 0.97}) {
      // I_x(a, 1) = x^a and I_x(1, b) = 1 - (1 - x)^b
      EXPECT_NEAR(regularized_incomplete_beta(a, 1.0, x), std::pow(x, a), 1e-13);
      EXPECT_NEAR(regularized_incomplete_beta(1.0, a, x), 1.0 - std::pow(1.0 - x, a), 1e-13);
    }
  }
}

TEST(IncompleteBeta, ArcsineForm) {
  // I_x(1/2, 1/2) = (2 / pi) asin(sqrt x)
  for (double x : {1e-6, 0.1, 0.25, 0.5, 0.9, 0.999999}) {
    EXPECT_NEAR(regularized_incomplete_beta(0.5, 0.5, x), 2.0 / kPi * std::asin(std::sqrt(x)),
                1e-13);
  }
}

TEST(IncompleteBeta, IntegerParametersMatchBinomialTail) {
  for (int a = 1; a <= 30; a += 3) {
    for (int b = 1; b <= 30; b += 4) {
      for (double x : {0.01, 0.1, 0.35, 0.5, 0.62, 0.9, 0.995}) {
        EXPECT_NEAR(regularized_incomplete_beta(a, b, x), binomial_tail(a, b, x), 1e-12)
            << "a=" << a << " b=" << b << " x=" << x;
      }
    }
  }
}

TEST(IncompleteBeta, SymmetryAndHalf) {
  for (double a : {0.5, 2.0, 7.5, 50.0}) {
    EXPECT_NEAR(regularized_incomplete_beta(a, a, 0.5), 0.5, 1e-13);
    for (double b : {0.7, 3.0, 12.0}) {
      for (double x : {0.1, 0.45, 0.8}) {
        EXPECT_NEAR(regularized_incomplete_beta(a, b, x),
                    1.0 - regularized_incomplete_beta(b, a, 1.0 - x), 1e-13);
      }
    }
  }
}

TEST(IncompleteBeta, RejectsInvalidArguments) {
  EXPECT_THROW(regularized_incomplete_beta(0.0, 1.0, 0.5), Error);
  EXPECT_THROW(regularized_incomplete_beta(1.0, -1.0, 0.5), Error);
  EXPECT_THROW(regularized_incomplete_beta(1.0, 1.0, 1.5), Error);
  EXPECT_THROW(regularized_incomplete_beta(1.0, 1.0, std::nan("")), Error);
}

TEST(FDistribution, ClosedFormsForTwoDegreesOfFreedom) {
  for (double d : {1.0, 3.0, 4.0, 15.0, 29.0}) {
    for (double f : {0.1, 1.0, 2.5474, 10.0, 100.0}) {
      // d1 = 2: P(F > f) = (d2 / (d2 + 2 f))^(d2 / 2)
      EXPECT_NEAR(f_upper_tail(f, 2.0, d), std::pow(d / (d + 2.0 * f), d / 2.0), 1e-13);
      // d2 = 2: P(F > f) = 1 - (d1 f / (2 + d1 f))^(d1 / 2)
      EXPECT_NEAR(f_upper_tail(f, d, 2.0), 1.0 - std::pow(d * f / (2.0 + d * f), d / 2.0), 1e-13);
    }
  }
}

TEST(FDistribution, OneNumeratorDegreeIsSquaredT) {
  // F(1, nu) = T(nu)^2; for nu = 1 (Cauchy) P(|T| > t) = 1 - (2 / pi) atan(t).
  for (double t : {0.2, 1.0, 3.0, 30.0}) {
    EXPECT_NEAR(f_upper_tail(t * t, 1.0, 1.0), 1.0 - 2.0 / kPi * std::atan(t), 1e-13);
    EXPECT_NEAR(t_two_sided(t, 1.0), 1.0 - 2.0 / kPi * std::atan(t), 1e-13);
    // nu = 2: P(|T| > t) = 1 - t / sqrt(2 + t^2)
    EXPECT_NEAR(f_upper_tail(t * t, 1.0, 2.0), 1.0 - t / std::sqrt(2.0 + t * t), 1e-13);
  }
}

TEST(FDistribution, PrintedTableValues) {
  // Values printed in the reference study (Table 8: 15 residual df; Table 5:
  // 4 error df), to 4 decimals.
  EXPECT_NEAR(f_upper_tail(10.5514, 1, 15), 0.0054, 5e-5);
  EXPECT_NEAR(f_upper_tail(8.6014, 1, 15), 0.0103, 5e-5);
  EXPECT_NEAR(f_upper_tail(2.5474, 10, 5), 0.1569, 5e-5);
  EXPECT_NEAR(f_upper_tail(6.66, 1, 4), 0.0613, 5e-5);
  // Textbook critical values: F(0.05; 1, 15) = 4.543, F(0.01; 3, 10) = 6.552.
  EXPECT_NEAR(f_upper_tail(4.5431, 1, 15), 0.05, 1e-5);
  EXPECT_NEAR(f_upper_tail(6.5523, 3, 10), 0.01, 1e-5);
}

TEST(FDistribution, EdgeCases) {
  EXPECT_EQ(f_upper_tail(0.0, 3, 4), 1.0);
  EXPECT_EQ(f_upper_tail(-1.0, 3, 4), 1.0);
  EXPECT_EQ(f_upper_tail(INFINITY, 3, 4), 0.0);
  EXPECT_THROW(f_upper_tail(1.0, 0, 4), Error);
  EXPECT_LT(f_upper_tail(1e6, 1, 15), 1e-10);
}

}  // namespace
}  // namespace clod::doe
