#include "flextune/identification/least_squares.hpp"

#include <algorithm>
#include <cmath>

#include "flextune/errors.hpp"

namespace flextune::identification {

ResidualStatistics residual_statistics(std::span<const double> r) {
  ResidualStatistics s;
  s.count = r.size();
  if (r.empty()) return s;
  double sum = 0, sum_abs = 0, sum2 = 0;
  for (const double v : r) {
    sum += v;
    sum_abs += std::abs(v);
    sum2 += v * v;
    s.max_abs = std::max(s.max_abs, std::abs(v));
  }
  const double n = static_cast<double>(r.size());
  s.mean = sum / n;
  s.mean_abs = sum_abs / n;
  s.rms = std::sqrt(sum2 / n);
  if (r.size() > 1) {
    double d2 = 0;
    for (const double v : r) d2 += (v - s.mean) * (v - s.mean);
    s.standard_deviation = std::sqrt(d2 / (n - 1));
  }
  return s;
}

LinearLeastSquares solve_linear_least_squares(const Eigen::MatrixXd& w, const Eigen::VectorXd& y,
                                              const std::vector<std::string>& names, const std::string& field) {
  const auto m = w.rows();
  const auto n = w.cols();
  if (m < n + 1) {
    throw ValidationError(field, std::to_string(m) + " equations",
                          "at least " + std::to_string(n + 1) + " are needed for " + std::to_string(n) +
                              " parameters and their standard deviations");
  }
  // Columns are scaled to unit norm first so that the rank test does not
  // depend on the parameters' units.
  Eigen::VectorXd scale(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double norm = w.col(j).norm();
    if (!(norm > 0) || !std::isfinite(norm)) {
      throw ValidationError(field, names[static_cast<size_t>(j)],
                            "this parameter is not excited by the data (its regressor column is zero)");
    }
    scale(j) = 1.0 / norm;
  }
  const Eigen::MatrixXd ws = w * scale.asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(ws, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  if (!(s(n - 1) > 1e-10 * s(0))) {
    throw ValidationError(field, "condition number " + format_number(s(0) / s(n - 1)),
                          "the data do not excite the parameters separately (rank deficient regressor); "
                          "move each joint, at several speeds and accelerations");
  }
  LinearLeastSquares r;
  const Eigen::VectorXd xs = svd.solve(y);
  r.x = scale.asDiagonal() * xs;
  const Eigen::MatrixXd vs = svd.matrixV() * s.cwiseInverse().asDiagonal();
  r.normal_inverse = scale.asDiagonal() * (vs * vs.transpose()) * scale.asDiagonal();
  r.condition_number = s(0) / s(n - 1);
  use_residuals(r, y - w * r.x);
  return r;
}

void use_residuals(LinearLeastSquares& fit, Eigen::VectorXd residuals) {
  const auto m = residuals.size();
  const auto n = fit.x.size();
  fit.residuals = std::move(residuals);
  fit.sigma2 = fit.residuals.squaredNorm() / static_cast<double>(m - n);
  fit.covariance = fit.sigma2 * fit.normal_inverse;
}

Eigen::MatrixXd covariance_from_jacobian(const Eigen::MatrixXd& jacobian, double sum_of_squares) {
  const auto m = jacobian.rows();
  const auto n = jacobian.cols();
  const double sigma2 = m > n ? sum_of_squares / static_cast<double>(m - n) : 0.0;
  const Eigen::MatrixXd jtj = jacobian.transpose() * jacobian;
  return sigma2 * jtj.completeOrthogonalDecomposition().pseudoInverse();
}

}  // namespace flextune::identification
