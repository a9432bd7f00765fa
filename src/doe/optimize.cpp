#include "doe/optimize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "doe/error.hpp"
#include "doe/nelder_mead.hpp"
#include "doe/random.hpp"

namespace clod::doe {
namespace {

struct Problem {
  const std::function<double(const Eigen::VectorXd&)>& model;
  const TargetOptions& opt;

  Eigen::VectorXd project(const Eigen::VectorXd& x) const {
    return x.cwiseMax(opt.lower).cwiseMin(opt.upper);
  }

  // Newton iteration on f(x) = target along the gradient, inside the box.
  Eigen::VectorXd polish(Eigen::VectorXd x) const {
    const Eigen::Index n = x.size();
    for (int it = 0; it < 50; ++it) {
      const double r = model(x) - opt.target;
      if (std::fabs(r) < 1e-13) break;
      Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
      for (Eigen::Index j = 0; j < n; ++j) {
        const double h = 1e-6 * std::max(1.0, opt.upper[j] - opt.lower[j]);
        Eigen::VectorXd a = x;
        Eigen::VectorXd b = x;
        a[j] = std::min(x[j] + h, opt.upper[j]);
        b[j] = std::max(x[j] - h, opt.lower[j]);
        if (a[j] <= b[j]) continue;
        const double gj = (model(a) - model(b)) / (a[j] - b[j]);
        // Skip coordinates held at a bound that the step would push outside.
        const double dir = -r * gj;
        if ((x[j] >= opt.upper[j] && dir > 0) || (x[j] <= opt.lower[j] && dir < 0)) continue;
        g[j] = gj;
      }
      const double g2 = g.squaredNorm();
      if (!(g2 > 0.0)) break;
      const Eigen::VectorXd next = project(x - (r / g2) * g);
      if ((next - x).cwiseAbs().maxCoeff() < 1e-15) break;
      x = next;
    }
    return x;
  }
};

}  // namespace

TargetSearch solve_for_target(const std::function<double(const Eigen::VectorXd&)>& model,
                              const TargetOptions& opt) {
  const Eigen::Index n = opt.lower.size();
  if (n == 0 || opt.upper.size() != n) throw Error("target search: bounds missing");
  if ((opt.upper - opt.lower).minCoeff() < 0.0) {
    throw Error("target search: a lower bound exceeds its upper bound");
  }
  if (!(opt.tolerance >= 0.0)) throw Error("target search: tolerance must be >= 0");
  if (opt.starts < 1) throw Error("target search: need at least one start");

  Problem prob{model, opt};
  const Eigen::VectorXd width = opt.upper - opt.lower;
  const Eigen::VectorXd step = (0.1 * width).cwiseMax(1e-3);
  const Eigen::VectorXd centre = prob.project(Eigen::VectorXd::Zero(n));

  std::vector<Eigen::VectorXd> starts{centre};
  std::mt19937_64 rng(opt.seed);
  for (int s = 1; s < opt.starts; ++s) {
    Eigen::VectorXd x(n);
    for (Eigen::Index j = 0; j < n; ++j) x[j] = opt.lower[j] + width[j] * uniform01(rng);
    starts.push_back(x);
  }

  std::vector<Eigen::VectorXd> candidates;
  auto target_objective = [&](const Eigen::VectorXd& x) {
    const Eigen::VectorXd p = prob.project(x);
    const double r = model(p) - opt.target;
    return r * r + (x - p).squaredNorm();
  };
  for (const auto& s : starts) {
    const auto res = nelder_mead(target_objective, s, step);
    candidates.push_back(prob.polish(prob.project(res.x)));
  }

  auto distance = [](const Eigen::VectorXd& x) { return x.norm(); };
  auto within = [&](const Eigen::VectorXd& x) {
    return std::fabs(model(x) - opt.target) <= opt.tolerance;
  };

  // Penalty continuation towards the centre from the nearest few solutions.
  std::vector<Eigen::VectorXd> good;
  for (const auto& c : candidates) {
    if (within(c)) good.push_back(c);
  }
  std::sort(good.begin(), good.end(), [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return distance(a) < distance(b);
  });
  const std::size_t slide = std::min<std::size_t>(good.size(), 3);
  for (std::size_t i = 0; i < slide; ++i) {
    Eigen::VectorXd x = good[i];
    for (double rho : {1e2, 1e4, 1e6}) {
      auto penalised = [&](const Eigen::VectorXd& z) {
        const Eigen::VectorXd p = prob.project(z);
        const double r = model(p) - opt.target;
        return (p - centre).squaredNorm() + rho * r * r + (z - p).squaredNorm();
      };
      x = prob.polish(prob.project(nelder_mead(penalised, x, 0.5 * step).x));
    }
    candidates.push_back(x);
  }

  TargetSearch out;
  double best_miss = std::numeric_limits<double>::infinity();
  std::vector<TargetSolution> accepted;
  for (const auto& c : candidates) {
    const double pred = model(c);
    const double miss = std::fabs(pred - opt.target);
    if (miss < best_miss) {
      best_miss = miss;
      out.closest = TargetSolution{c, pred, distance(c)};
    }
    if (miss <= opt.tolerance) accepted.push_back(TargetSolution{c, pred, distance(c)});
  }
  std::stable_sort(
      accepted.begin(), accepted.end(),
      [](const TargetSolution& a, const TargetSolution& b) { return a.distance < b.distance; });
  for (const auto& s : accepted) {
    if (static_cast<int>(out.solutions.size()) >= opt.max_solutions) break;
    bool distinct = true;
    for (const auto& kept : out.solutions) {
      distinct = distinct && (s.coded - kept.coded).norm() >= opt.min_separation;
    }
    if (distinct) out.solutions.push_back(s);
  }
  return out;
}

}  // namespace clod::doe
