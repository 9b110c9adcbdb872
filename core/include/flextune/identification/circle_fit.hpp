// Least-squares circle of points in a plane (paper section 2.3): an
// algebraic fit (Kasa: linear in the centre and c = R^2 - |centre|^2) gives
// the start of a geometric fit that minimises the orthogonal distances
// sum (|p_i - centre| - R)^2 with Levenberg-Marquardt.
//
// The geometric fit uses Eigen's unsupported NonLinearOptimization module
// (MINPACK's lmder): it ships with libeigen3-dev, which FlexTune already
// needs, so no new dependency (Ceres would add a large one for 3 unknowns).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "flextune/types.hpp"

namespace flextune::identification {

struct CircleFit {
  Vec2 centre_m = Vec2::Zero();       ///< geometric fit (m)
  double radius_m = 0;                ///< geometric fit (m)
  Mat2 centre_covariance_m2 = Mat2::Zero();  ///< covariance of the centre (m^2)
  double radius_sigma_m = 0;          ///< standard deviation of the radius (m)
  Vec2 algebraic_centre_m = Vec2::Zero();  ///< the algebraic start (m)
  double algebraic_radius_m = 0;           ///< the algebraic start (m)
  std::vector<double> residuals_m;    ///< |p_i - centre| - R (m)
  double rms_residual_m = 0;          ///< (m)
  int evaluations = 0;                ///< residual evaluations of the geometric fit
};

/// Fits a circle to at least 4 points that are not all on one line.
/// `field` names the points in errors (ValidationError).
CircleFit fit_circle(std::span<const Vec2> points, const std::string& field = "points");

}  // namespace flextune::identification
