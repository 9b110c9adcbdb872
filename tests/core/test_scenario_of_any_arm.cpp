// Scenarios of any arm (issue 14 point 5): every per-joint setting of a
// scenario (move, limits, gains, motor inertia, notch) has one entry per
// joint of its robot; the laws that take any arm run on a three-joint robot
// with the known answer of the exact model (MBC tracks it to integration
// noise, and its linearised loop has the error poles of its gains on every
// joint; the flatness law follows it too); what is written for two links
// says so by field.

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <string>

#include "flextune/errors.hpp"
#include "flextune/gains.hpp"
#include "flextune/input_shaper.hpp"
#include "flextune/linearization.hpp"
#include "flextune/modal.hpp"
#include "flextune/scenario.hpp"
#include "flextune/shaper_robustness.hpp"
#include "flextune/simulation.hpp"
#include "paper_robot.hpp"
#include "planar_arms.hpp"
#include "validation_issues.hpp"

namespace flextune {
namespace {

/// A joint move of the three-joint robot: the paper's move on joints 1 and
/// 2, and 0.6 rad on joint 3; continuous timing, 1.5 s.
Scenario three_joint_scenario(LawKind kind, double tr5_s) {
  Scenario s = test::paper_scenario(kind, tr5_s);
  s.robot = test::three_joint_robot();
  s.move.start = JointVector{kPi / 2, -kPi / 2, 0.0};
  s.move.goal = JointVector{3 * kPi / 4, -1.0, 0.6};
  s.move.max_velocity_rad_per_s = s.move.max_acceleration_rad_per_s2 = JointVector::Zero(3);
  s.plant.motor_inertia_kg_m2 = JointVector::Zero(3);
  s.laws[0].notch.frequency_Hz = JointVector::Zero(3);  // the struct's default is the paper's two
  s.timing.mode = TimingMode::continuous;
  s.duration_s = 1.5;
  return s;
}

std::vector<ValidationIssue> issues_of(const Scenario& s) {
  return test::issues_thrown_by([&] { validate_scenario(s); });
}

const ValidationIssue* issue_at(const std::vector<ValidationIssue>& issues, const std::string& field) {
  const auto it = std::find_if(issues.begin(), issues.end(), [&](const auto& i) { return i.field == field; });
  return it == issues.end() ? nullptr : &*it;
}

/// Not on a temporary: the pointer would outlive the vector (ASan found one).
const ValidationIssue* issue_at(std::vector<ValidationIssue>&& issues, const std::string& field) = delete;

double max_cartesian_error(const LawResult& r) { return std::max(r.metrics.max_abs_ex_m, r.metrics.max_abs_ey_m); }

TEST(ScenarioOfAnyArm, TheExactModelTracksAThreeJointArmAndTheRigidLawDoesNot) {
  Scenario s = three_joint_scenario(LawKind::mbc, 0.05);
  LawSettings rigid = s.laws[0];
  rigid.kind = LawKind::rigid;
  s.laws.push_back(rigid);
  const SimulationResult result = simulate(s);
  ASSERT_EQ(result.laws.size(), 2u);
  for (const LawResult& law : result.laws) {
    ASSERT_EQ(law.status, RunStatus::ok) << law.label << ": " << law.diverged_reason;
    ASSERT_FALSE(law.series.empty());
    EXPECT_EQ(law.series.front().joint_count(), 3);
    EXPECT_EQ(law.metrics.peak_deflection_rad.size(), 3);
    EXPECT_EQ(law.gains.kp, computed_torque_gains(0.05, 3).kp);
  }
  // MBC inverts the flexible model it is given, here the plant's own: what
  // is left is integration noise (the paper's two joints leave 7e-10 m).
  const LawResult& mbc = result.laws[0];
  const LawResult& rigid_result = result.laws[1];
  EXPECT_LT(max_cartesian_error(mbc), 1e-8);
  // The rigid law ignores the deflection that every joint's torque causes.
  EXPECT_GT(max_cartesian_error(rigid_result), 1e-6);
  EXPECT_GT(max_cartesian_error(rigid_result), 1000 * max_cartesian_error(mbc));
}

TEST(ScenarioOfAnyArm, Eq10TakesGivenA11AndC11OnAnyArm) {
  Scenario s = three_joint_scenario(LawKind::feedforward_pd, 0.1);
  s.laws[0].a11_kg_m2 = 2.5;
  s.laws[0].c11_N_m_s = 4.0;
  const LawResult r = simulate_law(s, 0);
  ASSERT_EQ(r.status, RunStatus::ok) << r.diverged_reason;
  const double wd = 5.0 / 0.1;  // eq. 10, rad/s
  EXPECT_EQ(r.gains.kp, JointVector::Constant(3, 2.5 * wd * wd));
  EXPECT_EQ(r.gains.kd, JointVector::Constant(3, 2 * 2.5 * wd - 4.0));
}

TEST(ScenarioOfAnyArm, SampledMbcOnAThreeJointArmConvergesWithTheControlRate) {
  // Sampled MBC takes dd^/dt from the previous tick's torque: an O(h)
  // error that halves when the rate doubles, and vanishes continuous.
  // Without dry friction: with it, sampled MBC chatters about the dead zone
  // from tick to tick (issue 14 point 8), and the chatter, not h, sets the
  // error (99 um at 10 kHz, 128 um at 20 kHz on this arm).
  double error_at_10kHz = 0;
  for (const double rate_Hz : {10000.0, 20000.0}) {
    Scenario s = three_joint_scenario(LawKind::mbc, 0.05);
    s.timing.mode = TimingMode::sampled;
    s.timing.rate_Hz = rate_Hz;
    s.plant.dry_friction = false;
    const LawResult r = simulate_law(s, 0);
    ASSERT_EQ(r.status, RunStatus::ok) << rate_Hz << " Hz: " << r.diverged_reason;
    EXPECT_EQ(r.integrator_method, IntegrationMethod::fixed_step);
    const double error = max_cartesian_error(r);
    ::testing::Test::RecordProperty(rate_Hz == 10000.0 ? "max_tip_error_m_at_10kHz" : "max_tip_error_m_at_20kHz",
                                    format_number(error));
    if (rate_Hz == 10000.0) {
      error_at_10kHz = error;
      EXPECT_GT(error, 1e-6);
      EXPECT_LT(error, 1e-3);
    } else {
      // Recorded (--gtest_output=xml): 8.49 um at 10 kHz, 4.24 um at 20 kHz.
      EXPECT_NEAR(error / error_at_10kHz, 0.5, 0.05);
    }
  }
}

TEST(ScenarioOfAnyArm, EveryPerJointSettingHasOneEntryPerJoint) {
  Scenario s = three_joint_scenario(LawKind::mbc, 0.05);
  EXPECT_TRUE(issues_of(s).empty());
  s.move.start = JointVector{0.0, 0.0};
  s.move.max_velocity_rad_per_s = JointVector::Zero(2);
  s.plant.motor_inertia_kg_m2 = JointVector::Zero(2);
  s.laws[0].gains = Gains{JointVector{1.0, 1.0}, JointVector{1.0, 1.0, 1.0}};
  s.laws[0].notch.frequency_Hz = JointVector{80.0, 0.0};
  const auto issues = issues_of(s);
  for (const char* field : {"move.start", "move.max_velocity_rad_per_s", "plant.motor_inertia_kg_m2",
                            "laws[0].gains.kp", "laws[0].notch.frequency_Hz"}) {
    const ValidationIssue* issue = issue_at(issues, field);
    ASSERT_NE(issue, nullptr) << field;
    EXPECT_EQ(issue->value, "2 entries") << field;
    EXPECT_EQ(issue->limit, "must have one per joint (3)") << field;
  }
  EXPECT_EQ(issue_at(issues, "laws[0].gains.kd"), nullptr);  // its three entries are right
  // Mixed motor inertias are refused on any count, naming every joint's value.
  Scenario mixed = three_joint_scenario(LawKind::mbc, 0.05);
  mixed.plant.motor_inertia_kg_m2 = JointVector{1e-3, 1e-3, 0.0};
  const auto mixed_issues = issues_of(mixed);
  const ValidationIssue* jm = issue_at(mixed_issues, "plant.motor_inertia_kg_m2");
  ASSERT_NE(jm, nullptr);
  EXPECT_EQ(jm->value, "0.001, 0.001, 0");
  EXPECT_EQ(jm->limit, "must be zero on every joint (reduced order) or positive on every joint (full order)");
}

TEST(ScenarioOfAnyArm, EqTenGivesEachJointItsOwnGainsFromItsAiiAndCii) {
  // On the three-joint chain the outer link alone turns about joint 3, so
  // a_33 = m3 Lc3^2 + I3 at every pose and c_3 has no dq3 in it (c_33 = 0):
  // Kp_3 = a_33 wd^2 and Kd_3 = 2 a_33 wd exactly. Joints 1 and 2 take the
  // largest A_ii and |d c_i / d dq_i| along the move, which is larger.
  const double tr5 = 0.1, wd = 5 / tr5;
  for (const LawKind kind : {LawKind::feedforward_pd, LawKind::flatness}) {
    const Gains gains = resolve_law_gains(three_joint_scenario(kind, tr5), 0);
    const double a33 = 1.5 * 0.05 * 0.05 + 0.004;
    EXPECT_NEAR(gains.kp(2), a33 * wd * wd, 1e-12 * a33 * wd * wd);
    EXPECT_NEAR(gains.kd(2), 2 * a33 * wd, 1e-9 * a33 * wd);
    EXPECT_GT(gains.kp(0), gains.kp(1));
    EXPECT_GT(gains.kp(1), gains.kp(2));
    // kd_i = 2 a_ii wd - c_ii with c_ii >= 0: at most 2 kp_i / wd.
    for (int i = 0; i < 2; ++i) EXPECT_LE(gains.kd(i), 2 * gains.kp(i) / wd * (1 + 1e-12));
  }
  // The paper's arm keeps the paper's rule: joint 1's a11 and c11 for both joints.
  const Gains paper = resolve_law_gains(test::paper_scenario(LawKind::feedforward_pd, 0.103), 0);
  EXPECT_EQ(paper.kp(0), paper.kp(1));
  EXPECT_EQ(paper.kd(0), paper.kd(1));
}

TEST(ScenarioOfAnyArm, WhatIsWrittenForTwoLinksIsRefusedByFieldOnOtherArms) {
  const auto refused = [](Scenario s, const std::string& field) {
    const auto issues = issues_of(s);
    const ValidationIssue* issue = issue_at(issues, field);
    EXPECT_NE(issue, nullptr) << field;
    if (issue != nullptr) {
      EXPECT_NE(issue->limit.find("this robot has 3 joints"), std::string::npos) << issue->limit;
    }
  };
  Scenario coupled = three_joint_scenario(LawKind::rigid, 0.05);
  coupled.laws[0].model_coupling_com_distance_m = 0.1;
  refused(coupled, "laws[0].model_coupling_com_distance_m");
  Scenario cartesian = three_joint_scenario(LawKind::mbc, 0.05);
  cartesian.move.space = MoveSpace::cartesian;
  cartesian.move.start = JointVector{0.3, 0.3};
  cartesian.move.goal = JointVector{0.2, 0.4};
  refused(cartesian, "move.space");
}

TEST(ScenarioOfAnyArm, TheFlatnessLawTracksAThreeJointArmOnAnExactModel) {
  // Its feedforward is the arm's inverse dynamics and their time derivatives
  // (Newton-Euler on Taylor jets), so on an exact model without dry friction
  // only the series cut of the deflection's inverse is left (the paper's arm:
  // 17 nm, tests/core/test_flatness_law.cpp).
  Scenario s = three_joint_scenario(LawKind::flatness, 0.1);
  s.move.profile = MoveProfile::septic;
  s.plant.dry_friction = false;
  s.laws[0].a11_kg_m2 = 2.5;  // eq. 10 from given a11 and c11: the scan is the paper's two links'
  s.laws[0].c11_N_m_s = 4.0;
  LawSettings ff = s.laws[0];
  ff.kind = LawKind::feedforward_pd;
  s.laws.push_back(ff);
  const LawResult flat = simulate_law(s, 0, {false, {}});
  const LawResult pd = simulate_law(s, 1, {false, {}});
  ASSERT_EQ(flat.status, RunStatus::ok) << flat.diverged_reason;
  ASSERT_EQ(pd.status, RunStatus::ok) << pd.diverged_reason;
  ::testing::Test::RecordProperty("flatness_max_tip_error_m", format_number(max_cartesian_error(flat)));
  ::testing::Test::RecordProperty("feedforward_pd_max_tip_error_m", format_number(max_cartesian_error(pd)));
  EXPECT_LT(max_cartesian_error(flat), 1e-7);
  EXPECT_GT(max_cartesian_error(pd), 1000 * max_cartesian_error(flat));
}

TEST(ScenarioOfAnyArm, AScheduledShaperRunsOnAThreeJointArm) {
  Scenario s = three_joint_scenario(LawKind::mbc, 0.05);
  s.laws[0].input_shaper.kind = ShaperKind::zv;
  s.laws[0].input_shaper.pose = ShaperPose::scheduled;
  EXPECT_TRUE(issues_of(s).empty());
  const LawResult r = simulate_law(s, 0, {false, {}});
  ASSERT_EQ(r.status, RunStatus::ok) << r.diverged_reason;
  EXPECT_LT(r.metrics.final_tip_error_m, 1e-8);
}

TEST(ScenarioOfAnyArm, MbcWithAnExactModelHasTheErrorPolesOfItsGainsOnEveryJoint) {
  // As for the paper's two joints (Linearization.MbcWithAnExactModel...):
  // the link error obeys e'' + kd e' + kp e = 0 on each joint (eq. 7).
  Scenario s = three_joint_scenario(LawKind::mbc, 0.05);
  s.plant.dry_friction = false;
  const LinearModel model = linearize_law(s, 0);
  ASSERT_TRUE(model.stable);
  EXPECT_LT(model.equilibrium_residual, 1e-9);
  ASSERT_EQ(model.state_names.size(), 12u);  // qe, dqe, q (Jm = 0) and MBC's d^, three each
  EXPECT_EQ(model.state_names[8], "q3 (rad)");
  EXPECT_EQ(model.state_names[11], "d^3 (rad)");
  EXPECT_EQ(model.pose_rad, s.move.goal);
  const double wd = 5.0 / 0.05;  // eq. 9: kp = wd^2, kd = 2 wd: a double root at -wd per joint
  int near_wd = 0;
  for (const Pole& p : model.poles) near_wd += std::abs(p.s - std::complex<double>(-wd, 0)) < 1e-3 * wd ? 1 : 0;
  EXPECT_EQ(near_wd, 6);
  // The loop broken at joint 3's motor torque, and no joint 4.
  const TorqueLoop loop = linearize_torque_loop(s, 0, 2);
  EXPECT_EQ(loop.joint, 2);
  EXPECT_EQ(loop.input.size(), 12);
  const auto fourth = test::issues_thrown_by([&] { (void)linearize_torque_loop(s, 0, 3); });
  ASSERT_EQ(fourth.size(), 1u);
  EXPECT_EQ(fourth[0].field, "joint");
  EXPECT_EQ(fourth[0].limit, "must be 1 to 3");
  // A pose of another arm is refused by size.
  LinearizationPoint two_angles;
  two_angles.pose_rad = JointVector{0.1, 0.2};
  const auto pose = test::issues_thrown_by([&] { (void)linearize_law(s, 0, two_angles); });
  ASSERT_EQ(pose.size(), 1u);
  EXPECT_EQ(pose[0].field, "point.pose_rad");
}

TEST(ScenarioOfAnyArm, TheLockedMotorModesOfAnyArmSolveKPhiEqualsW2APhi) {
  // One link: w = sqrt(k / (m Lc^2 + I)), the spring and the link's inertia about its axis.
  const ArmModes one = locked_motor_modes(JointMatrix::Constant(1, 1, 0.5), JointVector{2000.0});
  EXPECT_NEAR(one.frequencies_Hz(0), std::sqrt(2000.0 / 0.5) / (2 * kPi), 1e-12);
  // Three joints: each mode solves the eigenproblem, ascending.
  const RobotModel robot(test::three_joint_robot());
  const ControllerModel model = make_controller_model(robot, {});
  const JointVector pose{0.3, -1.1, 0.7};
  const JointMatrix a = model.arm->mass_matrix(pose);
  const ArmModes modes = locked_motor_modes(a, model.stiffness);
  ASSERT_EQ(modes.frequencies_Hz.size(), 3);
  for (int i = 0; i < 3; ++i) {
    const double w = 2 * kPi * modes.frequencies_Hz(i);
    const JointVector phi = modes.mode_shapes.col(i);
    EXPECT_LT((model.stiffness.asDiagonal() * phi - w * w * (a * phi)).norm(), 1e-9 * (model.stiffness.asDiagonal() * phi).norm());
    if (i > 0) {
      EXPECT_GT(modes.frequencies_Hz(i), modes.frequencies_Hz(i - 1));
    }
  }
  // A ZVD shaper on both lowest modes of the law's model leaves none of their vibration (its design).
  Scenario s = three_joint_scenario(LawKind::rigid, 0.05);
  s.laws[0].input_shaper.kind = ShaperKind::zvd;
  s.laws[0].input_shaper.modes = ShaperModes::both;
  s.laws[0].input_shaper.pose = ShaperPose::goal;
  const auto shaper_modes = model_modes(model, s.move.goal);
  ASSERT_EQ(shaper_modes.size(), 3u);
  const auto impulses = shaper_for_law(s.laws[0].input_shaper, model, s.move.goal);
  EXPECT_LT(residual_vibration(impulses, shaper_modes[0]), 1e-9);
  EXPECT_LT(residual_vibration(impulses, shaper_modes[1]), 1e-9);
  EXPECT_GT(residual_vibration(impulses, shaper_modes[2]), 1e-3);  // the third is not designed for
  const LawResult r = simulate_law(s, 0);
  EXPECT_EQ(r.status, RunStatus::ok) << r.diverged_reason;
}

TEST(ScenarioOfAnyArm, AOneJointArmIsAFlexibleJointOnItsOwn) {
  Scenario s = three_joint_scenario(LawKind::mbc, 0.05);
  s.robot.joints.resize(1);
  s.move.start = JointVector{0.0};
  s.move.goal = JointVector{1.0};
  s.move.max_velocity_rad_per_s = s.move.max_acceleration_rad_per_s2 = JointVector::Zero(1);
  s.plant.motor_inertia_kg_m2 = JointVector::Zero(1);
  s.laws[0].notch.frequency_Hz = JointVector::Zero(1);
  const LawResult r = simulate_law(s, 0);
  ASSERT_EQ(r.status, RunStatus::ok) << r.diverged_reason;
  EXPECT_LT(max_cartesian_error(r), 1e-8);
  // The tip of one link of length L1 at the goal angle.
  EXPECT_NEAR(r.series.back().tip(0), test::kL1 * std::cos(1.0), 1e-9);
  EXPECT_NEAR(r.series.back().tip(1), test::kL1 * std::sin(1.0), 1e-9);

  // Its one mode takes a shaper on the first mode (a ZV cancels it), and a shaper on both modes says why not.
  s.laws[0].input_shaper.kind = ShaperKind::zv;
  s.laws[0].input_shaper.modes = ShaperModes::first;
  const LawShaperReport shaped = law_shaper_report(s, 0);
  ASSERT_EQ(shaped.modes.size(), 1u);
  EXPECT_NEAR(shaped.modes[0].design.frequency_rad_per_s,
              std::sqrt(s.robot.joints[0].stiffness_N_m_per_rad /
                        (s.robot.joints[0].inertia_kg_m2 + s.robot.joints[0].mass_kg * test::kLc1 * test::kLc1)),
              1e-9);
  EXPECT_LT(residual_vibration(shaped.impulses, shaped.modes[0].design), 1e-12);
  EXPECT_EQ(simulate_law(s, 0).status, RunStatus::ok);
  s.laws[0].input_shaper.modes = ShaperModes::both;
  const std::vector<ValidationIssue> refused = issues_of(s);  // issue_at points into it
  const ValidationIssue* both = issue_at(refused, "laws[0].input_shaper.modes");
  ASSERT_NE(both, nullptr);
  EXPECT_NE(both->limit.find("this robot has 1 joint"), std::string::npos) << both->limit;
}

}  // namespace
}  // namespace flextune
