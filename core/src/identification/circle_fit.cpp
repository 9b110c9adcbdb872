#include "flextune/identification/circle_fit.hpp"

#include <cmath>

#include <unsupported/Eigen/NonLinearOptimization>

#include "flextune/errors.hpp"
#include "flextune/identification/least_squares.hpp"

namespace flextune::identification {
namespace {

/// Residuals |p_i - c| - R in x = (cx, cy, R), in the form Eigen's
/// LevenbergMarquardt expects (values(), operator(), df()).
struct CircleResiduals {
  std::span<const Vec2> points;

  [[nodiscard]] Eigen::Index values() const { return static_cast<Eigen::Index>(points.size()); }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    for (size_t i = 0; i < points.size(); ++i) {
      f(static_cast<Eigen::Index>(i)) = (points[i] - x.head<2>()).norm() - x(2);
    }
    return 0;
  }

  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& j) const {
    for (size_t i = 0; i < points.size(); ++i) {
      const Vec2 d = points[i] - x.head<2>();
      const double n = d.norm();
      const auto row = static_cast<Eigen::Index>(i);
      // A point at the centre has no direction: its distance does not move with the centre.
      j(row, 0) = n > 0 ? -d(0) / n : 0.0;
      j(row, 1) = n > 0 ? -d(1) / n : 0.0;
      j(row, 2) = -1.0;
    }
    return 0;
  }
};

}  // namespace

CircleFit fit_circle(std::span<const Vec2> points, const std::string& field) {
  if (points.size() < 4) {
    throw ValidationError(field, std::to_string(points.size()) + " points",
                          "a circle with standard deviations needs at least 4 points");
  }
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) throw ValidationError(field + "[" + std::to_string(i) + "]", "non-finite", "must be finite");
  }
  // Algebraic fit: x^2 + y^2 = 2 a x + 2 b y + c, centre (a, b), R^2 = c + a^2 + b^2.
  // Coordinates are taken from the mean point so that the system stays well scaled.
  Vec2 mean = Vec2::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  const auto m = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd w(m, 3);
  Eigen::VectorXd y(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const Vec2 p = points[static_cast<size_t>(i)] - mean;
    w.row(i) << 2 * p(0), 2 * p(1), 1.0;
    y(i) = p.squaredNorm();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(w, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::Vector3d s = svd.singularValues();
  if (!(s(2) > 1e-12 * s(0))) {
    throw ValidationError(field, std::to_string(points.size()) + " points",
                          "the points are on one line: no circle through them is defined");
  }
  const Eigen::Vector3d abc = svd.solve(y);
  CircleFit fit;
  fit.algebraic_centre_m = mean + abc.head<2>();
  fit.algebraic_radius_m = std::sqrt(std::max(0.0, abc(2) + abc.head<2>().squaredNorm()));

  // Geometric fit from the algebraic one, in coordinates about the mean point.
  std::vector<Vec2> centred(points.size());
  for (size_t i = 0; i < points.size(); ++i) centred[i] = points[i] - mean;
  CircleResiduals residuals{centred};
  Eigen::LevenbergMarquardt<CircleResiduals> lm(residuals);
  // Tolerances well below the tracker's micrometres on a 0.3 m circle.
  lm.parameters.xtol = 1e-14;
  lm.parameters.ftol = 1e-14;
  lm.parameters.maxfev = 2000;
  Eigen::VectorXd x(3);
  x << abc(0), abc(1), fit.algebraic_radius_m;
  const auto status = lm.minimize(x);
  if (status == Eigen::LevenbergMarquardtSpace::ImproperInputParameters || !x.allFinite()) {
    throw ValidationError(field, std::to_string(points.size()) + " points", "the geometric circle fit failed");
  }
  fit.centre_m = mean + x.head<2>();
  fit.radius_m = std::abs(x(2));
  fit.evaluations = static_cast<int>(lm.nfev);
  Eigen::VectorXd f(m);
  residuals(x, f);
  Eigen::MatrixXd j(m, 3);
  residuals.df(x, j);
  const Eigen::MatrixXd cov = covariance_from_jacobian(j, f.squaredNorm());
  fit.centre_covariance_m2 = cov.topLeftCorner<2, 2>();
  fit.radius_sigma_m = std::sqrt(std::max(0.0, cov(2, 2)));
  fit.residuals_m.assign(f.data(), f.data() + f.size());
  fit.rms_residual_m = std::sqrt(f.squaredNorm() / static_cast<double>(m));
  return fit;
}

}  // namespace flextune::identification
