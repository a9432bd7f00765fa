#include "doe/reduction.hpp"

#include <algorithm>

#include "doe/error.hpp"

namespace clod::doe {

Reduction reduce_backward(const ModelSpec& spec, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                          const AnovaOptions& anova, const ReductionOptions& options) {
  if (!(options.alpha > 0.0 && options.alpha < 1.0)) {
    throw Error("model reduction: alpha must lie between 0 and 1");
  }
  Reduction out;
  ModelSpec current = spec;
  for (;;) {
    out.analysis = analyze(current, x, y, anova);
    if (out.analysis.residual.df <= 0) {
      throw Error(
          "model reduction: the model leaves no residual degrees of freedom, so no term can be "
          "tested; use more runs or a smaller starting model");
    }
    const auto names = term_names(current);
    int worst = -1;
    double worst_p = options.alpha;
    for (std::size_t t = 0; t < current.terms.size(); ++t) {
      const auto& row = out.analysis.terms[t];
      if (!row.p || *row.p <= worst_p) continue;
      if (std::find(options.keep.begin(), options.keep.end(), names[t]) != options.keep.end()) {
        continue;
      }
      if (options.hierarchy) {
        bool parent_present = false;
        for (const auto& other : current.terms) {
          parent_present = parent_present || contains(other, current.terms[t]);
        }
        if (parent_present) continue;
      }
      worst = static_cast<int>(t);
      worst_p = *row.p;
    }
    if (worst < 0) break;
    out.removed.push_back(RemovedTerm{names[static_cast<std::size_t>(worst)], worst_p});
    current = without_term(current, static_cast<std::size_t>(worst));
  }
  return out;
}

}  // namespace clod::doe
