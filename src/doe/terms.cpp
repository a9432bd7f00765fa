#include "doe/terms.hpp"

#include <sstream>

#include "doe/error.hpp"

namespace clod::doe {

int Term::degree() const {
  int d = 0;
  for (int p : powers) d += p;
  return d;
}

ModelOrder parse_model_order(const std::string& text) {
  if (text == "linear") return ModelOrder::linear;
  if (text == "interaction" || text == "2fi") return ModelOrder::interaction;
  if (text == "quadratic") return ModelOrder::quadratic;
  throw Error("model '" + text + "': use linear, interaction or quadratic");
}

const char* model_order_name(ModelOrder order) {
  switch (order) {
    case ModelOrder::linear:
      return "linear";
    case ModelOrder::interaction:
      return "interaction";
    case ModelOrder::quadratic:
      return "quadratic";
  }
  return "?";
}

ModelSpec make_model(const std::vector<std::string>& factors, ModelOrder order) {
  if (factors.empty()) throw Error("model: no factors given");
  const std::size_t k = factors.size();
  ModelSpec spec;
  spec.factors = factors;
  for (std::size_t i = 0; i < k; ++i) {
    Term t{std::vector<int>(k, 0)};
    t.powers[i] = 1;
    spec.terms.push_back(t);
  }
  if (order == ModelOrder::interaction || order == ModelOrder::quadratic) {
    for (std::size_t i = 0; i < k; ++i) {
      for (std::size_t j = i + 1; j < k; ++j) {
        Term t{std::vector<int>(k, 0)};
        t.powers[i] = 1;
        t.powers[j] = 1;
        spec.terms.push_back(t);
      }
    }
  }
  if (order == ModelOrder::quadratic) {
    for (std::size_t i = 0; i < k; ++i) {
      Term t{std::vector<int>(k, 0)};
      t.powers[i] = 2;
      spec.terms.push_back(t);
    }
  }
  return spec;
}

std::string term_name(const Term& term, const std::vector<std::string>& factors) {
  std::string out;
  for (std::size_t j = 0; j < term.powers.size(); ++j) {
    if (term.powers[j] == 0) continue;
    if (!out.empty()) out += '*';
    out += factors[j];
    if (term.powers[j] > 1) out += '^' + std::to_string(term.powers[j]);
  }
  return out.empty() ? "1" : out;
}

std::vector<std::string> term_names(const ModelSpec& spec) {
  std::vector<std::string> out;
  for (const auto& t : spec.terms) out.push_back(term_name(t, spec.factors));
  return out;
}

Term parse_term(const std::string& name, const std::vector<std::string>& factors) {
  Term t{std::vector<int>(factors.size(), 0)};
  if (name == "1") return t;
  std::size_t start = 0;
  while (start <= name.size()) {
    std::size_t end = name.find('*', start);
    if (end == std::string::npos) end = name.size();
    std::string part = name.substr(start, end - start);
    int power = 1;
    const auto caret = part.find('^');
    if (caret != std::string::npos) {
      try {
        power = std::stoi(part.substr(caret + 1));
      } catch (const std::exception&) {
        power = 0;
      }
      part = part.substr(0, caret);
      if (power < 1) throw Error("term '" + name + "': bad exponent");
    }
    bool found = false;
    for (std::size_t j = 0; j < factors.size(); ++j) {
      if (factors[j] == part) {
        t.powers[j] += power;
        found = true;
      }
    }
    if (!found) throw Error("term '" + name + "': '" + part + "' is not a factor of the model");
    start = end + 1;
  }
  return t;
}

double term_value(const Term& term, const Eigen::Ref<const Eigen::RowVectorXd>& x) {
  double v = 1.0;
  for (std::size_t j = 0; j < term.powers.size(); ++j) {
    for (int p = 0; p < term.powers[j]; ++p) v *= x[static_cast<Eigen::Index>(j)];
  }
  return v;
}

Eigen::MatrixXd model_matrix(const ModelSpec& spec, const Eigen::MatrixXd& x) {
  if (static_cast<std::size_t>(x.cols()) != spec.factors.size()) {
    std::ostringstream msg;
    msg << "model matrix: the data have " << x.cols() << " factor columns, the model "
        << spec.factors.size();
    throw Error(msg.str());
  }
  Eigen::MatrixXd m(x.rows(), spec.parameter_count());
  m.col(0).setOnes();
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    for (std::size_t t = 0; t < spec.terms.size(); ++t) {
      m(i, static_cast<Eigen::Index>(t) + 1) = term_value(spec.terms[t], x.row(i));
    }
  }
  return m;
}

bool contains(const Term& parent, const Term& child) {
  if (parent.powers.size() != child.powers.size() || parent == child) return false;
  for (std::size_t j = 0; j < parent.powers.size(); ++j) {
    if (child.powers[j] > parent.powers[j]) return false;
  }
  return child.degree() > 0;
}

ModelSpec without_term(const ModelSpec& spec, std::size_t index) {
  ModelSpec out = spec;
  out.terms.erase(out.terms.begin() + static_cast<std::ptrdiff_t>(index));
  return out;
}

}  // namespace clod::doe
