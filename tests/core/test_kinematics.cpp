// Forward and inverse kinematics (paper eq. 1) and the reachability check of
// Cartesian moves.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "flextune/errors.hpp"
#include "flextune/kinematics.hpp"
#include "flextune/scenario.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

const Vec2 kLengths{test::kL1, test::kL2};

TEST(Kinematics, PaperStartAndGoalTips) {
  // DESIGN.md section 3: start tip (0.275019, 0.324489) m exactly (q1 = pi/2,
  // q1 + q2 = 0), goal tip (-0.1709, 0.4982) m to the 4 decimals given.
  const Vec2 start = forward_kinematics(kLengths, test::paper_start());
  EXPECT_NEAR(start(0), 0.275019, 1e-15);
  EXPECT_NEAR(start(1), 0.324489, 1e-15);
  const Vec2 goal = forward_kinematics(kLengths, test::paper_goal());
  EXPECT_NEAR(goal(0), -0.1709, 5e-5);
  EXPECT_NEAR(goal(1), 0.4982, 5e-5);
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  const double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const Vec2 q{angle(rng), angle(rng)};
    Mat2 fd;
    for (int j = 0; j < 2; ++j) {
      Vec2 e = Vec2::Zero();
      e(j) = h;
      fd.col(j) = (forward_kinematics(kLengths, q + e) - forward_kinematics(kLengths, q - e)) / (2 * h);
    }
    // Truncation h^2 |L| / 6 ~ 1e-13, round-off eps |L| / h ~ 1e-10.
    EXPECT_LT((kinematic_jacobian(kLengths, q) - fd).norm(), 1e-9);
  }
}

TEST(Kinematics, InverseKinematicsRoundTripOnBothElbows) {
  std::mt19937 rng(11);
  // Stay away from the singular boundaries |q2| = 0, pi, where the branch is ambiguous.
  std::uniform_real_distribution<double> q1_dist(-kPi, kPi), q2_dist(0.05, kPi - 0.05);
  for (int trial = 0; trial < 500; ++trial) {
    const double q1 = q1_dist(rng), q2_abs = q2_dist(rng);
    for (Elbow elbow : {Elbow::negative, Elbow::positive}) {
      const Vec2 q{q1, elbow == Elbow::positive ? q2_abs : -q2_abs};
      const Vec2 tip = forward_kinematics(kLengths, q);
      const InverseKinematicsResult ik = inverse_kinematics(kLengths, tip, elbow);
      ASSERT_TRUE(ik.reachable);
      // Same tip (round-off only) ...
      EXPECT_LT((forward_kinematics(kLengths, ik.q_rad) - tip).norm(), 1e-12);
      // ... and the same angles, q1 wrapped into (-pi, pi]. The acos-like
      // conditioning near the boundary costs digits: 1e-7 rad.
      EXPECT_NEAR(ik.q_rad(1), q(1), 1e-7);
      EXPECT_NEAR(std::remainder(ik.q_rad(0) - q(0), 2 * kPi), 0.0, 1e-7);
      EXPECT_EQ(ik.q_rad(1) > 0, elbow == Elbow::positive);
    }
  }
  // The paper's start is on the negative branch.
  const InverseKinematicsResult start =
      inverse_kinematics(kLengths, forward_kinematics(kLengths, test::paper_start()), Elbow::negative);
  ASSERT_TRUE(start.reachable);
  EXPECT_NEAR(start.q_rad(0), kPi / 2, 1e-12);
  EXPECT_NEAR(start.q_rad(1), -kPi / 2, 1e-12);
}

TEST(Kinematics, ReachLimits) {
  const InverseKinematicsResult far = inverse_kinematics(kLengths, {0.7, 0.0}, Elbow::negative);
  EXPECT_FALSE(far.reachable);
  EXPECT_DOUBLE_EQ(far.max_reach_m, test::kL1 + test::kL2);
  EXPECT_DOUBLE_EQ(far.min_reach_m, test::kL1 - test::kL2);
  EXPECT_DOUBLE_EQ(far.distance_m, 0.7);
  EXPECT_FALSE(inverse_kinematics(kLengths, {0.01, 0.0}, Elbow::negative).reachable);  // inside |L1 - L2|
  // The fully extended arm is reachable (q2 = 0).
  const InverseKinematicsResult edge = inverse_kinematics(kLengths, {test::kL1 + test::kL2, 0.0}, Elbow::negative);
  ASSERT_TRUE(edge.reachable);
  EXPECT_NEAR(edge.q_rad(1), 0.0, 1e-6);
}

TEST(Kinematics, CartesianMoveResolvesThroughInverseKinematics) {
  Scenario s = test::paper_scenario(LawKind::rigid, 0.3846);
  s.move.space = MoveSpace::cartesian;
  s.move.start = forward_kinematics(kLengths, test::paper_start());
  s.move.goal = forward_kinematics(kLengths, test::paper_goal());
  s.move.elbow = Elbow::negative;
  const RobotModel robot(s.robot);
  const PointToPointMove move = resolve_move(s, robot);
  EXPECT_LT((move.start() - test::paper_start()).norm(), 1e-12);
  EXPECT_LT((move.goal() - test::paper_goal()).norm(), 1e-12);
}

TEST(Kinematics, UnreachableCartesianGoalNamesFieldAndInterval) {
  Scenario s = test::paper_scenario(LawKind::rigid, 0.3846);
  s.move.space = MoveSpace::cartesian;
  s.move.start = forward_kinematics(kLengths, test::paper_start());
  s.move.goal = {0.5, 0.5};  // |p| = 0.7071 m > L1 + L2 = 0.599508 m
  const RobotModel robot(s.robot);
  try {
    (void)resolve_move(s, robot);
    FAIL() << "an unreachable goal must throw";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].field, "move.goal");
    const std::string what = e.what();
    EXPECT_NE(what.find("move.goal"), std::string::npos) << what;
    // The interval [|L1 - L2|, L1 + L2] = [0.04947, 0.599508] m.
    EXPECT_NE(what.find("0.04947"), std::string::npos) << what;
    EXPECT_NE(what.find("0.599508"), std::string::npos) << what;
    EXPECT_NE(what.find("0.7071"), std::string::npos) << what;  // the offending distance
  }
}

TEST(Kinematics, CartesianMoveAcrossPlusMinusPiTakesTheShortWay) {
  // Tip angles 2.4 rad and 2.8 rad around the base: q1 wraps past pi on the
  // negative elbow, and the move must still turn the base by about 0.4 rad,
  // not by 2 pi - 0.4.
  Scenario s = test::paper_scenario(LawKind::rigid, 0.3846);
  s.move.space = MoveSpace::cartesian;
  s.move.start = {0.45 * std::cos(2.4), 0.45 * std::sin(2.4)};
  s.move.goal = {0.45 * std::cos(2.8), 0.45 * std::sin(2.8)};
  const RobotModel robot(s.robot);
  const PointToPointMove move = resolve_move(s, robot);
  EXPECT_NEAR(move.goal()(0) - move.start()(0), 0.4, 1e-9);
  EXPECT_LT((forward_kinematics(kLengths, move.goal()) - s.move.goal).norm(), 1e-12);
}

}  // namespace
}  // namespace flextune
