// The fitted equation in coded and in actual units.
//
// In coded units the equation is the model itself: y = b_0 + sum_t b_t m_t(x).
// In actual units each coded factor is replaced by x_j = (A_j - c_j) / s_j
// (centre c_j, step s_j; see levels.hpp) and the polynomial is expanded:
//   ((A - c) / s)^e = sum_(i=0..e) C(e, i) A^i (-c)^(e-i) / s^e,
// products of factors multiply these expansions, and equal monomials in the
// actual variables are collected. E.g. b X^2 becomes
//   b/s^2 A^2 - 2 b c/s^2 A + b c^2/s^2.
// Monomials are listed constant first, then by degree; within a degree
// products of distinct factors before powers (X2, ..., X2*X3, ..., X2^2),
// which is Design-Expert's order.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "doe/levels.hpp"
#include "doe/terms.hpp"

namespace clod::doe {

struct Monomial {
  std::vector<int> powers;  // all zero: the constant
  double coefficient = 0.0;
};

struct Polynomial {
  std::vector<std::string> variables;
  std::vector<Monomial> monomials;
};

// coefficients: intercept first, then one per spec term.
Polynomial coded_polynomial(const ModelSpec& spec, const Eigen::VectorXd& coefficients);

// The same equation in actual units (levels in spec.factors order).
Polynomial actual_polynomial(const ModelSpec& spec, const Eigen::VectorXd& coefficients,
                             const std::vector<FactorLevels>& levels);

double evaluate(const Polynomial& poly, const Eigen::VectorXd& x);

// "angle = 41.86 - 0.93*X2 + ... - 0.78*X5^2". decimals >= 0: fixed notation
// with that many decimals; decimals < 0: 6 significant digits.
std::string format_equation(const Polynomial& poly, const std::string& response, int decimals);

}  // namespace clod::doe
