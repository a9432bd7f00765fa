#include "doe/json_report.hpp"

#include "doe/error.hpp"

namespace clod::doe {
namespace {

nlohmann::ordered_json row_json(const AnovaRow& r) {
  nlohmann::ordered_json j;
  j["ss"] = r.ss;
  j["df"] = r.df;
  if (r.f) j["f"] = *r.f;
  if (r.p) j["p"] = *r.p;
  return j;
}

}  // namespace

nlohmann::ordered_json analysis_json(const Analysis& a, const std::vector<FactorLevels>& levels,
                                     const std::vector<TargetSolution>* solutions) {
  const auto& spec = a.fit.spec;
  if (levels.size() != spec.factors.size()) {
    throw Error("analysis JSON: one level definition per factor is needed");
  }
  nlohmann::ordered_json j;
  j["terms"] = nlohmann::ordered_json::array();
  for (const auto& r : a.terms) {
    nlohmann::ordered_json t;
    t["term"] = r.source;
    t["ss"] = r.ss;
    t["df"] = r.df;
    t["ms"] = r.ms;
    if (r.f) t["f"] = *r.f;
    if (r.p) t["p"] = *r.p;
    j["terms"].push_back(t);
  }
  j["model"] = row_json(a.model);
  j["residual"] = row_json(a.residual);
  j["lack_of_fit"] = a.lack_of_fit ? row_json(*a.lack_of_fit) : nlohmann::ordered_json();
  j["pure_error"] = a.pure_error ? row_json(*a.pure_error) : nlohmann::ordered_json();
  j["r2"] = a.r2;
  j["r2_adjusted"] = a.r2_adjusted;
  j["r2_predicted"] =
      a.r2_predicted ? nlohmann::ordered_json(*a.r2_predicted) : nlohmann::ordered_json();
  nlohmann::ordered_json c = nlohmann::ordered_json::object();
  const auto names = term_names(spec);
  c["1"] = a.fit.ls.coefficients[0];
  for (std::size_t t = 0; t < names.size(); ++t) {
    c[names[t]] = a.fit.ls.coefficients[static_cast<Eigen::Index>(t) + 1];
  }
  j["coefficients"] = c;
  if (solutions) {
    j["solutions"] = nlohmann::ordered_json::array();
    for (const auto& s : *solutions) {
      nlohmann::ordered_json sj;
      nlohmann::ordered_json coded = nlohmann::ordered_json::object();
      nlohmann::ordered_json actual = nlohmann::ordered_json::object();
      for (std::size_t f = 0; f < spec.factors.size(); ++f) {
        const double x = s.coded[static_cast<Eigen::Index>(f)];
        coded[spec.factors[f]] = x;
        actual[spec.factors[f]] = levels[f].to_actual(x);
      }
      sj["coded"] = coded;
      sj["actual"] = actual;
      sj["predicted"] = s.predicted;
      j["solutions"].push_back(sj);
    }
  }
  return j;
}

}  // namespace clod::doe
