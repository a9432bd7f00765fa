// Screening analysis of two-level designs (Plackett-Burman, fractional
// factorials): main effects and a main-effects ANOVA whose error comes from
// the dummy ("virtual") factors.
//
// For a +-1 column x_j and the main-effects model y = b_0 + sum_j b_j x_j:
//   effect_j = 2 b_j  (= mean(y | x_j = +1) - mean(y | x_j = -1) in an
//                        orthogonal balanced design)
//   SS_j = partial SS of x_j in the model with every column (real and dummy);
//          for an orthogonal design SS_j = N b_j^2 = (sum_i x_ij y_i)^2 / N.
// The ANOVA fits the real factors only; its residual is therefore the pooled
// SS of the dummy columns (plus any residual of the saturated model):
//   SS_error = sum_(dummy d) SS_d,  df_error = number of dummies (+ residual df)
// and F_j = SS_j / MS_error. This is what Design-Expert reports for the
// study's Table 5: with X8..X11 as dummies, SS_error = 4.4897 on 4 df,
// MS_error = 1.1224, e.g. F(X2) = 49.41 / 1.1224 = 44.02, p = 0.0027.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "doe/anova.hpp"

namespace clod::doe {

struct MainEffect {
  std::string factor;
  bool dummy = false;
  double coefficient = 0.0;  // b_j, coded units
  double effect = 0.0;       // 2 b_j
  double ss = 0.0;
  double percent_contribution = 0.0;  // 100 SS_j / SS_total
};

struct Screening {
  std::vector<MainEffect> effects;  // real factors, then dummies
  Analysis analysis;                // main-effects model of the real factors
  AnovaRow dummy_error;             // pooled dummy SS ("Dummy factors")
};

// x_factors: runs x real factors (coded), x_dummies: runs x dummies (may have
// zero columns).
Screening analyze_screening(const std::vector<std::string>& factors,
                            const std::vector<std::string>& dummies,
                            const Eigen::MatrixXd& x_factors, const Eigen::MatrixXd& x_dummies,
                            const Eigen::VectorXd& y, SumOfSquares ss = SumOfSquares::partial);

}  // namespace clod::doe
