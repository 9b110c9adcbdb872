#include "flextune/modal.hpp"

#include <algorithm>
#include <cmath>

namespace flextune {

ArmModes locked_motor_modes(const JointMatrix& a, const JointVector& stiffness) {
  // Generalised symmetric eigenproblem K v = w^2 A v.
  const JointMatrix k = stiffness.asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<JointMatrix> solver(k, a);
  const auto n = stiffness.size();
  ArmModes modes{JointVector(n), JointMatrix(n, n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const double w2 = std::max(0.0, solver.eigenvalues()(i));
    modes.frequencies_Hz(i) = std::sqrt(w2) / (2 * kPi);
    modes.mode_shapes.col(i) = solver.eigenvectors().col(i).normalized();
  }
  return modes;
}

ArmModes locked_motor_modes(const ArmModel& arm, const JointVector& stiffness, const JointVector& pose_rad) {
  return locked_motor_modes(arm.mass_matrix(pose_rad), stiffness);
}

ModalResult natural_frequencies(const InertialConstants& inertia, const Vec2& stiffness, double q2) {
  const ArmModes modes = locked_motor_modes(mass_matrix(inertia, q2), stiffness);
  ModalResult r;
  for (int i = 0; i < 2; ++i) {
    r.frequencies_Hz[static_cast<size_t>(i)] = modes.frequencies_Hz(i);
    r.mode_shapes[static_cast<size_t>(i)] = modes.mode_shapes.col(i);
  }
  return r;
}

double damping_from_ratio(double zeta, double stiffness, double inertia) {
  return 2 * zeta * std::sqrt(stiffness * inertia);
}

}  // namespace flextune
