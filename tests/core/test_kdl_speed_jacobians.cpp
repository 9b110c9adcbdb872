// dc/d(dq) of a URDF's chain without differences (kdl_chain_arm.hpp), on
// the shipped six-axis PUMA 560 and three-axis articulated arm, against
// known answers:
//  - the Coriolis form's Jacobian against central differences of KDL's own
//    c(q, dq), which are exact up to round-off because c is quadratic in dq;
//  - the Newton matrix's close Jacobian (the form at the pose rounded to
//    0.05 rad) within about 5 % and equal to the exact one on the grid;
//  - the answers kept per pose: interleaved calls at several poses give the
//    bits of a fresh arm's, so no result depends on what was asked before;
//  - eq. 10's scan, whose diagonal comes from differences along each dq_j,
//    against the diagonal of the whole Jacobian.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "flextune/errors.hpp"
#include "flextune/gains.hpp"
#include "flextune/kdl_chain_arm.hpp"
#include "shipped_robots.hpp"

namespace flextune {
namespace {

using test::random_vector;
using test::shipped_urdf;

/// dc/d(dq) by central differences of bias_torque, 1 rad/s per joint.
JointMatrix differenced(const ArmModel& arm, const JointVector& q, const JointVector& dq) {
  const int n = arm.joint_count();
  JointMatrix j(n, n);
  for (int k = 0; k < n; ++k) {
    JointVector up = dq, down = dq;
    up(k) += 1.0;
    down(k) -= 1.0;
    j.col(k) = (arm.bias_torque(q, up) - arm.bias_torque(q, down)) / 2.0;
  }
  return j;
}

double relative(const JointMatrix& a, const JointMatrix& b) { return (a - b).norm() / (1e-3 + b.norm()); }

class ShippedChain : public ::testing::TestWithParam<const char*> {
 protected:
  [[nodiscard]] KdlChainArm arm() const { return {shipped_urdf(GetParam()), "base", "tool"}; }
};

TEST_P(ShippedChain, TheCoriolisFormsJacobianIsTheDifferencedOne) {
  const KdlChainArm chain = arm();
  std::mt19937 rng(21);
  double worst = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector q = random_vector(rng, chain.joint_count(), kPi), dq = random_vector(rng, chain.joint_count(), 4.0);
    worst = std::max(worst, relative(chain.bias_torque_velocity_jacobian(q, dq), differenced(chain, q, dq)));
  }
  RecordProperty("worst_relative", format_number(worst));
  EXPECT_LT(worst, 1e-12);
}

TEST_P(ShippedChain, TheNewtonMatrixsJacobianIsCloseAndExactOnItsGrid) {
  // Off the grid it is the form of a pose up to 0.025 rad away per joint: its
  // error, against the size of the Jacobians at that speed (the largest
  // |dc/d(dq)| / |dq| over the trials), is about 5 % at most.
  const KdlChainArm chain = arm();
  const int n = chain.joint_count();
  std::mt19937 rng(22);
  double worst_error = 0, largest = 0;
  std::vector<double> relative_errors;
  for (int trial = 0; trial < 200; ++trial) {
    const JointVector q = random_vector(rng, n, kPi), dq = random_vector(rng, n, 4.0);
    const JointMatrix exact = chain.bias_torque_velocity_jacobian(q, dq);
    const double error = (chain.newton_bias_torque_velocity_jacobian(q, dq) - exact).norm();
    worst_error = std::max(worst_error, error / dq.norm());
    largest = std::max(largest, exact.norm() / dq.norm());
    relative_errors.push_back(error / exact.norm());
    const JointVector on_grid =
        (q / KdlChainArm::kNewtonPoseGrid_rad).array().round() * KdlChainArm::kNewtonPoseGrid_rad;
    EXPECT_EQ(chain.newton_bias_torque_velocity_jacobian(on_grid, dq), chain.bias_torque_velocity_jacobian(on_grid, dq));
  }
  std::sort(relative_errors.begin(), relative_errors.end());
  RecordProperty("worst_error_of_largest", format_number(worst_error / largest));
  RecordProperty("median_relative_error", format_number(relative_errors[relative_errors.size() / 2]));
  RecordProperty("worst_relative_error", format_number(relative_errors.back()));
  // Measured: 4.4 % (PUMA) and 4.1 % (articulated arm) of the largest;
  // 1.8 % of their own size at the median, 32 % and 42 % at worst, where a
  // Jacobian nearly vanishes (ctest -R TheNewtonMatrixs, the test's
  // properties). The loop's Newton iteration still contracts by about 1e-5
  // per step on the six-axis runs (algebraic_loop.cpp).
  EXPECT_LT(worst_error, 0.06 * largest);
  EXPECT_GT(worst_error, 0.0);  // an approximation off the grid
}

TEST_P(ShippedChain, KeptAnswersAreTheBitsOfAFreshArm) {
  const KdlChainArm used = arm();
  std::mt19937 rng(23);
  const int n = used.joint_count();
  std::vector<JointVector> poses, speeds;
  for (int i = 0; i < 7; ++i) {  // more poses than kept answers, visited twice in a scrambled order
    poses.push_back(random_vector(rng, n, kPi));
    speeds.push_back(random_vector(rng, n, 4.0));
  }
  for (const int i : {0, 1, 2, 0, 3, 4, 5, 6, 1, 0, 6, 2, 2, 5}) {
    const KdlChainArm fresh = arm();
    const JointVector& q = poses[static_cast<size_t>(i)];
    const JointVector& dq = speeds[static_cast<size_t>(i)];
    EXPECT_EQ(used.mass_matrix(q), fresh.mass_matrix(q)) << i;
    EXPECT_EQ(used.bias_torque(q, dq), fresh.bias_torque(q, dq)) << i;
    EXPECT_EQ(used.bias_torque_velocity_jacobian(q, dq), fresh.bias_torque_velocity_jacobian(q, dq)) << i;
    EXPECT_EQ(used.newton_bias_torque_velocity_jacobian(q, dq), fresh.newton_bias_torque_velocity_jacobian(q, dq)) << i;
  }
}

TEST_P(ShippedChain, EqTensScanTakesTheDiagonalOfTheWholeJacobian) {
  const KdlChainArm chain = arm();
  const int n = chain.joint_count();
  JointVector goal(n);
  for (int i = 0; i < n; ++i) goal(i) = 0.4 + 0.1 * i;
  const PointToPointMove move(JointVector::Zero(n), goal, JointVector::Constant(n, 1.0), JointVector::Constant(n, 4.0));
  const int samples = 31;
  const JointFeedforwardInputs scanned = joint_feedforward_inputs(chain, move, samples);
  JointVector a = JointVector::Zero(n), c = JointVector::Zero(n);
  for (int i = 0; i < samples; ++i) {
    const JointReference r = move.at(move.start_time_s() + move.duration_s() * i / (samples - 1));
    a = a.cwiseMax(chain.mass_matrix(r.q_rad).diagonal());
    c = c.cwiseMax(chain.bias_torque_velocity_jacobian(r.q_rad, r.dq_rad_per_s).diagonal().cwiseAbs());
  }
  EXPECT_EQ(scanned.a_kg_m2, a);
  EXPECT_LT((scanned.c_N_m_s - c).norm(), 1e-12 * (1 + c.norm()));
  EXPECT_GT(c.maxCoeff(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedChain, ::testing::Values("puma560.urdf", "articulated-3r.urdf"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           const std::string file = p.param;
                           return file.substr(0, file.find_first_of(".-"));
                         });

}  // namespace
}  // namespace flextune
