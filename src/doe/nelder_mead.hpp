// Nelder-Mead downhill simplex minimisation (Nelder & Mead 1965).
//
// n + 1 vertices x_0 (start) and x_0 + step_j e_j. Each iteration orders the
// vertices f(x_best) <= ... <= f(x_worst), takes the centroid c of all but
// the worst and tries, with the standard coefficients,
//   reflection   x_r = c + (c - x_worst)              (alpha = 1)
//   expansion    x_e = c + 2 (c - x_worst)            (gamma = 2)
//   contraction  x_c = c + 0.5 (x_r or x_worst - c)   (rho = 0.5, outside/inside)
//   shrink       x_i = x_best + 0.5 (x_i - x_best)    (sigma = 0.5)
// until the spread of the function values is <= f_tolerance and the simplex
// is smaller than x_tolerance (max-norm), or the evaluation budget is spent.
// Deterministic: no random numbers are used.
#pragma once

#include <functional>

#include <Eigen/Core>

namespace clod::doe {

struct NelderMeadOptions {
  int max_evaluations = 5000;
  double f_tolerance = 1e-18;
  double x_tolerance = 1e-10;
};

struct NelderMeadResult {
  Eigen::VectorXd x;
  double value = 0.0;
  int evaluations = 0;
};

NelderMeadResult nelder_mead(const std::function<double(const Eigen::VectorXd&)>& f,
                             const Eigen::VectorXd& start, const Eigen::VectorXd& step,
                             const NelderMeadOptions& options = {});

}  // namespace clod::doe
