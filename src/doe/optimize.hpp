// Factor settings that bring a fitted model to a target response.
//
// The solutions of f(x) = target inside the bounds form a surface, so the
// answer is not unique. The search, deterministic for a given seed:
//   1. starts: the design centre (clamped into the bounds) and `starts - 1`
//      points drawn uniformly in the box (std::mt19937_64, seed);
//   2. from each start, Nelder-Mead on
//        g(x) = (f(P(x)) - target)^2 + |x - P(x)|^2,
//      P = projection onto the box (the second term keeps the simplex near
//      the box);
//   3. a polishing Newton iteration along the gradient,
//        x <- P(x - (f(x) - target) grad f / |grad f|^2),
//      with a central-difference gradient over the coordinates not held at a
//      bound;
//   4. for the few solutions nearest the centre, a penalty continuation that
//      slides along the surface towards the centre:
//        minimise |P(x) - centre|^2 + rho (f(P(x)) - target)^2 + |x - P(x)|^2
//      for rho = 1e2, 1e4, 1e6, each followed by step 3;
//   5. the candidates with |f(x) - target| <= tolerance are sorted by their
//      distance from the design centre (coded origin), and one is dropped when
//      it lies within `min_separation` (coded units) of a better one.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace clod::doe {

struct TargetOptions {
  double target = 0.0;
  double tolerance = 0.01;
  Eigen::VectorXd lower;  // coded bounds, one per factor
  Eigen::VectorXd upper;
  int starts = 40;
  std::uint64_t seed = 1;
  int max_solutions = 5;
  double min_separation = 0.25;
};

struct TargetSolution {
  Eigen::VectorXd coded;
  double predicted = 0.0;
  double distance = 0.0;  // Euclidean distance from the coded origin
};

struct TargetSearch {
  std::vector<TargetSolution> solutions;  // best (nearest the centre) first
  TargetSolution closest;                 // smallest |f - target| found, even if out of tolerance
};

TargetSearch solve_for_target(const std::function<double(const Eigen::VectorXd&)>& model,
                              const TargetOptions& options);

}  // namespace clod::doe
