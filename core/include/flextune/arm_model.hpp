// The seam between the engine and an arm's rigid links (issue 14 point 5):
// what the plant, the laws and the page need from the links, for any number
// of joints. Joint-space quantities are sized by the joint count; Cartesian
// positions in the base frame have their own type (Point3; z = 0 for a planar arm). Two implementations:
//  - TwoLinkPlanarArm: today's closed forms (paper eq. 1 and 2, with the
//    Lc1 -> Lc2 typo corrected; flextune/dynamics.hpp, flextune/kinematics.hpp);
//  - PlanarSerialArm: any chain of links turning about parallel vertical axes
//    (a horizontal arm, no gravity torque), from the links' Jacobians.
// For two links they agree (tests/core/test_arm_model.cpp), which checks both.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "flextune/dynamics.hpp"
#include "flextune/rigid_torque_derivatives.hpp"
#include "flextune/types.hpp"

namespace flextune {

/// The rigid links of an arm: read-only, safe to share between threads.
class ArmModel {
 public:
  virtual ~ArmModel() = default;

  [[nodiscard]] virtual int joint_count() const = 0;

  /// Inertia matrix A(q) (kg m^2): symmetric positive definite.
  [[nodiscard]] virtual JointMatrix mass_matrix(const JointVector& q_rad) const = 0;
  /// dA/dq_k (kg m^2/rad).
  [[nodiscard]] virtual JointMatrix mass_matrix_derivative(const JointVector& q_rad, int k) const = 0;
  /// Coriolis, centrifugal and gravity torques c(q, dq) = C(q, dq) dq + g(q)
  /// (N m): everything but A(q) ddq in the links' torques, so that every law's
  /// model and the plant feel gravity through one term (issue 17 point 2).
  [[nodiscard]] virtual JointVector bias_torque(const JointVector& q_rad, const JointVector& dq_rad_s) const = 0;
  /// g(q) (N m): the joint torques that hold the links at rest against
  /// gravity, the part of bias_torque at dq = 0. Zero for arms whose axes are vertical.
  [[nodiscard]] virtual JointVector gravity_torque(const JointVector& q_rad) const {
    return JointVector::Zero(q_rad.size());
  }
  /// The links' potential energy in gravity (J), from an arbitrary level: its
  /// gradient is gravity_torque.
  [[nodiscard]] virtual double potential_energy(const JointVector& /*q_rad*/) const { return 0; }
  /// dc/dq (N m/rad), gravity's dg/dq included.
  [[nodiscard]] virtual JointMatrix bias_torque_position_jacobian(const JointVector& q_rad,
                                                                  const JointVector& dq_rad_s) const = 0;
  /// dc/d(dq) (N m s/rad).
  [[nodiscard]] virtual JointMatrix bias_torque_velocity_jacobian(const JointVector& q_rad,
                                                                  const JointVector& dq_rad_s) const = 0;
  /// dc/d(dq) as the matrix of a Newton iteration needs it (N m s/rad): the
  /// laws' torque/speed loops, whose answer is their residual's root whatever
  /// the matrix that steers them there. An arm whose exact Jacobian is costly
  /// may return a close one, but always a function of (q, dq) alone, so that
  /// a right-hand side stays a function of its state (simulation.cpp's
  /// evaluate_continuous). By default the exact one.
  [[nodiscard]] virtual JointMatrix newton_bias_torque_velocity_jacobian(const JointVector& q_rad,
                                                                         const JointVector& dq_rad_s) const {
    return bias_torque_velocity_jacobian(q_rad, dq_rad_s);
  }

  /// The links' acceleration A(q)^-1 (tau - c(q, dq)) (rad/s^2) under joint
  /// torques tau (N m): the hot path of every plant right-hand side. By a
  /// Cholesky solve of A(q) unless an arm has a faster closed form.
  [[nodiscard]] virtual JointVector link_acceleration(const JointVector& q_rad, const JointVector& dq_rad_s,
                                                      const JointVector& torque_N_m) const;

  /// Tool-tip position in the base frame (m) and its Jacobian (m/rad).
  [[nodiscard]] virtual Point3 tip_position(const JointVector& q_rad) const = 0;
  [[nodiscard]] virtual TipJacobian tip_jacobian(const JointVector& q_rad) const = 0;
  /// A point on each joint's axis, from the first, then the tip, in the base
  /// frame (m): what the page's top and side views draw.
  [[nodiscard]] virtual std::vector<Point3> joint_positions(const JointVector& q_rad) const = 0;
  /// Whether the tip can leave the base's x-y plane: false for arms whose
  /// joint axes are all vertical (the tip's z is then constant), so that
  /// their results need no z column.
  [[nodiscard]] virtual bool spatial() const { return false; }

  /// The rigid inverse dynamics G = A(qd) ddqd + c(qd, dqd) along a
  /// reference and its first two time derivatives, exactly: what the
  /// flatness law feeds forward. G'' needs the reference's fourth derivative.
  [[nodiscard]] virtual RigidTorqueDerivatives inverse_dynamics_rates(const JointReference& r) const = 0;

 protected:
  /// Central differences of a joint-vector function: column k is
  /// (f(x + h e_k) - f(x - h e_k)) / (2 h), h in x's unit.
  [[nodiscard]] static JointMatrix central_differences(const JointVector& x, double h,
                                                       const std::function<JointVector(const JointVector&)>& f);
};

/// The planar two-link arm of the paper, by its closed forms.
class TwoLinkPlanarArm final : public ArmModel {
 public:
  TwoLinkPlanarArm(const InertialConstants& inertia, const Vec2& lengths_m);

  [[nodiscard]] int joint_count() const override { return 2; }
  [[nodiscard]] JointMatrix mass_matrix(const JointVector& q_rad) const override;
  [[nodiscard]] JointMatrix mass_matrix_derivative(const JointVector& q_rad, int k) const override;
  [[nodiscard]] JointVector bias_torque(const JointVector& q_rad, const JointVector& dq_rad_s) const override;
  [[nodiscard]] JointMatrix bias_torque_position_jacobian(const JointVector& q_rad,
                                                          const JointVector& dq_rad_s) const override;
  [[nodiscard]] JointMatrix bias_torque_velocity_jacobian(const JointVector& q_rad,
                                                          const JointVector& dq_rad_s) const override;
  /// One sincos of q2 and the 2 x 2 Cholesky solve written out (see arm_model.cpp).
  [[nodiscard]] JointVector link_acceleration(const JointVector& q_rad, const JointVector& dq_rad_s,
                                              const JointVector& torque_N_m) const override;
  [[nodiscard]] Point3 tip_position(const JointVector& q_rad) const override;
  [[nodiscard]] TipJacobian tip_jacobian(const JointVector& q_rad) const override;
  [[nodiscard]] std::vector<Point3> joint_positions(const JointVector& q_rad) const override;
  /// rigid_torque_derivatives.hpp's closed forms.
  [[nodiscard]] RigidTorqueDerivatives inverse_dynamics_rates(const JointReference& r) const override;

  [[nodiscard]] const InertialConstants& inertia() const { return inertia_; }

 private:
  InertialConstants inertia_;
  Vec2 lengths_m_;
};

/// One link of a planar serial chain: it turns about its joint's vertical axis.
struct PlanarLink {
  double length_m = 0;        ///< joint axis to the next joint axis (or the tip) (m)
  double com_distance_m = 0;  ///< joint axis to the link's centre of mass, along the link (m)
  double mass_kg = 0;
  double inertia_kg_m2 = 0;   ///< about the centre of mass, vertical axis
};

/// Any number of links about parallel vertical axes; joint k's angle is
/// relative to link k - 1 (link 0's to the base's x axis), as in paper eq. 1.
/// A = sum_i m_i Jv_i' Jv_i + I_i w_i w_i' with Jv_i the centre of mass's
/// velocity Jacobian and w_i = (1, .., 1, 0, ..) (i + 1 ones); c from the
/// Christoffel symbols of A.
class PlanarSerialArm final : public ArmModel {
 public:
  /// Throws ValidationError (fields "links[i].mass_kg" and so on) for no
  /// link or more than kMaxJoints, a length, distance, mass or inertia that is negative or not
  /// finite, or a link that can carry no inertia (mass and inertia both 0:
  /// the mass matrix would be singular).
  explicit PlanarSerialArm(std::vector<PlanarLink> links);

  [[nodiscard]] int joint_count() const override { return static_cast<int>(links_.size()); }
  [[nodiscard]] JointMatrix mass_matrix(const JointVector& q_rad) const override;
  [[nodiscard]] JointMatrix mass_matrix_derivative(const JointVector& q_rad, int k) const override;
  [[nodiscard]] JointVector bias_torque(const JointVector& q_rad, const JointVector& dq_rad_s) const override;
  /// By central differences of bias_torque, 1e-6 rad per joint (c is smooth in q: sines and cosines).
  [[nodiscard]] JointMatrix bias_torque_position_jacobian(const JointVector& q_rad,
                                                          const JointVector& dq_rad_s) const override;
  [[nodiscard]] JointMatrix bias_torque_velocity_jacobian(const JointVector& q_rad,
                                                          const JointVector& dq_rad_s) const override;
  [[nodiscard]] Point3 tip_position(const JointVector& q_rad) const override;
  [[nodiscard]] TipJacobian tip_jacobian(const JointVector& q_rad) const override;
  [[nodiscard]] std::vector<Point3> joint_positions(const JointVector& q_rad) const override;
  /// By Newton-Euler on Taylor jets (planar_newton_euler.hpp).
  [[nodiscard]] RigidTorqueDerivatives inverse_dynamics_rates(const JointReference& r) const override;

 private:
  /// Absolute link angles theta_i = q_0 + .. + q_i (rad).
  [[nodiscard]] JointVector absolute_angles(const JointVector& q_rad) const;
  /// Velocity Jacobian of link i's centre of mass (2 x N, m/rad).
  [[nodiscard]] PlanarJacobian com_jacobian(const JointVector& theta_rad, int i) const;
  /// Its derivative in q_k (2 x N, m/rad^2).
  [[nodiscard]] PlanarJacobian com_jacobian_derivative(const JointVector& theta_rad, int i, int k) const;

  std::vector<PlanarLink> links_;
};

/// The links of a robot file: a KdlChainArm of its URDF when it names one
/// (kdl_chain_arm.hpp), else its two-link closed forms for two joints (the
/// paper's arm) and a PlanarSerialArm of its joints' links otherwise.
/// `mass_scale` multiplies every mass and inertia (1 + an inertia error);
/// `coupling_com_distance_m` > 0 replaces Lc2 in the two-link coupling terms
/// (inertial_constants) and is refused for any other arm, by field
/// ("model_coupling_com_distance_m").
std::shared_ptr<const ArmModel> make_arm(const RobotParameters& robot, double mass_scale = 1.0,
                                         double coupling_com_distance_m = 0.0);

}  // namespace flextune
