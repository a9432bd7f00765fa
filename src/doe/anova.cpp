#include "doe/anova.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "doe/distributions.hpp"
#include "doe/error.hpp"

namespace clod::doe {
namespace {

AnovaRow make_row(std::string source, double ss, int df) {
  AnovaRow r;
  r.source = std::move(source);
  r.ss = ss;
  r.df = df;
  r.ms = df > 0 ? ss / df : 0.0;
  return r;
}

double residual_ss(const ModelSpec& spec, const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  return fit_model(spec, x, y).ls.sse;
}

}  // namespace

PureError pure_error(const Eigen::MatrixXd& settings, const Eigen::VectorXd& y) {
  const Eigen::Index n = settings.rows();
  std::vector<int> group(static_cast<std::size_t>(n), -1);
  PureError out;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (group[static_cast<std::size_t>(i)] >= 0) continue;
    const int g = out.groups++;
    std::vector<Eigen::Index> members{i};
    group[static_cast<std::size_t>(i)] = g;
    for (Eigen::Index j = i + 1; j < n; ++j) {
      if (group[static_cast<std::size_t>(j)] >= 0) continue;
      if ((settings.row(i) - settings.row(j)).cwiseAbs().maxCoeff() <= 1e-9) {
        group[static_cast<std::size_t>(j)] = g;
        members.push_back(j);
      }
    }
    if (members.size() < 2) continue;
    double mean = 0.0;
    for (auto m : members) mean += y[m];
    mean /= static_cast<double>(members.size());
    for (auto m : members) out.ss += (y[m] - mean) * (y[m] - mean);
    out.df += static_cast<int>(members.size()) - 1;
  }
  return out;
}

void set_f_test(AnovaRow& row, double ms_error, int df_error) {
  if (df_error <= 0 || !(ms_error > 0.0) || row.df <= 0) {
    row.f.reset();
    row.p.reset();
    return;
  }
  row.f = row.ms / ms_error;
  row.p = f_upper_tail(*row.f, row.df, df_error);
}

Analysis analyze(const ModelSpec& spec, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                 const AnovaOptions& options) {
  Analysis a;
  a.fit = fit_model(spec, x, y);
  a.ss_type = options.ss;
  const auto n = static_cast<int>(y.size());
  const int p = spec.parameter_count();
  a.runs = n;
  a.mean = y.mean();
  const double sst = (y.array() - a.mean).square().sum();
  const double sse = a.fit.ls.sse;
  const int df_e = n - p;

  a.total = make_row("Cor Total", sst, n - 1);
  a.residual = make_row("Residual", sse, df_e);
  a.model = make_row("Model", std::max(0.0, sst - sse), p - 1);
  const double mse = a.residual.ms;
  set_f_test(a.model, mse, df_e);

  const auto names = term_names(spec);
  if (options.ss == SumOfSquares::partial) {
    for (std::size_t t = 0; t < spec.terms.size(); ++t) {
      const double reduced = residual_ss(without_term(spec, t), x, y);
      a.terms.push_back(make_row(names[t], std::max(0.0, reduced - sse), 1));
    }
  } else {
    double previous = sst;
    ModelSpec partial{spec.factors, {}};
    for (std::size_t t = 0; t < spec.terms.size(); ++t) {
      partial.terms.push_back(spec.terms[t]);
      const double current = residual_ss(partial, x, y);
      a.terms.push_back(make_row(names[t], std::max(0.0, previous - current), 1));
      previous = current;
    }
  }
  for (auto& row : a.terms) set_f_test(row, mse, df_e);

  if (options.replicate_settings && options.replicate_settings->rows() != x.rows()) {
    throw Error("analysis: replicate settings have a different number of runs");
  }
  const PureError pe = pure_error(options.replicate_settings ? *options.replicate_settings : x, y);
  if (pe.df > 0) {
    a.pure_error = make_row("Pure Error", pe.ss, pe.df);
    a.lack_of_fit = make_row("Lack of Fit", std::max(0.0, sse - pe.ss), df_e - pe.df);
    if (a.lack_of_fit->df > 0) set_f_test(*a.lack_of_fit, a.pure_error->ms, pe.df);
  }

  a.r2 = sst > 0.0 ? 1.0 - sse / sst : 0.0;
  a.r2_adjusted = (sst > 0.0 && df_e > 0) ? 1.0 - (sse / df_e) / (sst / (n - 1)) : 0.0;
  const auto& h = a.fit.ls.leverage;
  const auto& e = a.fit.ls.residuals;
  if (h.size() > 0 && h.maxCoeff() < 1.0 - 1e-10) {
    double press = 0.0;
    for (Eigen::Index i = 0; i < e.size(); ++i) {
      const double r = e[i] / (1.0 - h[i]);
      press += r * r;
    }
    a.press = press;
    if (sst > 0.0) a.r2_predicted = 1.0 - press / sst;
  }
  a.std_dev = std::sqrt(mse);
  a.cv_percent = a.mean != 0.0 ? 100.0 * a.std_dev / std::fabs(a.mean) : 0.0;
  a.std_errors = (mse * a.fit.ls.xtx_inverse.diagonal().array()).sqrt().matrix();
  return a;
}

}  // namespace clod::doe
