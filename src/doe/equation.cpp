#include "doe/equation.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <tuple>

#include "doe/error.hpp"

namespace clod::doe {
namespace {

using PolyMap = std::map<std::vector<int>, double>;

// Ordering key: degree, highest single power, then the factor indices.
bool monomial_less(const std::vector<int>& a, const std::vector<int>& b) {
  auto key = [](const std::vector<int>& p) {
    int degree = 0;
    int top = 0;
    std::vector<int> idx;
    for (std::size_t j = 0; j < p.size(); ++j) {
      degree += p[j];
      top = std::max(top, p[j]);
      for (int e = 0; e < p[j]; ++e) idx.push_back(static_cast<int>(j));
    }
    return std::make_tuple(degree, top, idx);
  };
  return key(a) < key(b);
}

Polynomial from_map(const std::vector<std::string>& variables, const PolyMap& m) {
  Polynomial out;
  out.variables = variables;
  for (const auto& [powers, c] : m) out.monomials.push_back(Monomial{powers, c});
  std::sort(out.monomials.begin(), out.monomials.end(),
            [](const Monomial& a, const Monomial& b) { return monomial_less(a.powers, b.powers); });
  return out;
}

PolyMap multiply(const PolyMap& a, const PolyMap& b) {
  PolyMap out;
  for (const auto& [pa, ca] : a) {
    for (const auto& [pb, cb] : b) {
      std::vector<int> p = pa;
      for (std::size_t j = 0; j < p.size(); ++j) p[j] += pb[j];
      out[p] += ca * cb;
    }
  }
  return out;
}

std::string format_value(double v, int decimals) {
  std::ostringstream s;
  if (decimals >= 0) {
    s << std::fixed << std::setprecision(decimals) << v;
  } else {
    s << std::setprecision(6) << v;
  }
  return s.str();
}

}  // namespace

Polynomial coded_polynomial(const ModelSpec& spec, const Eigen::VectorXd& coefficients) {
  if (coefficients.size() != spec.parameter_count()) {
    throw Error("equation: number of coefficients differs from the model");
  }
  PolyMap m;
  m[std::vector<int>(spec.factors.size(), 0)] += coefficients[0];
  for (std::size_t t = 0; t < spec.terms.size(); ++t) {
    m[spec.terms[t].powers] += coefficients[static_cast<Eigen::Index>(t) + 1];
  }
  return from_map(spec.factors, m);
}

Polynomial actual_polynomial(const ModelSpec& spec, const Eigen::VectorXd& coefficients,
                             const std::vector<FactorLevels>& levels) {
  if (levels.size() != spec.factors.size()) {
    throw Error("equation: one level definition per factor is needed");
  }
  if (coefficients.size() != spec.parameter_count()) {
    throw Error("equation: number of coefficients differs from the model");
  }
  const std::size_t k = spec.factors.size();
  const std::vector<int> zero(k, 0);
  // x_j = (A_j - c_j) / s_j as a polynomial in A.
  std::vector<PolyMap> coded_factor(k);
  for (std::size_t j = 0; j < k; ++j) {
    std::vector<int> unit = zero;
    unit[j] = 1;
    coded_factor[j][unit] = 1.0 / levels[j].step;
    coded_factor[j][zero] = -levels[j].centre / levels[j].step;
  }
  PolyMap total;
  total[zero] += coefficients[0];
  for (std::size_t t = 0; t < spec.terms.size(); ++t) {
    PolyMap m;
    m[zero] = coefficients[static_cast<Eigen::Index>(t) + 1];
    for (std::size_t j = 0; j < k; ++j) {
      for (int e = 0; e < spec.terms[t].powers[j]; ++e) m = multiply(m, coded_factor[j]);
    }
    for (const auto& [p, c] : m) total[p] += c;
  }
  std::vector<std::string> names;
  for (const auto& l : levels) names.push_back(l.name);
  return from_map(names, total);
}

double evaluate(const Polynomial& poly, const Eigen::VectorXd& x) {
  double v = 0.0;
  for (const auto& m : poly.monomials) {
    double term = m.coefficient;
    for (std::size_t j = 0; j < m.powers.size(); ++j) {
      term *= std::pow(x[static_cast<Eigen::Index>(j)], m.powers[j]);
    }
    v += term;
  }
  return v;
}

std::string format_equation(const Polynomial& poly, const std::string& response, int decimals) {
  std::ostringstream s;
  s << response << " =";
  bool first = true;
  for (const auto& m : poly.monomials) {
    const bool constant =
        std::all_of(m.powers.begin(), m.powers.end(), [](int p) { return p == 0; });
    const double c = m.coefficient;
    if (first) {
      s << ' ' << (c < 0 ? "-" : "") << format_value(std::fabs(c), decimals);
    } else {
      s << (c < 0 ? " - " : " + ") << format_value(std::fabs(c), decimals);
    }
    if (!constant) s << '*' << term_name(Term{m.powers}, poly.variables);
    first = false;
  }
  if (first) s << " 0";
  return s.str();
}

}  // namespace clod::doe
