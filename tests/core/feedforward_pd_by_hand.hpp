// Feedforward + PD on the paper's robot at rest, written out by hand: the
// known answer of the linearisation and loop-response tests.
#pragma once

#include <Eigen/Dense>

#include "flextune/dynamics.hpp"
#include "flextune/robot.hpp"
#include "flextune/scenario.hpp"
#include "paper_robot.hpp"

namespace flextune::test {

/// Feedforward + PD with explicit gains on the paper's robot, no Coulomb friction.
inline Scenario feedforward_pd(const Vec2& kp, const Vec2& kd, double motor_inertia_kg_m2, TimingMode mode) {
  Scenario s = test::paper_scenario(LawKind::feedforward_pd, 0.1);
  s.plant.dry_friction = false;
  s.plant.motor_inertia_kg_m2 = Vec2::Constant(motor_inertia_kg_m2);
  s.timing.mode = mode;
  s.laws[0].gains = Gains{kp, kd};
  return s;
}

/// The closed loop of feedforward + PD at rest, written out by hand: the
/// motor PD Gm = -Kp dq_angle - Kd dq on the plant of eq. 3 linearised at
/// rest (the mass matrix frozen at the pose, no Coriolis term at rest).
inline Eigen::MatrixXd feedforward_pd_by_hand(const Scenario& s, const Vec2& kp, const Vec2& kd) {
  const RobotModel robot(s.robot);
  const Vec2 k = robot.stiffness(), xi = robot.damping(), fv = robot.viscous_friction();
  const Mat2 m_inv = mass_matrix(inertial_constants(s.robot), s.move.goal(1)).inverse();
  const bool reduced = s.plant.motor_inertia_kg_m2(0) == 0;
  const int n = reduced ? 6 : 8;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  // Rows of the link acceleration: M^-1 (K (q - qe) + Xi (dq - dqe)), with dq
  // a state (Jm > 0) or the algebraic speed (Jm = 0) as a row over the states.
  Eigen::MatrixXd tau = Eigen::MatrixXd::Zero(2, n);  // elastic torque over the states
  Eigen::MatrixXd dq = Eigen::MatrixXd::Zero(2, n);   // motor speed over the states
  for (int i = 0; i < 2; ++i) {
    if (reduced) {
      // (Xi + Fv) dq = Gm - K (q - qe) + Xi dqe with Gm = -Kp q - Kd dq.
      const double d = xi(i) + fv(i) + kd(i);
      dq(i, 4 + i) = -(kp(i) + k(i)) / d;
      dq(i, i) = k(i) / d;
      dq(i, 2 + i) = xi(i) / d;
    } else {
      dq(i, 6 + i) = 1;
    }
    tau(i, 4 + i) += k(i);
    tau(i, i) -= k(i);
    tau(i, 2 + i) -= xi(i);
  }
  tau += xi.asDiagonal() * dq;
  for (int i = 0; i < 2; ++i) {
    a(i, 2 + i) = 1;
    a.row(4 + i) = dq.row(i);
  }
  a.middleRows(2, 2) = m_inv * tau;
  if (!reduced) {
    for (int i = 0; i < 2; ++i) {
      // Jm ddq = Gm - tau_e - Fv dq.
      Eigen::RowVectorXd gm = Eigen::RowVectorXd::Zero(n);
      gm(4 + i) = -kp(i);
      gm(6 + i) = -kd(i);
      a.row(6 + i) = (gm - tau.row(i) - fv(i) * dq.row(i)) / s.plant.motor_inertia_kg_m2(i);
    }
  }
  return a;
}

}  // namespace flextune::test
