// Polynomial model terms on named factors.
//
// A term is a monomial prod_j x_j^(e_j) in the coded factors, stored as the
// exponent vector e (one entry per factor). The intercept (all e_j = 0) is
// implicit in every model and is not listed in ModelSpec::terms.
//
// Names: factors joined by '*', an exponent above 1 written '^e':
//   X2, X2*X3, X2^2, X2^2*X3. The factor names are the table's column names.
//
// Model orders for k factors (terms in this order, which is Design-Expert's):
//   linear       x_1 .. x_k                                   (k terms)
//   interaction  + x_i x_j for i < j                          (+ k(k-1)/2)
//   quadratic    + x_1^2 .. x_k^2                             (+ k)
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace clod::doe {

struct Term {
  std::vector<int> powers;

  int degree() const;
  bool operator==(const Term& other) const { return powers == other.powers; }
};

enum class ModelOrder { linear, interaction, quadratic };

// "linear", "interaction" (also "2fi"), "quadratic"; throws otherwise.
ModelOrder parse_model_order(const std::string& text);
const char* model_order_name(ModelOrder order);

struct ModelSpec {
  std::vector<std::string> factors;
  std::vector<Term> terms;  // without the intercept

  int parameter_count() const { return static_cast<int>(terms.size()) + 1; }
};

ModelSpec make_model(const std::vector<std::string>& factors, ModelOrder order);

std::string term_name(const Term& term, const std::vector<std::string>& factors);
std::vector<std::string> term_names(const ModelSpec& spec);

// Parses a term name (inverse of term_name); throws on unknown factors.
Term parse_term(const std::string& name, const std::vector<std::string>& factors);

// Value of the monomial at a point (one coded value per factor).
double term_value(const Term& term, const Eigen::Ref<const Eigen::RowVectorXd>& x);

// Model matrix: column 0 is the intercept (all ones), column 1 + t term t.
Eigen::MatrixXd model_matrix(const ModelSpec& spec, const Eigen::MatrixXd& x);

// True if `parent` contains `child` as a proper factor (e.g. X2*X3 contains
// X2, X2^2 contains X2): child.powers <= parent.powers elementwise, and they
// differ. Used for model hierarchy.
bool contains(const Term& parent, const Term& child);

// Removes the term at `index`.
ModelSpec without_term(const ModelSpec& spec, std::size_t index);

}  // namespace clod::doe
