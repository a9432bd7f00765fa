#include "doe/screening.hpp"

#include "doe/error.hpp"

namespace clod::doe {

Screening analyze_screening(const std::vector<std::string>& factors,
                            const std::vector<std::string>& dummies,
                            const Eigen::MatrixXd& x_factors, const Eigen::MatrixXd& x_dummies,
                            const Eigen::VectorXd& y, SumOfSquares ss) {
  if (x_factors.rows() != y.size() || x_dummies.rows() != y.size()) {
    throw Error("screening: factor, dummy and response columns differ in length");
  }
  if (static_cast<std::size_t>(x_factors.cols()) != factors.size() ||
      static_cast<std::size_t>(x_dummies.cols()) != dummies.size()) {
    throw Error("screening: number of names differs from number of columns");
  }
  const Eigen::Index n = y.size();
  Eigen::MatrixXd all(n, x_factors.cols() + x_dummies.cols());
  all << x_factors, x_dummies;
  std::vector<std::string> all_names = factors;
  all_names.insert(all_names.end(), dummies.begin(), dummies.end());

  Screening out;
  AnovaOptions options;
  options.ss = ss;
  options.replicate_settings = all;
  out.analysis = analyze(make_model(factors, ModelOrder::linear), x_factors, y, options);

  // Effects and SS of every column from the main-effects model of all columns.
  const Analysis full = analyze(make_model(all_names, ModelOrder::linear), all, y, options);
  const double sst = full.total.ss;
  for (std::size_t j = 0; j < all_names.size(); ++j) {
    MainEffect e;
    e.factor = all_names[j];
    e.dummy = j >= factors.size();
    e.coefficient = full.fit.ls.coefficients[static_cast<Eigen::Index>(j) + 1];
    e.effect = 2.0 * e.coefficient;
    e.ss = full.terms[j].ss;
    e.percent_contribution = sst > 0.0 ? 100.0 * e.ss / sst : 0.0;
    out.effects.push_back(e);
  }
  out.dummy_error.source = "Dummy factors";
  for (std::size_t j = factors.size(); j < all_names.size(); ++j) {
    out.dummy_error.ss += full.terms[j].ss;
    out.dummy_error.df += 1;
  }
  out.dummy_error.ms = out.dummy_error.df > 0 ? out.dummy_error.ss / out.dummy_error.df : 0.0;
  return out;
}

}  // namespace clod::doe
