// A serial chain's rigid links from its URDF (issue 17 point 1): the
// document parsed by urdfdom, the chain from `base_link` to `tip_link` built
// as Orocos KDL segments (as KDL's ROS parser, kdl_parser, builds them; it
// needs ROS, so the few lines are here), and the mass matrix, Coriolis and
// centrifugal torques, tip and Jacobian from KDL's solvers
// (ChainDynParam, ChainFkSolverPos_recursive, ChainJntToJacSolver). What
// KDL does not give, by differences: dA/dq and dc/dq (central, 1e-6 rad),
// dc/d(dq) (central, exact: c is quadratic in dq), and the inverse dynamics'
// time derivatives along a reference (a five-point stencil of 1 ms along its
// Taylor polynomial). The arm's plane is the base frame's x-y plane: the tip
// and joint positions the page draws are their x and y (a top view).
// Gravity (KDL's JntToGravity) is not in the plant yet (issue 17 point 2):
// gravity_torque gives it, and the paper's vertical axes have none.
#pragma once

#include <memory>
#include <string>

#include "flextune/arm_model.hpp"

namespace flextune {

class KdlChainArm final : public ArmModel {
 public:
  /// Gravity in the base frame (m/s^2): -z.
  static constexpr double kGravity_m_per_s2 = 9.81;

  /// Throws ValidationError by field: "urdf" for a document urdfdom cannot
  /// parse, "urdf.tip_link" / "urdf.base_link" for a link that is not in it
  /// or a base that is not an ancestor of the tip, "urdf.joints.NAME" for a
  /// joint on the chain that is neither revolute, continuous nor fixed, and
  /// "urdf" for a chain of no or more than kMaxJoints moving joints.
  /// `mass_scale` multiplies every mass and inertia (1 + an inertia error).
  KdlChainArm(const std::string& urdf_xml, const std::string& base_link, const std::string& tip_link,
              double mass_scale = 1.0);
  ~KdlChainArm() override;

  [[nodiscard]] int joint_count() const override { return joints_; }
  [[nodiscard]] JointMatrix mass_matrix(const JointVector& q_rad) const override;
  [[nodiscard]] JointMatrix mass_matrix_derivative(const JointVector& q_rad, int k) const override;
  [[nodiscard]] JointVector bias_torque(const JointVector& q_rad, const JointVector& dq_rad_s) const override;
  [[nodiscard]] JointMatrix bias_torque_position_jacobian(const JointVector& q_rad,
                                                          const JointVector& dq_rad_s) const override;
  [[nodiscard]] JointMatrix bias_torque_velocity_jacobian(const JointVector& q_rad,
                                                          const JointVector& dq_rad_s) const override;
  [[nodiscard]] Point2 tip_position(const JointVector& q_rad) const override;
  [[nodiscard]] TipJacobian tip_jacobian(const JointVector& q_rad) const override;
  /// Each moving joint's axis point, then the tip (x and y, m).
  [[nodiscard]] std::vector<Point2> joint_positions(const JointVector& q_rad) const override;
  [[nodiscard]] RigidTorqueDerivatives inverse_dynamics_rates(const JointReference& r) const override;

  /// g(q) (N m): the joint torques that hold the links against gravity.
  [[nodiscard]] JointVector gravity_torque(const JointVector& q_rad) const;

 private:
  struct Kdl;  // the chain and its solvers (KDL's headers stay out of this one)
  std::unique_ptr<Kdl> kdl_;
  int joints_ = 0;
};

}  // namespace flextune
