// Model reduction by backward elimination.
//
// Starting from the full model, repeatedly:
//   1. compute the term-wise ANOVA (partial SS by default);
//   2. among the removable terms whose p-value exceeds alpha, remove the one
//      with the largest p-value (with hierarchy on, a term is removable only
//      if no remaining term contains it, e.g. X5 stays while X5^2 or X5*X7
//      is in the model);
//   3. refit;
// until every removable term has p <= alpha. This is Design-Expert's
// "backward" selection with alpha-out = alpha. On the study's Table 7 data it
// removes X2*X5, X7^2, X2*X7, X2*X3, X5*X7, X2^2, X3^2, X3*X7, X3*X5 (in that
// order) and leaves Eq. 9's terms X2, X3, X5, X7, X5^2, with or without the
// hierarchy rule.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "doe/anova.hpp"

namespace clod::doe {

struct ReductionOptions {
  double alpha = 0.05;
  bool hierarchy = true;
  std::vector<std::string> keep;  // term names never removed
};

struct RemovedTerm {
  std::string term;
  double p = 1.0;  // its p-value when it was removed
};

struct Reduction {
  Analysis analysis;  // of the reduced model
  std::vector<RemovedTerm> removed;
};

Reduction reduce_backward(const ModelSpec& spec, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                          const AnovaOptions& anova = {}, const ReductionOptions& options = {});

}  // namespace clod::doe
