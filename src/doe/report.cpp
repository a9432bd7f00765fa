#include "doe/report.hpp"

#include <cmath>

#include "doe/distributions.hpp"

namespace clod::doe {
namespace {

std::vector<std::string> anova_row(const AnovaRow& r, bool stars) {
  return {r.source,
          format_fixed(r.ss),
          std::to_string(r.df),
          r.df > 0 ? format_fixed(r.ms) : "",
          r.f ? format_fixed(*r.f) : "",
          r.p ? format_p(*r.p) : "",
          (stars && r.p) ? significance_stars(*r.p) : ""};
}

}  // namespace

TextTable anova_table(const Analysis& a) {
  TextTable t;
  t.header = {"Source",  "Sum of Squares", "df",          "Mean Square",
              "F-value", "p-value",        "Significance"};
  t.rows.push_back(anova_row(a.model, true));
  for (const auto& r : a.terms) t.rows.push_back(anova_row(r, true));
  t.rows.push_back(anova_row(a.residual, false));
  if (a.lack_of_fit) t.rows.push_back(anova_row(*a.lack_of_fit, false));
  if (a.pure_error) t.rows.push_back(anova_row(*a.pure_error, false));
  auto total = anova_row(a.total, false);
  total[3].clear();
  t.rows.push_back(total);
  return t;
}

TextTable fit_statistics_table(const Analysis& a) {
  TextTable t;
  t.header = {"Statistic", "Value"};
  t.rows.push_back({"Std. Dev.", format_fixed(a.std_dev)});
  t.rows.push_back({"Mean", format_fixed(a.mean)});
  t.rows.push_back({"C.V. %", format_fixed(a.cv_percent, 2)});
  t.rows.push_back({"R²", format_fixed(a.r2)});
  t.rows.push_back({"Adjusted R²", format_fixed(a.r2_adjusted)});
  t.rows.push_back({"Predicted R²", a.r2_predicted ? format_fixed(*a.r2_predicted) : "n/a"});
  t.rows.push_back({"PRESS", a.press ? format_fixed(*a.press) : "n/a"});
  return t;
}

TextTable coefficient_table(const Analysis& a) {
  TextTable t;
  t.header = {"Term", "Coefficient (coded)", "Std. Error", "t", "p-value"};
  const auto names = term_names(a.fit.spec);
  const auto& b = a.fit.ls.coefficients;
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    const std::string name = i == 0 ? "Intercept" : names[static_cast<std::size_t>(i) - 1];
    const double se = a.std_errors[i];
    std::string ts;
    std::string ps;
    if (a.residual.df > 0 && se > 0.0) {
      const double tv = b[i] / se;
      ts = format_fixed(tv);
      ps = format_p(t_two_sided(tv, a.residual.df));
    }
    t.rows.push_back({name, format_fixed(b[i]), a.residual.df > 0 ? format_fixed(se) : "", ts, ps});
  }
  return t;
}

TextTable effects_table(const Screening& s) {
  TextTable t;
  t.header = {"Factor", "Coefficient", "Effect", "Sum of Squares", "% Contribution", "Role"};
  for (const auto& e : s.effects) {
    t.rows.push_back({e.factor, format_fixed(e.coefficient), format_fixed(e.effect),
                      format_fixed(e.ss), format_fixed(e.percent_contribution, 2),
                      e.dummy ? "dummy (error)" : "factor"});
  }
  return t;
}

TextTable removed_terms_table(const Reduction& r) {
  TextTable t;
  t.header = {"Order", "Removed term", "p-value when removed"};
  for (std::size_t i = 0; i < r.removed.size(); ++i) {
    t.rows.push_back({std::to_string(i + 1), r.removed[i].term, format_p(r.removed[i].p)});
  }
  return t;
}

TextTable design_table(const Design& d, const std::vector<FactorLevels>& levels) {
  TextTable t;
  t.header.push_back("run");
  for (const auto& f : d.factors) t.header.push_back(f);
  for (const auto& l : levels) t.header.push_back(l.name + "_actual");
  for (int i = 0; i < d.runs(); ++i) {
    std::vector<std::string> row{std::to_string(i + 1)};
    for (int j = 0; j < d.factor_count(); ++j) row.push_back(format_data(d.coded(i, j)));
    for (std::size_t j = 0; j < levels.size(); ++j) {
      row.push_back(format_data(levels[j].to_actual(d.coded(i, static_cast<Eigen::Index>(j)))));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

TextTable solutions_table(const std::vector<TargetSolution>& solutions,
                          const std::vector<FactorLevels>& levels) {
  TextTable t;
  t.header.push_back("Rank");
  for (const auto& l : levels) t.header.push_back(l.name);
  for (const auto& l : levels) t.header.push_back(l.name + "_actual");
  t.header.push_back("Predicted");
  t.header.push_back("Distance from centre");
  for (std::size_t i = 0; i < solutions.size(); ++i) {
    const auto& s = solutions[i];
    std::vector<std::string> row{std::to_string(i + 1)};
    for (Eigen::Index j = 0; j < s.coded.size(); ++j) row.push_back(format_fixed(s.coded[j]));
    for (std::size_t j = 0; j < levels.size(); ++j) {
      row.push_back(format_general(levels[j].to_actual(s.coded[static_cast<Eigen::Index>(j)])));
    }
    row.push_back(format_fixed(s.predicted));
    row.push_back(format_fixed(s.distance));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace clod::doe
