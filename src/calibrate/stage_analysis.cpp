#include "calibrate/stage_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "calibrate/scene_keys.hpp"
#include "core/error.hpp"
#include "doe/anova.hpp"
#include "doe/error.hpp"
#include "doe/regression.hpp"

namespace clod::calibrate {

namespace {

std::vector<int> succeeded_rows(const std::vector<PointRecord>& records) {
  std::vector<int> rows;
  for (std::size_t r = 0; r < records.size(); ++r) {
    if (records[r].ok) rows.push_back(static_cast<int>(r));
  }
  return rows;
}

Eigen::MatrixXd take_rows(const Eigen::MatrixXd& m, const std::vector<int>& rows, int first,
                          int count) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), count);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    out.row(static_cast<Eigen::Index>(i)) = m.block(rows[i], first, 1, count);
  }
  return out;
}

Eigen::VectorXd responses(const std::vector<PointRecord>& records, const std::vector<int>& rows) {
  Eigen::VectorXd y(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    y[static_cast<Eigen::Index>(i)] = records[rows[i]].angle;
  return y;
}

std::string failed_list(const std::vector<PointRecord>& records) {
  std::string out;
  for (const PointRecord& r : records) {
    if (!r.ok) out += (out.empty() ? "" : ", ") + std::to_string(r.number);
  }
  return out;
}

// Effects of the real factors from their own main-effects model, when the runs left cannot
// estimate the dummy columns as well.
doe::Screening residual_screening(const std::vector<std::string>& factors, const Eigen::MatrixXd& x,
                                  const Eigen::VectorXd& y) {
  doe::Screening s;
  s.analysis = doe::analyze(doe::make_model(factors, doe::ModelOrder::linear), x, y);
  const double sst = s.analysis.total.ss;
  for (std::size_t j = 0; j < factors.size(); ++j) {
    doe::MainEffect e;
    e.factor = factors[j];
    e.coefficient = s.analysis.fit.ls.coefficients[static_cast<Eigen::Index>(j) + 1];
    e.effect = 2.0 * e.coefficient;
    e.ss = s.analysis.terms[j].ss;
    e.percent_contribution = sst > 0.0 ? 100.0 * e.ss / sst : 0.0;
    s.effects.push_back(e);
  }
  s.dummy_error = s.analysis.residual;
  s.dummy_error.source = "Residual";
  return s;
}

}  // namespace

double ScreeningResult::p_value(const std::string& factor) const {
  for (const doe::AnovaRow& row : screening.analysis.terms) {
    if (row.source == factor) return row.p.value_or(1.0);
  }
  return 1.0;
}

ScreeningResult analyze_screening_stage(const StagePlan& plan,
                                        const std::vector<PointRecord>& records) {
  ScreeningResult out;
  out.rows = succeeded_rows(records);
  const int k = static_cast<int>(plan.factors.size());
  const int d = static_cast<int>(plan.dummies.size());
  const int n = static_cast<int>(out.rows.size());
  if (n < k + 2) {
    throw ResultError("only " + std::to_string(n) + " of " + std::to_string(records.size()) +
                      " screening points succeeded (failed: " + failed_list(records) +
                      "); the main effects of " + std::to_string(k) + " factors need at least " +
                      std::to_string(k + 2) + " (see each point's point.json and run.log)");
  }
  const Eigen::MatrixXd x = take_rows(plan.design.coded, out.rows, 0, k);
  const Eigen::MatrixXd xd = take_rows(plan.design.coded, out.rows, k, d);
  const Eigen::VectorXd y = responses(records, out.rows);
  if (n == static_cast<int>(records.size())) {
    out.screening = doe::analyze_screening(plan.factors, plan.dummies, x, xd, y);
    return out;
  }
  // Without a run the dummy columns are no longer orthogonal to the rest and the saturated fit
  // has more coefficients than runs: the residual of the real factors' model is the error.
  out.dummy_error = false;
  out.screening = residual_screening(plan.factors, x, y);
  out.notes.push_back("screening point(s) " + failed_list(records) +
                      " failed; the analysis uses the other " + std::to_string(n) +
                      " runs, with the residual of the main-effects model (" +
                      std::to_string(out.screening.analysis.residual.df) +
                      " df) as the error instead of the dummy columns");
  return out;
}

namespace {

std::vector<std::string> in_factor_order(const CalibrationConfig& c,
                                         const std::vector<std::string>& names) {
  std::vector<std::string> ordered;
  for (const Factor& f : c.factors) {
    if (std::find(names.begin(), names.end(), f.name) != names.end()) ordered.push_back(f.name);
  }
  return ordered;
}

std::string joined_or_none(const std::vector<std::string>& v) {
  std::string t;
  for (const std::string& x : v) t += (t.empty() ? "" : ", ") + x;
  return t.empty() ? std::string("none") : t;
}

}  // namespace

Selection named_factors_without_screening(const CalibrationConfig& c, const std::string& why) {
  Selection out;
  out.factors = in_factor_order(c, c.selection.factors);
  out.notes.push_back("the screening could not be analysed (" + why +
                      "); the response surface takes the factors named in the calibration file "
                      "(selection.factors: " +
                      joined_or_none(out.factors) + ") without its verdict");
  return out;
}

Selection select_factors(const CalibrationConfig& c, const ScreeningResult& s) {
  Selection out;
  auto effect_of = [&](const std::string& name) {
    for (const doe::MainEffect& e : s.screening.effects) {
      if (e.factor == name) return std::abs(e.effect);
    }
    return 0.0;
  };
  for (const Factor& f : c.factors) {
    if (s.p_value(f.name) < c.screening.alpha) out.significant.push_back(f.name);
  }
  auto join = joined_or_none;
  if (!c.selection.factors.empty()) {
    out.factors = in_factor_order(c, c.selection.factors);
    out.notes.push_back(
        "the response surface takes the factors named in the calibration file "
        "(selection.factors: " +
        join(out.factors) + "); significant in the screening at alpha = " +
        format_value(c.screening.alpha) + ": " + join(out.significant));
    return out;
  }
  // Rank by p-value, then by the size of the effect (the tie-break when p-values are equal or
  // undefined).
  std::vector<std::string> ranked;
  for (const Factor& f : c.factors) ranked.push_back(f.name);
  std::stable_sort(ranked.begin(), ranked.end(), [&](const std::string& a, const std::string& b) {
    const double pa = s.p_value(a), pb = s.p_value(b);
    if (pa != pb) return pa < pb;
    return effect_of(a) > effect_of(b);
  });
  std::vector<std::string> chosen = out.significant;
  const auto min_n = static_cast<std::size_t>(c.selection.min_factors);
  const auto max_n = static_cast<std::size_t>(c.selection.max_factors);
  if (chosen.size() > max_n) {
    chosen.assign(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(max_n));
    out.notes.push_back(std::to_string(out.significant.size()) +
                        " factors are significant; the response surface takes the " +
                        std::to_string(max_n) +
                        " most significant (selection.max_factors), the "
                        "others stay at their fixed values");
  } else if (chosen.size() < min_n) {
    std::vector<std::string> added;
    for (const std::string& name : ranked) {
      if (chosen.size() >= min_n) break;
      if (std::find(chosen.begin(), chosen.end(), name) != chosen.end()) continue;
      chosen.push_back(name);
      added.push_back(name);
    }
    out.notes.push_back("only " + std::to_string(out.significant.size()) +
                        " factor(s) significant at alpha = " + format_value(c.screening.alpha) +
                        "; the response surface also takes " + join(added) +
                        " (the smallest p-values / largest effects of the rest) to have " +
                        std::to_string(min_n) + " (selection.min_factors)");
  }
  out.factors = in_factor_order(c, chosen);
  return out;
}

SurfaceResult analyze_surface_stage(const CalibrationConfig& c, const StagePlan& plan,
                                    const std::vector<PointRecord>& records) {
  SurfaceResult out;
  out.rows = succeeded_rows(records);
  const int k = static_cast<int>(plan.factors.size());
  const int n = static_cast<int>(out.rows.size());
  if (n < static_cast<int>(records.size())) {
    out.notes.push_back("response-surface point(s) " + failed_list(records) +
                        " failed; the model is fitted to the other " + std::to_string(n) + " runs");
  }
  const Eigen::MatrixXd x = take_rows(plan.design.coded, out.rows, 0, k);
  const Eigen::VectorXd y = responses(records, out.rows);
  // The quadratic model if the runs can estimate it with an error degree of freedom left,
  // else the largest model they can.
  bool fitted = false;
  for (const doe::ModelOrder order :
       {doe::ModelOrder::quadratic, doe::ModelOrder::interaction, doe::ModelOrder::linear}) {
    const doe::ModelSpec spec = doe::make_model(plan.factors, order);
    if (n < spec.parameter_count() + 1) continue;
    try {
      out.full = doe::analyze(spec, x, y);
    } catch (const doe::Error& e) {
      out.notes.push_back(std::string("the ") + doe::model_order_name(order) +
                          " model cannot be estimated from these runs: " + e.what());
      continue;
    }
    out.order = order;
    fitted = true;
    if (order != doe::ModelOrder::quadratic) {
      out.notes.push_back(std::string("the runs left cannot estimate the quadratic model; the ") +
                          doe::model_order_name(order) + " model is fitted instead");
    }
    if (c.surface.reduce) {
      doe::ReductionOptions ro;
      ro.alpha = c.surface.reduce_alpha;
      out.reduction = doe::reduce_backward(spec, x, y, {}, ro);
    }
    break;
  }
  if (!fitted) {
    throw ResultError("only " + std::to_string(n) + " of " + std::to_string(records.size()) +
                      " response-surface points succeeded (failed: " + failed_list(records) +
                      "): too few for any model of " + std::to_string(k) + " factors");
  }
  const doe::Analysis& model = out.final_model();
  const double extreme = surface_extreme(c, k);
  out.target.target = c.target.angle;
  out.target.tolerance = c.target.tolerance;
  out.target.max_solutions = c.target.solutions;
  out.target.seed = c.target.seed;
  out.target.lower = Eigen::VectorXd::Constant(k, -extreme);
  out.target.upper = Eigen::VectorXd::Constant(k, extreme);
  const doe::ModelSpec& spec = model.fit.spec;
  const Eigen::VectorXd b = model.fit.ls.coefficients;
  auto f = [&](const Eigen::VectorXd& p) { return doe::predict(spec, b, p.transpose()); };
  out.search = doe::solve_for_target(f, out.target);
  out.reached = !out.search.solutions.empty();
  out.chosen = out.reached ? out.search.solutions.front().coded : out.search.closest.coded;
  out.predicted = f(out.chosen);
  if (!out.reached) {
    out.notes.push_back("no setting inside the design's range predicts " +
                        format_value(c.target.angle) +
                        " deg; the confirmation runs the closest "
                        "prediction, " +
                        format_value(std::round(out.predicted * 100) / 100) + " deg");
  }
  return out;
}

}  // namespace clod::calibrate
