// Term-wise analysis of variance of a fitted polynomial model.
//
// With n runs, p = 1 + (number of terms) coefficients, ybar the mean response:
//   SS_total    = sum (y_i - ybar)^2                     df n - 1 ("Cor total")
//   SS_residual = SSE = sum (y_i - yhat_i)^2             df n - p
//   SS_model    = SS_total - SSE                          df p - 1
//   MS = SS / df,  F_model = MS_model / MS_residual,  p = P(F(df_model, df_res) > F)
// Term sums of squares (each term has one column, df 1):
//   partial (Type III)  SS_t = SSE(model without t) - SSE(full model); this is
//                       what Design-Expert reports ("Type III - Partial"),
//                       and it reproduces the study's Table 8;
//   sequential (Type I) SS_t = SSE(terms before t) - SSE(terms up to t), in
//                       the model's term order (they add up to SS_model).
//   F_t = SS_t / MS_residual, p_t = P(F(1, df_res) > F_t).
// Lack of fit: runs with identical factor settings are replicates. With g
// groups of sizes n_g and means ybar_g,
//   SS_pure_error = sum_g sum_(i in g) (y_i - ybar_g)^2  df sum_g (n_g - 1)
//   SS_lack_of_fit = SSE - SS_pure_error                 df (n - p) - df_pe
//   F_lof = MS_lof / MS_pe.
// Fit statistics:
//   R^2 = 1 - SSE / SS_total,  R^2_adj = 1 - (SSE / (n - p)) / (SS_total / (n - 1)),
//   PRESS = sum (e_i / (1 - h_ii))^2 (h_ii: leverage), R^2_pred = 1 - PRESS / SS_total,
//   standard deviation sqrt(MS_residual), C.V.% = 100 sd / ybar,
//   se(b_j) = sqrt(MS_residual [(X'X)^-1]_jj).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "doe/regression.hpp"
#include "doe/terms.hpp"

namespace clod::doe {

enum class SumOfSquares { sequential, partial };

struct AnovaRow {
  std::string source;
  double ss = 0.0;
  int df = 0;
  double ms = 0.0;
  std::optional<double> f;
  std::optional<double> p;
};

struct PureError {
  double ss = 0.0;
  int df = 0;
  int groups = 0;  // distinct factor settings
};

// Pure error from replicated rows of `settings` (rows equal to within 1e-9 in
// every column form a group).
PureError pure_error(const Eigen::MatrixXd& settings, const Eigen::VectorXd& y);

struct AnovaOptions {
  SumOfSquares ss = SumOfSquares::partial;
  // Columns that define replicates; when empty the model's factor columns.
  // The screening analysis passes the real and the dummy factors here.
  std::optional<Eigen::MatrixXd> replicate_settings;
};

struct Analysis {
  ModelFit fit;
  SumOfSquares ss_type = SumOfSquares::partial;
  std::vector<AnovaRow> terms;  // one per fit.spec.terms entry
  AnovaRow model;
  AnovaRow residual;
  std::optional<AnovaRow> lack_of_fit;  // present when there is pure error
  std::optional<AnovaRow> pure_error;   // present when some run is replicated
  AnovaRow total;                       // corrected total
  double r2 = 0.0;
  double r2_adjusted = 0.0;
  std::optional<double> press;         // absent when some h_ii = 1
  std::optional<double> r2_predicted;  // absent when some h_ii = 1
  double mean = 0.0;
  double std_dev = 0.0;
  double cv_percent = 0.0;
  Eigen::VectorXd std_errors;  // se of each coefficient (intercept first)
  int runs = 0;
};

// Fits `spec` and computes the ANOVA. Throws clod::doe::Error when the model
// cannot be estimated (too few runs, aliased terms).
Analysis analyze(const ModelSpec& spec, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                 const AnovaOptions& options = {});

// F and p for a row against an error mean square with df_error (none when
// df_error == 0 or ms_error == 0).
void set_f_test(AnovaRow& row, double ms_error, int df_error);

}  // namespace clod::doe
