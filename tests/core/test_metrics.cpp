// MetricsAccumulator on hand-made sample sequences with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flextune/kinematics.hpp"
#include "flextune/metrics.hpp"

namespace flextune {
namespace {

Sample make_sample(double t, const Point3& goal, const Point3& tip_error) {
  Sample s(kJoints);
  s.t_s = t;
  s.tip_desired = goal;
  s.tip = goal + tip_error;
  return s;
}

TEST(Metrics, TheJointAndTipErrorsShareOneSign) {
  // Issue 14 point 4: both are what is minus what was asked for, so to first
  // order the tip error is J(qe) times the joint error.
  const Vec2 lengths(0.324489, 0.275019);
  const Vec2 qd(0.3, -1.1);
  for (const Vec2& offset : {Vec2(1e-6, 0), Vec2(0, -1e-6), Vec2(-7e-7, 4e-7)}) {
    Sample s(kJoints);
    s.qd = qd;
    s.qe = qd + offset;
    const Vec2 desired = forward_kinematics(lengths, s.qd), actual = forward_kinematics(lengths, s.qe);
    s.tip_desired = {desired(0), desired(1), 0.0};
    s.tip = {actual(0), actual(1), 0.0};
    const Vec2 predicted = kinematic_jacobian(lengths, s.qe) * s.joint_error();
    EXPECT_LT((s.joint_error() - offset).norm(), 1e-15);
    // The second-order remainder is O(|offset|) of the first-order term.
    EXPECT_LT((s.tip_error().head<2>() - predicted).norm(), 1e-5 * predicted.norm()) << s.tip_error().transpose();
  }
}

TEST(Metrics, KnownSequence) {
  const Point3 goal{10.0, -2.0, 0.0};
  // Tip errors with norms 5, 1, 2, 0.5, 0.1 at t = 0.5, 0.75, 1.0, 1.25, 1.5 s.
  const std::vector<Point3> errors{{3.0, -4.0, 0.0}, {0.0, 1.0, 0.0}, {-2.0, 0.0, 0.0}, {0.0, 0.5, 0.0}, {-0.06, 0.08, 0.0}};
  const std::vector<double> norms{5.0, 1.0, 2.0, 0.5, 0.1};
  // 5 % of a 30 m move is 1.5 m: outside at 0.5 s and 1.0 s -> settles at 1.0 s.
  // Precision band 0.3 m: outside up to 1.25 s (0.5 > 0.3) -> 1.25 s.
  MetricsAccumulator acc(goal, 30.0, 0.3, kJoints);
  for (size_t k = 0; k < errors.size(); ++k) {
    Sample s = make_sample(0.5 + 0.25 * static_cast<double>(k), goal, errors[k]);
    s.qd = {1.0, 2.0};
    s.qe = s.qd + Vec2{0.1 * static_cast<double>(k), -0.2};  // |qd - qe| = 0.1 k, 0.2
    s.q = s.qe + Vec2{k == 2 ? -0.03 : 0.01, 0.02};          // deflection
    acc.add(s);
  }
  const LawMetrics m = acc.finish();
  EXPECT_EQ(m.samples, 5);
  EXPECT_DOUBLE_EQ(m.max_abs_ex_m, 3.0);
  EXPECT_DOUBLE_EQ(m.max_abs_ey_m, 4.0);
  // Mean and sample standard deviation (n - 1), two-pass here.
  double mean = 0;
  for (double v : norms) mean += v / 5;
  double var = 0;
  for (double v : norms) var += (v - mean) * (v - mean) / 4;
  EXPECT_NEAR(mean, 1.72, 1e-15);
  EXPECT_NEAR(m.mean_tip_error_m, mean, 1e-14);
  EXPECT_NEAR(m.std_tip_error_m, std::sqrt(var), 1e-14);
  EXPECT_NEAR(m.std_tip_error_m, std::sqrt(15.468 / 4), 1e-12);
  // Joint errors 0, 0.1, 0.2, 0.3, 0.4 (mean 0.2, std sqrt(0.025)) and 0.2 constant.
  EXPECT_NEAR(m.mean_abs_joint_error_rad(0), 0.2, 1e-15);
  EXPECT_NEAR(m.std_joint_error_rad(0), std::sqrt(0.025), 1e-14);
  EXPECT_NEAR(m.mean_abs_joint_error_rad(1), 0.2, 1e-15);
  EXPECT_NEAR(m.std_joint_error_rad(1), 0.0, 1e-14);
  EXPECT_NEAR(m.peak_deflection_rad(0), 0.03, 1e-15);
  EXPECT_NEAR(m.peak_deflection_rad(1), 0.02, 1e-15);
  ASSERT_TRUE(m.time_to_precision_s.has_value());
  EXPECT_DOUBLE_EQ(*m.time_to_precision_s, 1.25);
  ASSERT_TRUE(m.settling_time_5pct_s.has_value());
  EXPECT_DOUBLE_EQ(*m.settling_time_5pct_s, 1.0);
  EXPECT_NEAR(m.final_tip_error_m, 0.1, 1e-15);
}

TEST(Metrics, NeverWhenTheLastSampleIsOutside) {
  const Point3 goal{0.0, 0.0, 0.0};
  MetricsAccumulator acc(goal, 1.0, 1e-6, kJoints);
  acc.add(make_sample(0.0, goal, {0.0, 0.0, 0.0}));
  acc.add(make_sample(0.1, goal, {5e-7, 0.0, 0.0}));
  acc.add(make_sample(0.2, goal, {0.0, 0.2, 0.0}));  // outside both bands (5 % of 1 m = 0.05 m)
  const LawMetrics m = acc.finish();
  EXPECT_FALSE(m.time_to_precision_s.has_value());
  EXPECT_FALSE(m.settling_time_5pct_s.has_value());
  EXPECT_FALSE(m.time_to_goal_precision_s.has_value());
  EXPECT_DOUBLE_EQ(m.final_tip_error_m, 0.2);
}

TEST(Metrics, AlwaysInsideSettlesAtTheFirstSample) {
  const Point3 goal{0.3, 0.4, 0.0};
  MetricsAccumulator acc(goal, 1.0, 1e-6, kJoints);
  for (int k = 0; k < 10; ++k) acc.add(make_sample(0.25 + 0.1 * k, goal, {1e-7, -1e-7, 0.0}));
  const LawMetrics m = acc.finish();
  ASSERT_TRUE(m.time_to_precision_s.has_value());
  EXPECT_DOUBLE_EQ(*m.time_to_precision_s, 0.25);
  ASSERT_TRUE(m.settling_time_5pct_s.has_value());
  EXPECT_DOUBLE_EQ(*m.settling_time_5pct_s, 0.25);
  EXPECT_NEAR(m.std_tip_error_m, 0.0, 1e-20);
}

TEST(Metrics, BandEdgeAndReentry) {
  // A sample exactly on the band counts as inside (|e| > band is outside);
  // leaving the band again later moves the time to precision.
  const Point3 goal{0.0, 0.0, 0.0};
  MetricsAccumulator acc(goal, 100.0, 0.5, kJoints);
  acc.add(make_sample(0.0, goal, {1.0, 0.0, 0.0}));
  acc.add(make_sample(1.0, goal, {0.5, 0.0, 0.0}));  // on the edge: inside
  acc.add(make_sample(2.0, goal, {0.0, 0.6, 0.0}));  // outside again
  acc.add(make_sample(3.0, goal, {0.0, 0.1, 0.0}));
  const LawMetrics m = acc.finish();
  ASSERT_TRUE(m.time_to_precision_s.has_value());
  EXPECT_DOUBLE_EQ(*m.time_to_precision_s, 2.0);
}

TEST(Metrics, ATipErrorOutOfThePlaneCountsInEveryTipMetric) {
  // A spatial arm's tip error (0, 0, -0.3) then (0.4, 0, 0.3): |e| 0.3 and 0.5.
  const Point3 goal{0.5, 0.0, 0.2};
  MetricsAccumulator acc(goal, 1.0, 1e-6, kJoints);
  acc.add(make_sample(0.0, goal, {0.0, 0.0, -0.3}));
  acc.add(make_sample(0.1, goal, {0.4, 0.0, 0.3}));
  const LawMetrics m = acc.finish();
  EXPECT_DOUBLE_EQ(m.max_abs_ex_m, 0.4);
  EXPECT_DOUBLE_EQ(m.max_abs_ey_m, 0.0);
  EXPECT_DOUBLE_EQ(m.max_abs_ez_m, 0.3);
  EXPECT_NEAR(m.mean_tip_error_m, 0.4, 1e-15);
  EXPECT_NEAR(m.final_tip_error_m, 0.5, 1e-15);
}

TEST(Metrics, SettlingUsesDistanceToGoalNotTrackingError) {
  // Tracking is perfect (tip = desired) while the desired tip is still far
  // from the goal: settling to 5 % waits for the tip to reach the goal.
  const Point3 goal{1.0, 0.0, 0.0};
  MetricsAccumulator acc(goal, 1.0, 1e-6, kJoints);  // 5 % band = 0.05 m
  for (int k = 0; k <= 10; ++k) {
    Sample s(kJoints);
    s.t_s = 0.1 * k;
    s.tip_desired = {0.1 * k, 0.0, 0.0};
    s.tip = s.tip_desired;
    acc.add(s);
  }
  const LawMetrics m = acc.finish();
  ASSERT_TRUE(m.time_to_precision_s.has_value());
  EXPECT_DOUBLE_EQ(*m.time_to_precision_s, 0.0);
  ASSERT_TRUE(m.settling_time_5pct_s.has_value());
  EXPECT_NEAR(*m.settling_time_5pct_s, 0.9, 1e-15);  // at 0.9 s the tip is 0.1 m away
}

TEST(Metrics, TimeToGoalPrecision) {
  // The paper's "time for a precision of 1 um" (Table 4) counts the move: it
  // is the last instant the tip is farther than the band from the goal.
  const Point3 goal{0.2, 0.3, 0.0};
  MetricsAccumulator acc(goal, 1.0, 1e-6, kJoints);
  // Distances to the goal 1e-3, 2e-6, 5e-7, 1.5e-6 (outside again), 1e-7, 0 m at t = 0.1 .. 0.6 s.
  const std::vector<double> distance{1e-3, 2e-6, 5e-7, 1.5e-6, 1e-7, 0.0};
  for (size_t k = 0; k < distance.size(); ++k) {
    Sample s(kJoints);
    s.t_s = 0.1 * static_cast<double>(k + 1);
    s.tip = goal + Point3{0.0, distance[k], 0.0};
    s.tip_desired = s.tip;  // perfect tracking: only the goal band is crossed
    acc.add(s);
  }
  const LawMetrics m = acc.finish();
  ASSERT_TRUE(m.time_to_goal_precision_s.has_value());
  EXPECT_NEAR(*m.time_to_goal_precision_s, 0.4, 1e-15);
  ASSERT_TRUE(m.time_to_precision_s.has_value());
  EXPECT_NEAR(*m.time_to_precision_s, 0.1, 1e-15);  // tracking error 0 throughout: the first sample
  MetricsAccumulator away(goal, 1.0, 1e-6, kJoints);
  Sample s(kJoints);
  s.tip = goal + Point3{2e-6, 0.0, 0.0};
  s.tip_desired = s.tip;
  away.add(s);
  EXPECT_FALSE(away.finish().time_to_goal_precision_s.has_value());
}

}  // namespace
}  // namespace flextune
