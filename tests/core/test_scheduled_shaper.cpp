// The input shaper scheduled along the move (issue 16): its impulses follow
// the pose of the unshaped move (on the paper's arm, its elbow angle; on a
// three-joint arm, q2 and q3). Known answers: with the elbow still
// it is the fixed shaper; its rate and acceleration are the derivatives of
// its reference; it ends at the goal at its end time with the goal's
// shaper, which cancels the goal's modes.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "flextune/errors.hpp"
#include "flextune/input_shaper.hpp"
#include "flextune/prepared_law.hpp"
#include "flextune/scenario.hpp"
#include "flextune/simulation.hpp"
#include "paper_robot.hpp"
#include "planar_arms.hpp"

namespace flextune {
namespace {

ControllerModel paper_model() { return make_controller_model(RobotModel(test::paper_robot_parameters()), {}); }

PointToPointMove move_between(const Vec2& start, const Vec2& goal) {
  return PointToPointMove(start, goal, {test::kVmax1, test::kVmax2}, {test::kAmax1, test::kAmax2});
}

InputShaperSettings shaper(ShaperKind kind, ShaperPose pose) {
  InputShaperSettings s;
  s.kind = kind;
  s.pose = pose;
  return s;
}

TEST(ScheduledShaper, WithTheElbowStillItIsTheFixedShaper) {
  const ControllerModel model = paper_model();
  const PointToPointMove shoulder_only = move_between({0.0, -1.2}, {1.0, -1.2});
  for (const ShaperKind kind : {ShaperKind::zv, ShaperKind::zvd, ShaperKind::ei}) {
    const PointToPointMove fixed = shape_move_for_law(shoulder_only, shaper(kind, ShaperPose::start), model);
    const PointToPointMove scheduled = shape_move_for_law(shoulder_only, shaper(kind, ShaperPose::scheduled), model);
    ASSERT_TRUE(scheduled.shaper_is_scheduled());
    EXPECT_NEAR(scheduled.end_time_s(), fixed.end_time_s(), 1e-15);
    for (double t = 0; t <= fixed.end_time_s() + 0.01; t += 0.0037) {
      const JointReference a = fixed.at(t), b = scheduled.at(t);
      EXPECT_LT((a.q_rad - b.q_rad).norm(), 1e-14) << t;
      EXPECT_LT((a.dq_rad_per_s - b.dq_rad_per_s).norm(), 1e-12) << t;
      EXPECT_LT((a.ddq_rad_per_s2 - b.ddq_rad_per_s2).norm(), 1e-9) << t;
    }
  }
}

TEST(ScheduledShaper, ItsRateAndAccelerationAreTheDerivativesOfItsReference) {
  // The paper's move: q2 from -90 deg to -57.3 deg, the modes from 22.8 / 62.2 Hz to 21.7 / 70.1 Hz.
  const ControllerModel model = paper_model();
  const PointToPointMove move = shape_move_for_law(move_between(test::paper_start(), test::paper_goal()),
                                                   shaper(ShaperKind::zvd, ShaperPose::scheduled), model);
  constexpr double h = 1e-6;  // s
  double worst_rate = 0, worst_acceleration = 0, peak_rate = 0, peak_acceleration = 0;
  for (double t = 0.001; t < move.end_time_s(); t += 0.0113) {
    const JointReference r = move.at(t), before = move.at(t - h), after = move.at(t + h);
    worst_rate = std::max(worst_rate, ((after.q_rad - before.q_rad) / (2 * h) - r.dq_rad_per_s).lpNorm<Eigen::Infinity>());
    worst_acceleration = std::max(worst_acceleration, ((after.dq_rad_per_s - before.dq_rad_per_s) / (2 * h) -
                                                       r.ddq_rad_per_s2).lpNorm<Eigen::Infinity>());
    peak_rate = std::max(peak_rate, r.dq_rad_per_s.lpNorm<Eigen::Infinity>());
    peak_acceleration = std::max(peak_acceleration, r.ddq_rad_per_s2.lpNorm<Eigen::Infinity>());
  }
  std::cout << "rate vs difference of q: " << worst_rate << " rad/s of " << peak_rate
            << "; acceleration vs difference of dq: " << worst_acceleration << " rad/s^2 of " << peak_acceleration << "\n";
  EXPECT_LT(worst_rate, 1e-6 * peak_rate);
  EXPECT_LT(worst_acceleration, 1e-5 * peak_acceleration);
}

/// Its impulses at the goal are the goal-tuned shaper's, and end the move as
/// late; it rests at the goal from then on; before, it differs.
void expect_ends_at_the_goal_with_the_goals_shaper(const ControllerModel& model, const PointToPointMove& plain) {
  const PointToPointMove scheduled = shape_move_for_law(plain, shaper(ShaperKind::zv, ShaperPose::scheduled), model);
  const PointToPointMove at_goal = shape_move_for_law(plain, shaper(ShaperKind::zv, ShaperPose::goal), model);
  ASSERT_EQ(scheduled.shaper().size(), at_goal.shaper().size());
  EXPECT_NEAR(scheduled.end_time_s(), at_goal.end_time_s(), 1e-15);
  const auto goal_modes = model_modes(model, plain.goal());
  for (size_t m = 0; m < 2; ++m) EXPECT_LT(residual_vibration(scheduled.shaper(), goal_modes[m]), 1e-12);  // the two lowest
  for (const double t : {scheduled.end_time_s(), scheduled.end_time_s() + 0.5}) {
    const JointReference r = scheduled.at(t);
    EXPECT_LT((r.q_rad - plain.goal()).norm(), 1e-14) << t;
    EXPECT_LT(r.dq_rad_per_s.norm(), 1e-12) << t;
    EXPECT_LT(r.ddq_rad_per_s2.norm(), 1e-9) << t;
  }
  // Before it ends the scheduled reference differs from the goal-tuned one (its early impulses follow the start's modes).
  EXPECT_GT((scheduled.at(0.3).q_rad - at_goal.at(0.3).q_rad).norm(), 1e-7);
}

TEST(ScheduledShaper, EndsAtTheGoalWithTheGoalsShaper) {
  expect_ends_at_the_goal_with_the_goals_shaper(paper_model(), move_between(test::paper_start(), test::paper_goal()));
}

TEST(ScheduledShaper, FollowsThePoseOfAThreeJointArm) {
  // Its modes depend on q2 and q3: the schedule follows the pose along the move's line.
  const ControllerModel model = make_controller_model(RobotModel(test::three_joint_robot()), {});
  const PointToPointMove plain(JointVector{kPi / 2, -kPi / 2, 0.0}, JointVector{3 * kPi / 4, -1.0, 0.6},
                               JointVector::Constant(3, 3.0), JointVector::Constant(3, 20.0));
  expect_ends_at_the_goal_with_the_goals_shaper(model, plain);
  // With only joint 3 moving the modes still change: the schedule is not the start's shaper.
  const PointToPointMove wrist_only(JointVector{0.0, -1.0, -0.8}, JointVector{0.0, -1.0, 0.8},
                                    JointVector::Constant(3, 3.0), JointVector::Constant(3, 20.0));
  const PointToPointMove scheduled = shape_move_for_law(wrist_only, shaper(ShaperKind::zv, ShaperPose::scheduled), model);
  const PointToPointMove at_start = shape_move_for_law(wrist_only, shaper(ShaperKind::zv, ShaperPose::start), model);
  EXPECT_GT(std::abs(scheduled.end_time_s() - at_start.end_time_s()), 1e-6);
}

TEST(ScheduledShaper, RunsWithALawAndTheFlatnessLawRefusesIt) {
  Scenario s = test::paper_scenario(LawKind::feedforward_pd, 0.103);
  s.timing.mode = TimingMode::continuous;
  for (const ShaperPose pose : {ShaperPose::start, ShaperPose::goal, ShaperPose::scheduled}) {
    s.laws[0].input_shaper = shaper(ShaperKind::zv, pose);
    const LawResult run = simulate_law(s, 0, {false, {}});
    EXPECT_EQ(run.status, RunStatus::ok);
    std::cout << "ZV tuned " << (pose == ShaperPose::start ? "at the start" : pose == ShaperPose::goal ? "at the goal" : "scheduled")
              << ": max |ex| " << run.metrics.max_abs_ex_m * 1e3 << " mm, time to 1 um "
              << run.metrics.time_to_precision_s.value_or(-1) << " s\n";
  }
  s.laws[0].kind = LawKind::flatness;
  try {
    validate_scenario(s);
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.issues()[0].field, "laws[0].input_shaper.pose");
    EXPECT_EQ(e.issues()[0].value, "scheduled");
  }
}

}  // namespace
}  // namespace flextune
