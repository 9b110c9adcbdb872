// Newton-Euler on Taylor jets (planar_newton_euler.hpp) against three known
// answers: the mass matrix and Christoffel symbols of PlanarSerialArm (an
// independent derivation of G = A ddq + c), central differences of G along a
// move (G' and G''), and on two links the closed forms of
// rigid_torque_derivatives.hpp.
#include <gtest/gtest.h>

#include <random>

#include "flextune/arm_model.hpp"
#include "flextune/trajectory.hpp"
#include "paper_robot.hpp"
#include "planar_arms.hpp"

namespace flextune {
namespace {

/// A reference whose every entry is drawn from [-2, 2] (rad, rad/s, ... rad/s^4).
JointReference random_reference(std::mt19937& rng, int joints) {
  std::uniform_real_distribution<double> draw(-2.0, 2.0);
  JointReference r(joints);
  for (JointVector* v : {&r.q_rad, &r.dq_rad_per_s, &r.ddq_rad_per_s2, &r.d3q_rad_per_s3, &r.d4q_rad_per_s4}) {
    for (int i = 0; i < joints; ++i) (*v)(i) = draw(rng);
  }
  return r;
}

TEST(PlanarNewtonEuler, GIsTheMassMatrixTimesTheAccelerationPlusTheBiasTorque) {
  const auto arm = test::three_link_arm();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const JointReference r = random_reference(rng, 3);
    const RigidTorqueDerivatives g = arm->inverse_dynamics_rates(r);
    const JointVector expected = arm->mass_matrix(r.q_rad) * r.ddq_rad_per_s2 + arm->bias_torque(r.q_rad, r.dq_rad_per_s);
    EXPECT_LT((g.torque_N_m - expected).norm(), 1e-12 * (1 + expected.norm())) << "trial " << trial;
  }
}

TEST(PlanarNewtonEuler, ItsRatesAreTheTimeDerivativesOfGAlongAMove) {
  const PointToPointMove move(JointVector{0.3, -1.2, 0.5}, JointVector{1.4, 0.2, -0.7}, JointVector::Constant(3, 3.0),
                              JointVector::Constant(3, 20.0), 0.0, 0.0, MoveProfile::septic);
  const auto arm = test::three_link_arm();
  const double h = 1e-5;  // (s); truncation h^2 |G'''| / 6, about 1e-8 of the rates here
  for (int i = 1; i < 40; ++i) {
    const double t = move.duration_s() * i / 40.0;
    const RigidTorqueDerivatives g = arm->inverse_dynamics_rates(move.at(t));
    const RigidTorqueDerivatives gp = arm->inverse_dynamics_rates(move.at(t + h));
    const RigidTorqueDerivatives gm = arm->inverse_dynamics_rates(move.at(t - h));
    EXPECT_LT(((gp.torque_N_m - gm.torque_N_m) / (2 * h) - g.rate_N_m_per_s).norm(), 1e-5 * (1 + g.rate_N_m_per_s.norm()));
    EXPECT_LT(((gp.rate_N_m_per_s - gm.rate_N_m_per_s) / (2 * h) - g.second_rate_N_m_per_s2).norm(),
              1e-5 * (1 + g.second_rate_N_m_per_s2.norm()));
  }
}

TEST(PlanarNewtonEuler, OnThePapersTwoLinksItIsTheClosedForm) {
  const auto chain_arm = test::paper_chain();
  const InertialConstants inertia = inertial_constants(test::paper_robot_parameters());
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const JointReference r = random_reference(rng, 2);
    const RigidTorqueDerivatives chain = chain_arm->inverse_dynamics_rates(r);
    const RigidTorqueDerivatives closed = rigid_torque_derivatives(inertia, r);
    EXPECT_LT((chain.torque_N_m - closed.torque_N_m).norm(), 1e-12 * (1 + closed.torque_N_m.norm()));
    EXPECT_LT((chain.rate_N_m_per_s - closed.rate_N_m_per_s).norm(), 1e-12 * (1 + closed.rate_N_m_per_s.norm()));
    EXPECT_LT((chain.second_rate_N_m_per_s2 - closed.second_rate_N_m_per_s2).norm(),
              1e-12 * (1 + closed.second_rate_N_m_per_s2.norm()));
  }
}

}  // namespace
}  // namespace flextune
