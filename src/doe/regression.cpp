#include "doe/regression.hpp"

#include <sstream>

#include <Eigen/QR>

#include "doe/error.hpp"

namespace clod::doe {

LeastSquares least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                           const std::vector<std::string>& column_names) {
  const Eigen::Index n = x.rows();
  const Eigen::Index p = x.cols();
  if (y.size() != n) throw Error("least squares: response length differs from the number of runs");
  if (n < p) {
    std::ostringstream msg;
    msg << "the model has " << p << " coefficients but there are only " << n
        << " runs; use more runs or a smaller model (fewer terms)";
    throw Error(msg.str());
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  qr.setThreshold(1e-10);
  if (qr.rank() < p) {
    std::ostringstream msg;
    msg << "the design cannot estimate every term of the model: ";
    const auto& perm = qr.colsPermutation().indices();
    for (Eigen::Index i = qr.rank(); i < p; ++i) {
      const auto col = static_cast<std::size_t>(perm[i]);
      msg << (i > qr.rank() ? ", " : "") << "'"
          << (col < column_names.size() ? column_names[col] : std::to_string(col)) << "'";
    }
    msg << (p - qr.rank() > 1 ? " are" : " is")
        << " aliased with other terms; remove aliased terms or use a design that supports the "
           "model";
    throw Error(msg.str());
  }
  LeastSquares out;
  out.coefficients = qr.solve(y);
  out.fitted = x * out.coefficients;
  out.residuals = y - out.fitted;
  out.sse = out.residuals.squaredNorm();
  const Eigen::MatrixXd q1 = qr.householderQ() * Eigen::MatrixXd::Identity(n, p);
  out.leverage = q1.rowwise().squaredNorm();
  // (X'X)^-1 = P R^-1 R^-T P'
  const Eigen::MatrixXd r = qr.matrixR().topLeftCorner(p, p);
  const Eigen::MatrixXd r_inv =
      r.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  const Eigen::MatrixXd inv_permuted = r_inv * r_inv.transpose();
  const auto& perm = qr.colsPermutation().indices();
  out.xtx_inverse.resize(p, p);
  for (Eigen::Index i = 0; i < p; ++i) {
    for (Eigen::Index j = 0; j < p; ++j) out.xtx_inverse(perm[i], perm[j]) = inv_permuted(i, j);
  }
  return out;
}

ModelFit fit_model(const ModelSpec& spec, const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  std::vector<std::string> names{"intercept"};
  for (const auto& n : term_names(spec)) names.push_back(n);
  return ModelFit{spec, least_squares(model_matrix(spec, x), y, names)};
}

double predict(const ModelSpec& spec, const Eigen::VectorXd& coefficients,
               const Eigen::Ref<const Eigen::RowVectorXd>& x) {
  double v = coefficients[0];
  for (std::size_t t = 0; t < spec.terms.size(); ++t) {
    v += coefficients[static_cast<Eigen::Index>(t) + 1] * term_value(spec.terms[t], x);
  }
  return v;
}

}  // namespace clod::doe
