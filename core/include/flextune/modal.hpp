// Modal analysis of the linearised flexible-joint arm with the motors locked
// (paper eq. 4): det(K - A(q2) w^2) = 0.
#pragma once

#include <array>

#include "flextune/arm_model.hpp"
#include "flextune/dynamics.hpp"

namespace flextune {

struct ModalResult {
  std::array<double, 2> frequencies_Hz{};   ///< ascending natural frequencies (Hz)
  std::array<Vec2, 2> mode_shapes;          ///< link-angle mode shapes, unit norm
};

/// Natural frequencies at configuration q2 for stiffnesses k (N m/rad).
ModalResult natural_frequencies(const InertialConstants& inertia, const Vec2& stiffness, double q2_rad);

/// The locked-motor modes of any arm: K phi = w^2 A phi for the link inertia
/// matrix A at a pose (kg m^2) and joint stiffnesses k (N m/rad), one mode
/// per joint, ascending; mode shapes are unit-norm columns.
struct ArmModes {
  JointVector frequencies_Hz;
  JointMatrix mode_shapes;
};
ArmModes locked_motor_modes(const JointMatrix& link_inertia, const JointVector& stiffness);
/// dg/dq at a pose (N m/rad): gravity's own stiffness, which the links feel
/// beside the joints' about an equilibrium (zero for vertical axes); a
/// hanging link stiffens, a raised one softens.
JointMatrix gravity_stiffness(const ArmModel& arm, const JointVector& pose_rad);
/// The locked-motor modes at a pose of `arm` (rad, one angle per joint),
/// linearised about the equilibrium there: A(q) dq'' + (K + dg/dq) dq = 0.
/// A mode whose w^2 is negative (a pose that gravity turns over) is at 0 Hz.
ArmModes locked_motor_modes(const ArmModel& arm, const JointVector& stiffness, const JointVector& pose_rad);

/// Joint damping from a modal damping ratio: c = 2 zeta sqrt(k a) (N m s/rad),
/// with `a` the diagonal inertia the joint sees (kg m^2).
double damping_from_ratio(double zeta, double stiffness, double inertia);

}  // namespace flextune
