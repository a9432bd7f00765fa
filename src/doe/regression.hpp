// Ordinary least squares for polynomial models.
//
//   y = X b + e,   b = argmin ||y - X b||^2 = (X'X)^-1 X'y,
// computed with a column-pivoting Householder QR of X (X = Q R P'), which also
// detects aliased (linearly dependent) terms. Derived quantities:
//   fitted     yhat = X b,  residuals e = y - yhat,  SSE = e'e
//   leverage   h_ii = diagonal of the hat matrix H = X (X'X)^-1 X' = Q1 Q1'
//              (Q1: the first p columns of Q), used for PRESS
//   (X'X)^-1   for the standard errors se(b_j) = sqrt(MSE [(X'X)^-1]_jj)
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "doe/terms.hpp"

namespace clod::doe {

struct LeastSquares {
  Eigen::VectorXd coefficients;  // one per column of X
  Eigen::VectorXd fitted;
  Eigen::VectorXd residuals;
  Eigen::VectorXd leverage;  // h_ii
  Eigen::MatrixXd xtx_inverse;
  double sse = 0.0;
};

// Least squares fit. `column_names` (one per column of x) name the terms in
// the error raised when there are fewer rows than columns or when columns
// are aliased.
LeastSquares least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                           const std::vector<std::string>& column_names);

struct ModelFit {
  ModelSpec spec;
  LeastSquares ls;  // coefficients[0] is the intercept, [1 + t] term t
};

// Fits `spec` to coded factor settings x (runs x factors, columns in
// spec.factors order) and responses y.
ModelFit fit_model(const ModelSpec& spec, const Eigen::MatrixXd& x, const Eigen::VectorXd& y);

// Prediction b_0 + sum_t b_t term_t(x) at one coded point.
double predict(const ModelSpec& spec, const Eigen::VectorXd& coefficients,
               const Eigen::Ref<const Eigen::RowVectorXd>& x);

}  // namespace clod::doe
