// The synchronised point-to-point move: the paper's quintic (section 3.3)
// and the septic profile the flatness law needs.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "flextune/errors.hpp"
#include "flextune/trajectory.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

const Vec2 kVmax{test::kVmax1, test::kVmax2};
const Vec2 kAmax{test::kAmax1, test::kAmax2};

using test::paper_move;

TEST(Trajectory, PaperMoveDuration) {
  // T = sqrt(10 / sqrt(3) * (pi/4) / (386 deg/s^2)) for joint 1 (acceleration-limited),
  // computed here independently of the library.
  const double t_expected = std::sqrt(10.0 / std::sqrt(3.0) * (kPi / 4) / (386.0 * kPi / 180.0));
  const PointToPointMove move = paper_move();
  EXPECT_NEAR(move.duration_s(), t_expected, 1e-14);
  EXPECT_NEAR(move.duration_s(), 0.8204, 5e-5);  // DESIGN.md: T = 0.8204 s to 4 decimals
}

TEST(Trajectory, BoundaryConditions) {
  const double t0 = 0.1;
  const PointToPointMove move = paper_move(t0);
  const double t1 = move.end_time_s();
  EXPECT_DOUBLE_EQ(t1, t0 + move.duration_s());
  for (double t : {t0 - 0.05, t0}) {
    const JointReference r = move.at(t);
    EXPECT_LT((r.q_rad - test::paper_start()).norm(), 1e-15) << t;
    EXPECT_EQ(r.dq_rad_per_s.norm(), 0.0) << t;
    EXPECT_EQ(r.ddq_rad_per_s2.norm(), 0.0) << t;
  }
  for (double t : {t1, t1 + 0.5}) {
    const JointReference r = move.at(t);
    EXPECT_LT((r.q_rad - test::paper_goal()).norm(), 1e-15) << t;
    EXPECT_LT(r.dq_rad_per_s.norm(), 1e-14) << t;
    EXPECT_LT(r.ddq_rad_per_s2.norm(), 1e-13) << t;
  }
  // Midpoint of a quintic: s(1/2) = 1/2.
  const JointReference mid = move.at(t0 + move.duration_s() / 2);
  EXPECT_LT((mid.q_rad - (test::paper_start() + test::paper_goal()) / 2).norm(), 1e-15);
}

TEST(Trajectory, VelocityAndAccelerationAreDerivatives) {
  const PointToPointMove move = paper_move();
  const double h = 1e-6;
  for (int i = 1; i < 50; ++i) {
    const double t = move.duration_s() * i / 50.0;
    const JointReference r = move.at(t), rp = move.at(t + h), rm = move.at(t - h);
    // Central differences: truncation ~h^2 |q'''| ~ 1e-10, round-off ~eps / h ~ 1e-10.
    EXPECT_LT(((rp.q_rad - rm.q_rad) / (2 * h) - r.dq_rad_per_s).norm(), 1e-7);
    EXPECT_LT(((rp.dq_rad_per_s - rm.dq_rad_per_s) / (2 * h) - r.ddq_rad_per_s2).norm(), 1e-6);
  }
}

TEST(Trajectory, LimitsRespectedAndOneActive) {
  const PointToPointMove move = paper_move();
  const double t_move = move.duration_s();
  // Dense scan: no joint exceeds its limits (1e-12 relative slack for round-off).
  Vec2 peak_v = Vec2::Zero(), peak_a = Vec2::Zero();
  for (int i = 0; i <= 20000; ++i) {
    const JointReference r = move.at(t_move * i / 20000.0);
    peak_v = peak_v.cwiseMax(r.dq_rad_per_s.cwiseAbs());
    peak_a = peak_a.cwiseMax(r.ddq_rad_per_s2.cwiseAbs());
  }
  for (int j = 0; j < 2; ++j) {
    EXPECT_LE(peak_v(j), kVmax(j) * (1 + 1e-12)) << "joint " << j;
    EXPECT_LE(peak_a(j), kAmax(j) * (1 + 1e-12)) << "joint " << j;
  }
  // At the analytic peak instants (velocity at tau = 1/2, acceleration at
  // tau = 1/2 - sqrt(3)/6) the binding limit is met to 1e-9 relative: for the
  // paper's move, joint 1's acceleration.
  const Vec2 v_peak = move.at(t_move / 2).dq_rad_per_s.cwiseAbs();
  const Vec2 a_peak = move.at(t_move * (0.5 - std::sqrt(3.0) / 6)).ddq_rad_per_s2.cwiseAbs();
  const double usage = std::max(v_peak.cwiseQuotient(kVmax).maxCoeff(), a_peak.cwiseQuotient(kAmax).maxCoeff());
  EXPECT_NEAR(usage, 1.0, 1e-9);
  EXPECT_NEAR(a_peak(0) / kAmax(0), 1.0, 1e-9);
  EXPECT_LT(v_peak(0) / kVmax(0), 0.5);  // joint 1 is far from its velocity limit
  // Both joints arrive together: joint 2's acceleration peak is below its limit.
  EXPECT_LT(a_peak(1), kAmax(1));
}

TEST(Trajectory, VelocityLimitedMove) {
  // A long move with a generous acceleration limit is velocity-limited:
  // T = 15/8 |d| / vmax.
  const Vec2 start{0, 0}, goal{3.0, 0.5};
  const Vec2 vmax{1.0, 1.0}, amax{1000.0, 1000.0};
  const PointToPointMove move(start, goal, vmax, amax);
  EXPECT_NEAR(move.duration_s(), 15.0 / 8.0 * 3.0, 1e-14);
  EXPECT_NEAR(move.at(move.duration_s() / 2).dq_rad_per_s(0), 1.0, 1e-12);
}

TEST(Trajectory, ExplicitDuration) {
  const double t_min = paper_move().duration_s();
  const PointToPointMove slower(test::paper_start(), test::paper_goal(), kVmax, kAmax, 0.0, 1.5);
  EXPECT_DOUBLE_EQ(slower.duration_s(), 1.5);
  EXPECT_LT(slower.at(1.5 * (0.5 - std::sqrt(3.0) / 6)).ddq_rad_per_s2.cwiseAbs().cwiseQuotient(kAmax).maxCoeff(),
            1.0);
  // Exactly the minimum is accepted.
  EXPECT_NO_THROW(PointToPointMove(test::paper_start(), test::paper_goal(), kVmax, kAmax, 0.0, t_min));
}

TEST(Trajectory, TooShortDurationThrowsNamingTheField) {
  try {
    PointToPointMove(test::paper_start(), test::paper_goal(), kVmax, kAmax, 0.0, 0.5);
    FAIL() << "a duration below the minimum must throw";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].field, "move.duration_s");
    EXPECT_EQ(e.issues()[0].value, "0.5");
    const std::string what = e.what();
    EXPECT_NE(what.find("move.duration_s"), std::string::npos) << what;
    EXPECT_NE(what.find("0.8204"), std::string::npos) << what;  // names the limit
  }
}

TEST(Trajectory, NonPositiveLimitThrows) {
  try {
    PointToPointMove(test::paper_start(), test::paper_goal(), {0.0, 1.0}, kAmax);
    FAIL() << "a zero velocity limit must throw";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].field, "move.max_velocity_rad_per_s[0]");
  }
}

PointToPointMove septic_move(double start_time_s = 0.0) {
  return PointToPointMove(test::paper_start(), test::paper_goal(), kVmax, kAmax, start_time_s, 0.0,
                          MoveProfile::septic);
}

TEST(Trajectory, SepticDurationIsItsOwnClosedForm) {
  // Joint 1 is acceleration-limited: peak |s''| at tau = 1/2 - 1/sqrt(20),
  // computed here from the profile, not from the library's constant.
  const double tau = 0.5 - 1 / std::sqrt(20.0);
  const double peak = 420 * tau * tau * (1 - tau) * (1 - tau) * (1 - 2 * tau);
  const double t_expected = std::sqrt(peak * (kPi / 4) / (386.0 * kPi / 180.0));
  const PointToPointMove move = septic_move();
  EXPECT_NEAR(move.duration_s(), t_expected, 1e-14);
  EXPECT_EQ(move.profile(), MoveProfile::septic);
  // At that instant joint 1 is exactly at its limit; the septic is slower than the quintic.
  EXPECT_NEAR(std::abs(move.at(tau * move.duration_s()).ddq_rad_per_s2(0)), kAmax(0), 1e-9 * kAmax(0));
  EXPECT_GT(move.duration_s(), paper_move().duration_s());
}

TEST(Trajectory, SepticStartsAndEndsWithZeroJerkAndTheQuinticDoesNot) {
  const double t0 = 0.1, eps = 1e-9;
  const Vec2 d = test::paper_goal() - test::paper_start();
  for (const MoveProfile profile : {MoveProfile::quintic, MoveProfile::septic}) {
    const PointToPointMove move(test::paper_start(), test::paper_goal(), kVmax, kAmax, t0, 0.0, profile);
    const double tm = move.duration_s(), t1 = move.end_time_s();
    const JointReference just_after = move.at(t0 + eps * tm);
    const JointReference just_before_end = move.at(t1 - eps * tm);
    if (profile == MoveProfile::quintic) {
      // s'''(0+) = 60: the jerk jumps.
      EXPECT_NEAR(just_after.d3q_rad_per_s3(0), 60 * d(0) / std::pow(tm, 3), 1e-5);
    } else {
      // s'''(0+) = s'''(1-) = 0 and s''''(0+) = 840: continuous jerk, bounded snap.
      EXPECT_LT(just_after.d3q_rad_per_s3.norm(), 1e-5);
      EXPECT_LT(just_before_end.d3q_rad_per_s3.norm(), 1e-5);
      EXPECT_NEAR(just_after.d4q_rad_per_s4(0), 840 * d(0) / std::pow(tm, 4), 1e-3);
    }
    // At rest outside the move: every derivative exactly zero.
    for (double t : {t0 - 0.05, t0, t1, t1 + 0.5}) {
      const JointReference r = move.at(t);
      EXPECT_EQ(r.dq_rad_per_s.norm() + r.ddq_rad_per_s2.norm() + r.d3q_rad_per_s3.norm() + r.d4q_rad_per_s4.norm(),
                0.0)
          << t;
    }
    EXPECT_LT((move.at(t1).q_rad - test::paper_goal()).norm(), 1e-15);
    EXPECT_LT((move.at(t0 + tm / 2).q_rad - (test::paper_start() + test::paper_goal()) / 2).norm(), 1e-15);
  }
}

TEST(Trajectory, JerkAndSnapAreDerivativesForBothProfiles) {
  for (const MoveProfile profile : {MoveProfile::quintic, MoveProfile::septic}) {
    const PointToPointMove move(test::paper_start(), test::paper_goal(), kVmax, kAmax, 0.0, 0.0, profile);
    const double h = 1e-6;
    for (int i = 1; i < 50; ++i) {
      const double t = move.duration_s() * i / 50.0;
      const JointReference r = move.at(t), rp = move.at(t + h), rm = move.at(t - h);
      EXPECT_LT(((rp.q_rad - rm.q_rad) / (2 * h) - r.dq_rad_per_s).norm(), 1e-7);
      EXPECT_LT(((rp.dq_rad_per_s - rm.dq_rad_per_s) / (2 * h) - r.ddq_rad_per_s2).norm(), 1e-6);
      EXPECT_LT(((rp.ddq_rad_per_s2 - rm.ddq_rad_per_s2) / (2 * h) - r.d3q_rad_per_s3).norm(), 1e-5);
      EXPECT_LT(((rp.d3q_rad_per_s3 - rm.d3q_rad_per_s3) / (2 * h) - r.d4q_rad_per_s4).norm(), 1e-4);
    }
  }
}

TEST(Trajectory, ShapedMoveShapesEveryDerivative) {
  const PointToPointMove move = septic_move();
  const PointToPointMove shaped = move.shaped({{0.5, 0.0}, {0.5, 0.02}});
  const double t = 0.3;
  const JointReference a = move.at(t), b = move.at(t - 0.02), s = shaped.at(t);
  EXPECT_LT((s.d3q_rad_per_s3 - 0.5 * (a.d3q_rad_per_s3 + b.d3q_rad_per_s3)).norm(), 1e-12);
  EXPECT_LT((s.d4q_rad_per_s4 - 0.5 * (a.d4q_rad_per_s4 + b.d4q_rad_per_s4)).norm(), 1e-11);
}

// ---- Any number of joints (issue 14 point 5) ----

TEST(TrajectoryOfAnyArm, AFourJointMoveIsSynchronisedAndItsSlowestJointMeetsItsLimit) {
  // Four joints, each with its own distance and limits; joint 2 (index 2)
  // needs the longest time: T = sqrt(peak_a |d| / a_max) = sqrt(10 / sqrt(3) * 1.5 / 2).
  const JointVector start{0.1, -0.4, 0.0, 1.0}, goal{0.6, 0.2, 1.5, 0.8};
  const JointVector vmax{4.0, 4.0, 4.0, 4.0}, amax{20.0, 20.0, 2.0, 5.0};
  const PointToPointMove move(start, goal, vmax, amax);
  ASSERT_EQ(move.joint_count(), 4);
  const double expected = std::sqrt(10.0 / std::sqrt(3.0) * 1.5 / 2.0);
  EXPECT_NEAR(move.duration_s(), expected, 1e-12 * expected);
  const JointReference before = move.at(-0.1), after = move.at(move.duration_s() + 0.1);
  EXPECT_EQ(before.q_rad, start);
  EXPECT_LT((after.q_rad - goal).norm(), 1e-15);  // start + 1 (goal - start)
  EXPECT_EQ(after.dq_rad_per_s, JointVector::Zero(4));
  // Synchronised: every joint is the same fraction of its way at every instant.
  const double h = 1e-6;
  JointVector peak_a = JointVector::Zero(4);
  for (int i = 1; i < 40; ++i) {
    const double t = move.duration_s() * i / 40.0;
    const JointReference r = move.at(t), rp = move.at(t + h), rm = move.at(t - h);
    const JointVector fraction = (r.q_rad - start).cwiseQuotient(goal - start);
    EXPECT_LT((fraction.array() - fraction(0)).abs().maxCoeff(), 1e-12) << "t = " << t;
    EXPECT_LT(((rp.q_rad - rm.q_rad) / (2 * h) - r.dq_rad_per_s).norm(), 1e-7);
    peak_a = peak_a.cwiseMax(r.ddq_rad_per_s2.cwiseAbs());
  }
  const JointReference at_peak = move.at(move.duration_s() * (0.5 - std::sqrt(3.0) / 6));
  EXPECT_NEAR(std::abs(at_peak.ddq_rad_per_s2(2)), amax(2), 1e-9 * amax(2));
  for (int j = 0; j < 4; ++j) EXPECT_LE(peak_a(j), amax(j) * (1 + 1e-12)) << "joint " << j;
}

TEST(TrajectoryOfAnyArm, LimitsOfAnotherJointCountAreRefusedByField) {
  try {
    const PointToPointMove move(JointVector{0.0, 0.0, 0.0}, JointVector{1.0, 1.0, 1.0}, JointVector{1.0, 1.0},
                                JointVector{1.0, 1.0, 1.0});
    ADD_FAILURE() << "two velocity limits for three joints were accepted";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("move.max_velocity_rad_per_s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("one per joint of move.start (3)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flextune
