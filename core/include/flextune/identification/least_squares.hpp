// Shared pieces of the least-squares fits: the statistics of a residual
// vector and the covariance of the estimates, as in the paper's method:
// sigma^2 = ||r||^2 / (m - n), cov = sigma^2 (W^T W)^-1, with W the regressor
// (linear fits) or the Jacobian of the residuals at the solution (non-linear).
#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace flextune::identification {

/// One identified parameter with its standard deviation, in SI units.
struct Estimate {
  std::string name;  ///< e.g. "L1_m", "alpha_kg_m2"
  double value = 0;
  double sigma = 0;  ///< standard deviation from cov = sigma^2 (W^T W)^-1
};

/// Mean, standard deviation, mean absolute value, RMS and largest absolute
/// value of a set of residuals (same unit as the residuals).
struct ResidualStatistics {
  size_t count = 0;
  double mean = 0;
  double standard_deviation = 0;  ///< sample standard deviation (n - 1)
  double mean_abs = 0;
  double rms = 0;
  double max_abs = 0;
};

ResidualStatistics residual_statistics(std::span<const double> residuals);

/// The solution of min ||W x - y|| with its covariance.
struct LinearLeastSquares {
  Eigen::VectorXd x;
  Eigen::MatrixXd covariance;  ///< sigma^2 (W^T W)^-1
  Eigen::MatrixXd normal_inverse;  ///< (W^T W)^-1: the covariance per unit sigma^2
  Eigen::VectorXd residuals;   ///< y - W x
  double sigma2 = 0;           ///< ||r||^2 / (m - n)
  double condition_number = 0; ///< of W with unit-norm columns (ratio of extreme singular values)
};

/// Solves by SVD. Throws ValidationError naming `field` when W has fewer
/// rows than columns plus one, or is rank deficient (relative singular value
/// below 1e-10): the data do not excite every parameter in `names`.
LinearLeastSquares solve_linear_least_squares(const Eigen::MatrixXd& w, const Eigen::VectorXd& y,
                                              const std::vector<std::string>& names, const std::string& field);

/// Sets `residuals`, sigma^2 = ||r||^2 / (m - n) and the covariance from
/// other residuals than y - W x: those of the unfiltered torques against an
/// unfiltered model, when y and W are low-pass filtered (see
/// dynamic_identification.hpp). `residuals` has one entry per row of W.
void use_residuals(LinearLeastSquares& fit, Eigen::VectorXd residuals);

/// sigma^2 (J^T J)^-1 for a Jacobian J of m residuals in n parameters.
Eigen::MatrixXd covariance_from_jacobian(const Eigen::MatrixXd& jacobian, double sum_of_squares);

}  // namespace flextune::identification
