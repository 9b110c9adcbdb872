// The arm-model seam (issue 14 point 5): the paper's closed forms
// (TwoLinkPlanarArm) and the general planar chain (PlanarSerialArm) agree on
// the paper's two links, and the chain obeys what any rigid arm must for
// three links: A symmetric positive definite, dA/dq and the Jacobians equal
// to finite differences, and dq' c = 1/2 dq' (dA/dt) dq (the Coriolis forces
// do no work, so the free arm keeps its energy).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flextune/arm_model.hpp"
#include "flextune/dynamics.hpp"
#include "flextune/errors.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

PlanarSerialArm paper_chain() {
  return PlanarSerialArm({{test::kL1, test::kLc1, test::kM1, test::kI1}, {test::kL2, test::kLc2, test::kM2, test::kI2}});
}

TwoLinkPlanarArm paper_closed_forms() {
  return TwoLinkPlanarArm(inertial_constants(test::paper_robot_parameters()), Vec2{test::kL1, test::kL2});
}

/// A three-link arm unlike the paper's (lengths, offsets and masses all different).
PlanarSerialArm three_links() {
  return PlanarSerialArm({{0.4, 0.15, 9.0, 0.10}, {0.3, 0.2, 4.0, 0.05}, {0.15, 0.05, 1.5, 0.004}});
}

JointVector random_vector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  JointVector v(n);
  for (int i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

/// Max |a - b| over max(|b|, floor): a relative error with a floor for entries that are 0.
double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), floor);
}

TEST(ArmModel, TheChainOfThePapersTwoLinksEqualsTheClosedForms) {
  const PlanarSerialArm chain = paper_chain();
  const TwoLinkPlanarArm closed = paper_closed_forms();
  ASSERT_EQ(chain.joint_count(), 2);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const JointVector q = random_vector(rng, 2, kPi);
    const JointVector dq = random_vector(rng, 2, 10.0);
    EXPECT_LT(relative_error(chain.mass_matrix(q), closed.mass_matrix(q), 1e-3), 1e-13);
    for (int k = 0; k < 2; ++k) {
      EXPECT_LT(relative_error(chain.mass_matrix_derivative(q, k), closed.mass_matrix_derivative(q, k), 1e-3), 1e-12);
    }
    EXPECT_LT(relative_error(chain.bias_torque(q, dq), closed.bias_torque(q, dq), 1e-3), 1e-12);
    EXPECT_LT(relative_error(chain.bias_torque_velocity_jacobian(q, dq), closed.bias_torque_velocity_jacobian(q, dq), 1e-3),
              1e-12);
    EXPECT_LT(relative_error(chain.bias_torque_position_jacobian(q, dq), closed.bias_torque_position_jacobian(q, dq), 1e-3),
              1e-7);
    EXPECT_LT((chain.tip_position(q) - closed.tip_position(q)).norm(), 1e-15);
    EXPECT_LT(relative_error(chain.tip_jacobian(q), closed.tip_jacobian(q), 1e-3), 1e-14);
    const auto a = chain.joint_positions(q), b = closed.joint_positions(q);
    ASSERT_EQ(a.size(), 3u);
    ASSERT_EQ(b.size(), 3u);
    for (std::size_t p = 0; p < a.size(); ++p) EXPECT_LT((a[p] - b[p]).norm(), 1e-15);
  }
}

TEST(ArmModel, TheClosedFormsPlaceThePapersStartTip) {
  // DESIGN.md section 3: q = (pi/2, -pi/2) puts the tip at (L2, L1) and the elbow at (0, L1).
  const TwoLinkPlanarArm arm = paper_closed_forms();
  const JointVector q = Vec2{kPi / 2, -kPi / 2};
  const auto points = arm.joint_positions(q);
  EXPECT_NEAR(points[1](0), 0.0, 1e-15);
  EXPECT_NEAR(points[1](1), test::kL1, 1e-15);
  EXPECT_NEAR(points[2](0), test::kL2, 1e-15);
  EXPECT_NEAR(points[2](1), test::kL1, 1e-15);
}

TEST(ArmModel, ThreeLinksHaveASymmetricPositiveDefiniteMassMatrix) {
  const PlanarSerialArm arm = three_links();
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const JointMatrix a = arm.mass_matrix(random_vector(rng, 3, kPi));
    EXPECT_LT((a - a.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<JointMatrix>(a).eigenvalues().minCoeff(), 0.0);
  }
}

TEST(ArmModel, ThreeLinksDerivativesEqualFiniteDifferences) {
  const PlanarSerialArm arm = three_links();
  std::mt19937 rng(7);
  const double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector q = random_vector(rng, 3, kPi);
    const JointVector dq = random_vector(rng, 3, 8.0);
    JointMatrix c_dq(3, 3);
    TipJacobian tip(3, 3);
    for (int k = 0; k < 3; ++k) {
      JointVector e = JointVector::Zero(3);
      e(k) = h;
      const JointMatrix da = (arm.mass_matrix(q + e) - arm.mass_matrix(q - e)) / (2 * h);
      // dA/dq0 is 0 (A depends on the relative angles only): the floor is A's own size, as the
      // differences' rounding (about 1e-16 |A| / h) is.
      const double size = arm.mass_matrix(q).cwiseAbs().maxCoeff();
      EXPECT_LT(relative_error(arm.mass_matrix_derivative(q, k), da, size), 1e-7) << "dA/dq" << k;
      c_dq.col(k) = (arm.bias_torque(q, dq + e) - arm.bias_torque(q, dq - e)) / (2 * h);
      tip.col(k) = (arm.tip_position(q + e) - arm.tip_position(q - e)) / (2 * h);
    }
    EXPECT_LT(relative_error(arm.bias_torque_velocity_jacobian(q, dq), c_dq, 1e-3), 1e-7);
    EXPECT_LT(relative_error(arm.tip_jacobian(q), tip, 1e-3), 1e-8);
  }
}

TEST(ArmModel, ThreeLinksCoriolisForcesDoNoWork) {
  // d/dt (1/2 dq' A dq) = dq' tau - dq' c + 1/2 dq' (dA/dt) dq: with tau = 0 and A ddq = tau - c the
  // energy is constant exactly when dq' c = 1/2 dq' (dA/dt) dq.
  const PlanarSerialArm arm = three_links();
  std::mt19937 rng(9);
  for (int trial = 0; trial < 200; ++trial) {
    const JointVector q = random_vector(rng, 3, kPi);
    const JointVector dq = random_vector(rng, 3, 8.0);
    JointMatrix a_dot = JointMatrix::Zero(3, 3);
    for (int k = 0; k < 3; ++k) a_dot += dq(k) * arm.mass_matrix_derivative(q, k);
    const double power = dq.dot(arm.bias_torque(q, dq));
    const double expected = 0.5 * dq.dot(a_dot * dq);
    EXPECT_NEAR(power, expected, 1e-12 * std::max(1.0, std::abs(expected)));
  }
}

TEST(ArmModel, ABadLinkIsRefusedByField) {
  EXPECT_THROW(PlanarSerialArm({}), ValidationError);
  try {
    PlanarSerialArm({{0.3, 0.1, 2.0, 0.01}, {0.2, 0.1, -1.0, 0.01}});
    FAIL() << "a negative mass was accepted";
  } catch (const ValidationError& error) {
    ASSERT_EQ(error.issues().size(), 1u);
    EXPECT_EQ(error.issues()[0].field, "links[1].mass_kg");
  }
  try {
    PlanarSerialArm({{0.3, 0.1, 0.0, 0.0}});
    FAIL() << "a link with no mass and no inertia was accepted";
  } catch (const ValidationError& error) {
    EXPECT_EQ(error.issues()[0].field, "links[0].inertia_kg_m2");
  }
}

}  // namespace
}  // namespace flextune
