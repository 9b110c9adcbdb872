// Rigid-body dynamics of the planar two-link arm (Lagrange, paper eq. 2 with
// the Lc1 -> Lc2 typo of the coupling terms corrected; see docs/model.md).
//
//   A(q) = [ alpha + 2 beta cos q2   delta + beta cos q2 ]
//          [ delta + beta cos q2     delta               ]
//   alpha = m1 Lc1^2 + I1 + m2 (L1^2 + Lc2^2) + I2,  beta = m2 L1 Lc2,
//   delta = m2 Lc2^2 + I2,  h = beta sin q2,
//   c(q, dq) = C(q, dq) dq = [ -h (2 dq1 dq2 + dq2^2),  h dq1^2 ].
#pragma once

#include "flextune/robot.hpp"
#include "flextune/types.hpp"

namespace flextune {

/// The three inertial constants that fully describe A(q) and c(q, dq).
struct InertialConstants {
  double alpha_kg_m2 = 0;  ///< a11 at cos q2 = 0 (kg m^2)
  double beta_kg_m2 = 0;   ///< coupling m2 L1 Lc2 (kg m^2)
  double delta_kg_m2 = 0;  ///< a22 (kg m^2)
};

/// Inertial constants of a parameter set. `scale` multiplies every mass and
/// inertia (1 + inertia error); `coupling_com_distance_m`, when positive,
/// replaces Lc2 in the coupling terms only (the paper's printed eq. 2 uses Lc1
/// there; the physics uses Lc2). Throws ValidationError ("robot.joints") for
/// a robot of other than two joints.
InertialConstants inertial_constants(const RobotParameters& robot, double scale = 1.0,
                                     double coupling_com_distance_m = 0.0);

/// Inertia matrix A(q2) (kg m^2); symmetric positive definite.
Mat2 mass_matrix(const InertialConstants& c, double q2_rad);

/// dA/dq2 (kg m^2 / rad).
Mat2 mass_matrix_derivative_q2(const InertialConstants& c, double q2_rad);

/// Coriolis/centrifugal matrix C(q, dq) such that c = C dq and dA/dt - 2C is skew.
Mat2 coriolis_matrix(const InertialConstants& c, double q2_rad, const Vec2& dq);

/// Coriolis/centrifugal torque c(q, dq) = C(q, dq) dq (N m).
Vec2 coriolis_torque(const InertialConstants& c, double q2_rad, const Vec2& dq);

/// d c / d dq (N m s/rad): Jacobian of the Coriolis torque in the velocities.
Mat2 coriolis_torque_velocity_jacobian(const InertialConstants& c, double q2_rad, const Vec2& dq);

/// d c / d q2 (N m / rad).
Vec2 coriolis_torque_derivative_q2(const InertialConstants& c, double q2_rad, const Vec2& dq);

/// The same terms from a precomputed h = beta sin q2 (kg m^2), for inner
/// loops that would otherwise evaluate the sine again and again.
Vec2 coriolis_torque_from_h(double h, const Vec2& dq);
Mat2 coriolis_torque_velocity_jacobian_from_h(double h, const Vec2& dq);

/// Kinetic energy of the links, 1/2 dq' A dq (J).
double link_kinetic_energy(const InertialConstants& c, double q2_rad, const Vec2& dq);

/// Motor-side friction Fs sign(dq) + Fv dq (N m), per joint, for any joint count. `sign_velocity_scale` > 0
/// replaces sign(v) by tanh(v / scale); 0 gives the exact sign with sign(0) = 0.
JointVector friction_torque(const JointVector& dry_N_m, const JointVector& viscous_N_m_s, const JointVector& dq,
                            double sign_velocity_scale = 0.0);

/// d(friction)/d dq (N m s/rad); the exact sign's jump at 0 is left out.
JointMatrix friction_torque_velocity_jacobian(const JointVector& dry_N_m, const JointVector& viscous_N_m_s,
                                              const JointVector& dq, double sign_velocity_scale = 0.0);

/// sign(v) (exact, with sign(0) = 0) or tanh(v / scale) when scale > 0.
double friction_sign(double v, double scale);

}  // namespace flextune
