// The synchronised quintic move (paper section 3.3).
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

QuinticMove paper_move(double start_time_s = 0.0) {
  return QuinticMove(test::paper_start(), test::paper_goal(), kVmax, kAmax, start_time_s);
}

TEST(Trajectory, PaperMoveDuration) {
  // T = sqrt(10 / sqrt(3) * (pi/4) / (386 deg/s^2)) for joint 1 (acceleration-limited),
  // computed here independently of the library.
  const double t_expected = std::sqrt(10.0 / std::sqrt(3.0) * (kPi / 4) / (386.0 * kPi / 180.0));
  const QuinticMove move = paper_move();
  EXPECT_NEAR(move.duration_s(), t_expected, 1e-14);
  EXPECT_NEAR(move.duration_s(), 0.8204, 5e-5);  // DESIGN.md: T = 0.8204 s to 4 decimals
}

TEST(Trajectory, BoundaryConditions) {
  const double t0 = 0.1;
  const QuinticMove move = paper_move(t0);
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
  const QuinticMove move = paper_move();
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
  const QuinticMove move = paper_move();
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
  const QuinticMove move(start, goal, vmax, amax);
  EXPECT_NEAR(move.duration_s(), 15.0 / 8.0 * 3.0, 1e-14);
  EXPECT_NEAR(move.at(move.duration_s() / 2).dq_rad_per_s(0), 1.0, 1e-12);
}

TEST(Trajectory, ExplicitDuration) {
  const double t_min = paper_move().duration_s();
  const QuinticMove slower(test::paper_start(), test::paper_goal(), kVmax, kAmax, 0.0, 1.5);
  EXPECT_DOUBLE_EQ(slower.duration_s(), 1.5);
  EXPECT_LT(slower.at(1.5 * (0.5 - std::sqrt(3.0) / 6)).ddq_rad_per_s2.cwiseAbs().cwiseQuotient(kAmax).maxCoeff(),
            1.0);
  // Exactly the minimum is accepted.
  EXPECT_NO_THROW(QuinticMove(test::paper_start(), test::paper_goal(), kVmax, kAmax, 0.0, t_min));
}

TEST(Trajectory, TooShortDurationThrowsNamingTheField) {
  try {
    QuinticMove(test::paper_start(), test::paper_goal(), kVmax, kAmax, 0.0, 0.5);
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
    QuinticMove(test::paper_start(), test::paper_goal(), {0.0, 1.0}, kAmax);
    FAIL() << "a zero velocity limit must throw";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].field, "move.max_velocity_rad_per_s[0]");
  }
}

}  // namespace
}  // namespace flextune
