#include "flextune/modal.hpp"

#include <algorithm>
#include <cmath>

namespace flextune {

namespace {

/// K v = w^2 A v for any symmetric K (N m/rad); a mode whose w^2 is negative
/// (a pose that gravity turns over) at 0 Hz.
ArmModes modes_of(const JointMatrix& a, const JointMatrix& stiffness) {
  // Generalised symmetric eigenproblem K v = w^2 A v.
  Eigen::GeneralizedSelfAdjointEigenSolver<JointMatrix> solver(stiffness, a);
  const auto n = stiffness.rows();
  ArmModes modes{JointVector(n), JointMatrix(n, n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const double w2 = std::max(0.0, solver.eigenvalues()(i));
    modes.frequencies_Hz(i) = std::sqrt(w2) / (2 * kPi);
    modes.mode_shapes.col(i) = solver.eigenvectors().col(i).normalized();
  }
  return modes;
}

}  // namespace

ArmModes locked_motor_modes(const JointMatrix& a, const JointVector& stiffness) {
  return modes_of(a, JointMatrix(stiffness.asDiagonal()));
}

JointMatrix gravity_stiffness(const ArmModel& arm, const JointVector& pose_rad) {
  // At rest c(q, 0) = g(q), so dc/dq there is dg/dq; symmetrised, since
  // dg/dq is the Hessian of the potential (the arm's dc/dq may be differences).
  const JointMatrix d = arm.bias_torque_position_jacobian(pose_rad, JointVector::Zero(pose_rad.size()));
  return (d + d.transpose()) / 2;
}

ArmModes locked_motor_modes(const ArmModel& arm, const JointVector& stiffness, const JointVector& pose_rad) {
  return modes_of(arm.mass_matrix(pose_rad), JointMatrix(stiffness.asDiagonal()) + gravity_stiffness(arm, pose_rad));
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
