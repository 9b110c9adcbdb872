// A serial chain's rigid links from its URDF (issue 17 point 1): the
// document parsed by urdfdom, the chain from `base_link` to `tip_link` built
// as Orocos KDL segments (as KDL's ROS parser, kdl_parser, builds them; it
// needs ROS, so the few lines are here), and the mass matrix, Coriolis and
// centrifugal torques, tip and Jacobian from KDL's solvers
// (ChainDynParam, ChainFkSolverPos_recursive, ChainJntToJacSolver). What
// KDL does not give: dA/dq and dc/dq by central differences (1e-6 rad);
// dc/d(dq) exactly, from the Coriolis torques' quadratic form in dq at the
// pose (n (n + 1) / 2 gravity-free Newton-Euler passes by polarisation, then
// a few hundred flops per speed); the inverse dynamics' time derivatives
// along a reference by a five-point stencil of 1 ms along its Taylor
// polynomial. The last few answers per pose are kept (by exact key, so a
// kept answer is the one a call would give): a right-hand side asks for a
// pose's terms many times, and KDL's passes are most of a run's time.
// Tip and joint positions are in the base frame, z up.
// Gravity acts along the base frame's -z (issue 17 point 2): bias_torque
// holds it, from KDL's recursive Newton-Euler solver at zero acceleration;
// a base whose joint axes are all along z (the paper's SCARA) feels none.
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
  /// The Coriolis form at q rounded to a grid of kNewtonPoseGrid_rad, kept
  /// while a run's poses stay in one cell, where the exact form costs
  /// n (n + 1) / 2 passes at every new pose. Its error on the shipped arms
  /// (tests/core/test_kdl_speed_jacobians.cpp): 1.8 % of the Jacobian at the
  /// median pose, under 4.5 % of the largest Jacobian at the same speed. A
  /// grid of 0.05 rad, not 0.01, took 60 % fewer forms on the PUMA's 2 s
  /// runs (MBC 9.6 -> 9.4 ms, rigid 16.1 -> 15.5 ms) for no more loop
  /// iterations (docs/benchmarks.md).
  [[nodiscard]] JointMatrix newton_bias_torque_velocity_jacobian(const JointVector& q_rad,
                                                                 const JointVector& dq_rad_s) const override;
  /// The grid of newton_bias_torque_velocity_jacobian's poses (rad).
  static constexpr double kNewtonPoseGrid_rad = 5e-2;
  [[nodiscard]] Point3 tip_position(const JointVector& q_rad) const override;
  [[nodiscard]] TipJacobian tip_jacobian(const JointVector& q_rad) const override;
  /// Each moving joint's axis point, then the tip (m).
  [[nodiscard]] std::vector<Point3> joint_positions(const JointVector& q_rad) const override;
  [[nodiscard]] RigidTorqueDerivatives inverse_dynamics_rates(const JointReference& r) const override;
  /// False when every moving joint's axis is the base's z at q = 0.
  [[nodiscard]] bool spatial() const override { return spatial_; }

  /// KDL's JntToGravity.
  [[nodiscard]] JointVector gravity_torque(const JointVector& q_rad) const override;
  /// sum of m_i g z_i over the links' centres of mass (J), z up from the base frame's origin.
  [[nodiscard]] double potential_energy(const JointVector& q_rad) const override;

 private:
  struct Kdl;  // the chain and its solvers (KDL's headers stay out of this one)
  std::unique_ptr<Kdl> kdl_;
  int joints_ = 0;
  bool spatial_ = false;
};

}  // namespace flextune
