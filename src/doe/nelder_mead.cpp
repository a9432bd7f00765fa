#include "doe/nelder_mead.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

#include "doe/error.hpp"

namespace clod::doe {

NelderMeadResult nelder_mead(const std::function<double(const Eigen::VectorXd&)>& f,
                             const Eigen::VectorXd& start, const Eigen::VectorXd& step,
                             const NelderMeadOptions& options) {
  const Eigen::Index n = start.size();
  if (n == 0 || step.size() != n) throw Error("Nelder-Mead: bad dimensions");
  std::vector<Eigen::VectorXd> x(static_cast<std::size_t>(n) + 1, start);
  std::vector<double> fx(static_cast<std::size_t>(n) + 1);
  int evals = 0;
  auto eval = [&](const Eigen::VectorXd& p) {
    ++evals;
    return f(p);
  };
  for (Eigen::Index j = 0; j < n; ++j) x[static_cast<std::size_t>(j) + 1][j] += step[j];
  for (std::size_t i = 0; i < x.size(); ++i) fx[i] = eval(x[i]);

  std::vector<std::size_t> order(x.size());
  while (evals < options.max_evaluations) {
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return fx[a] < fx[b]; });
    const std::size_t best = order.front();
    const std::size_t worst = order.back();
    const std::size_t second_worst = order[order.size() - 2];
    // Convergence: function spread and simplex size.
    double size = 0.0;
    for (const auto& v : x) size = std::max(size, (v - x[best]).cwiseAbs().maxCoeff());
    if (fx[worst] - fx[best] <= options.f_tolerance && size <= options.x_tolerance) break;
    if (size <= 1e-15) break;

    Eigen::VectorXd centroid = Eigen::VectorXd::Zero(n);
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (i != worst) centroid += x[i];
    }
    centroid /= static_cast<double>(n);

    const Eigen::VectorXd xr = centroid + (centroid - x[worst]);
    const double fr = eval(xr);
    if (fr < fx[best]) {
      const Eigen::VectorXd xe = centroid + 2.0 * (centroid - x[worst]);
      const double fe = eval(xe);
      if (fe < fr) {
        x[worst] = xe;
        fx[worst] = fe;
      } else {
        x[worst] = xr;
        fx[worst] = fr;
      }
      continue;
    }
    if (fr < fx[second_worst]) {
      x[worst] = xr;
      fx[worst] = fr;
      continue;
    }
    // Contraction: outside if the reflection improved on the worst point.
    const bool outside = fr < fx[worst];
    const Eigen::VectorXd xc = outside ? Eigen::VectorXd(centroid + 0.5 * (xr - centroid))
                                       : Eigen::VectorXd(centroid + 0.5 * (x[worst] - centroid));
    const double fc = eval(xc);
    if (fc < (outside ? fr : fx[worst])) {
      x[worst] = xc;
      fx[worst] = fc;
      continue;
    }
    // Shrink towards the best vertex.
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (i == best) continue;
      x[i] = x[best] + 0.5 * (x[i] - x[best]);
      fx[i] = eval(x[i]);
    }
  }
  const auto it = std::min_element(fx.begin(), fx.end());
  const auto bi = static_cast<std::size_t>(it - fx.begin());
  return NelderMeadResult{x[bi], fx[bi], evals};
}

}  // namespace clod::doe
