#include "flextune/modal.hpp"

#include <algorithm>
#include <cmath>

namespace flextune {

ModalResult natural_frequencies(const InertialConstants& inertia, const Vec2& stiffness, double q2) {
  // Generalised symmetric eigenproblem K v = w^2 A v.
  const Mat2 a = mass_matrix(inertia, q2);
  const Mat2 k = stiffness.asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat2> solver(k, a);
  ModalResult r;
  for (int i = 0; i < 2; ++i) {
    const double w2 = std::max(0.0, solver.eigenvalues()(i));
    r.frequencies_Hz[static_cast<size_t>(i)] = std::sqrt(w2) / (2 * kPi);
    r.mode_shapes[static_cast<size_t>(i)] = solver.eigenvectors().col(i).normalized();
  }
  return r;
}

double damping_from_ratio(double zeta, double stiffness, double inertia) {
  return 2 * zeta * std::sqrt(stiffness * inertia);
}

}  // namespace flextune
