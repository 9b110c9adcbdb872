// The shipped robots whose axes are not all vertical (issue 17 points 2, 4
// and 5): the three-axis articulated arm and the six-axis PUMA 560, their
// presets, and what gravity must do to the three laws:
//  - every law's model holds the links with g(.), so MBC with an exact
//    model holds a pose; the rigid law, which reads the motors, lets each
//    link sag by its spring's share, K^-1 g, as statics predicts;
//  - very stiff joints make the flexible robot the rigid one, where the
//    rigid law is exact: its error falls as 1/k;
//  - MBC with an exact model tracks the six-axis move to the integrator's
//    noise, far below the other two laws.
#include <filesystem>
#include <string>

#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_file.hpp"
#include "flextune/arm_model.hpp"
#include "flextune/linearization.hpp"
#include "flextune/simulation.hpp"
#include "test_support.hpp"

namespace flextune::api::test {
namespace {

const std::filesystem::path kPresets(FLEXTUNE_PRESET_DIR);

Scenario preset(const std::string& name) {
  return load_scenario_file(kPresets / (name + ".json"), robots_from_directory(kPresets / "robots"));
}

/// Only law `index` of the preset, its model exact.
Scenario one_law(Scenario s, std::size_t index) {
  s.laws = {s.laws[index]};
  s.laws[0].model_error.reset();
  s.model_error = {};
  return s;
}

double max_tip_error(const LawMetrics& m) { return std::max({m.max_abs_ex_m, m.max_abs_ey_m, m.max_abs_ez_m}); }

TEST(RobotsUnderGravity, TheShippedPresetsRunAndOnlyMbcPutsTheToolWhereItIsAsked) {
  for (const char* name : {"articulated-3r-gravity", "puma560"}) {
    const SimulationResult r = simulate(preset(name));
    ASSERT_EQ(r.laws.size(), 3u) << name;
    EXPECT_TRUE(r.spatial) << name;
    for (const LawResult& law : r.laws) {
      ASSERT_EQ(law.status, RunStatus::ok) << name << " " << law.label << ": " << law.diverged_reason;
      EXPECT_TRUE(law.spatial);
      ::testing::Test::RecordProperty(std::string(name) + "_" + law.label + "_max_tip_error_m",
                                      format_number(max_tip_error(law.metrics)));
    }
    // MBC at least a hundred times closer than either other law.
    const double mbc = max_tip_error(r.laws[0].metrics);
    EXPECT_LT(100 * mbc, max_tip_error(r.laws[1].metrics)) << name;
    EXPECT_LT(100 * mbc, max_tip_error(r.laws[2].metrics)) << name;
  }
}

TEST(RobotsUnderGravity, MbcHoldsAPoseAndTheRigidLawSagsByTheSpringsShare) {
  // No move: the goal is the start, where the arm is stretched out and raised a little.
  Scenario s = preset("articulated-3r-gravity");
  s.move.goal = s.move.start;
  s.duration_s = 0.5;
  const SimulationResult held = simulate(one_law(s, 0));
  ASSERT_EQ(held.laws[0].status, RunStatus::ok);
  EXPECT_LT(max_tip_error(held.laws[0].metrics), 1e-9);
  // The rigid law holds the motors at qd, so each link settles K^-1 g(q) below
  // it; to first order the tip is J K^-1 g away. The law's A kp term moves the
  // motors by O(dg/dq K^-1 g / (A kp)) more: within 2 % here.
  const LawResult rigid = simulate(one_law(s, 1)).laws[0];
  ASSERT_EQ(rigid.status, RunStatus::ok);
  const RobotModel robot(s.robot);
  const auto arm = make_arm(robot.parameters());
  const JointVector q = s.move.start;
  const Point3 predicted = arm->tip_jacobian(q) * (-arm->gravity_torque(q).cwiseQuotient(robot.stiffness()));
  const Point3 settled = rigid.series.back().tip_error();
  ::testing::Test::RecordProperty("predicted_sag_m", format_number(predicted.norm()));
  ::testing::Test::RecordProperty("settled_sag_m", format_number(settled.norm()));
  EXPECT_GT(predicted.norm(), 1e-4);  // a sag worth measuring: 0.1 mm or more
  EXPECT_LT((settled - predicted).norm(), 0.02 * predicted.norm());
}

TEST(RobotsUnderGravity, TheLinearAnalysisRestsWhereEachLawSettles) {
  // At rest at the pose only MBC holds the links where they are asked; the
  // rigid law and feedforward + PD settle with the links a little below.
  // The analysis linearises each about its own equilibrium, continuous and
  // sampled, so |f(x0)| (or |x1 - x0|) is round-off for all three (4e-11
  // at most, measured).
  Scenario s = preset("articulated-3r-gravity");
  s.model_error = {};
  for (LawSettings& law : s.laws) law.model_error.reset();
  for (const TimingMode mode : {TimingMode::continuous, TimingMode::sampled}) {
    s.timing.mode = mode;
    for (std::size_t i = 0; i < s.laws.size(); ++i) {
      const LinearModel model = linearize_law(s, i);
      ::testing::Test::RecordProperty(s.laws[i].label + (mode == TimingMode::sampled ? "_sampled" : "_continuous"),
                                      format_number(model.equilibrium_residual));
      EXPECT_LT(model.equilibrium_residual, 1e-9) << s.laws[i].label << " " << static_cast<int>(mode);
      // Sampled (the default rate), the rigid law and feedforward + PD are
      // unstable with Jm = 0 on this arm, as the simulation finds (both
      // diverge within 1 ms: `flextune simulate` with timing.mode "sampled").
      EXPECT_EQ(model.stable, mode == TimingMode::continuous || i == 0) << s.laws[i].label << " " << static_cast<int>(mode);
    }
  }
}

TEST(RobotsUnderGravity, ASampledLawHoldsAPoseFromItsFirstTick) {
  // Before t = 0 the motors held the links with g(q0): a sampled run's first
  // measurement sees that torque applied (with zero, the Jm = 0 motors would
  // read a speed of -g / (xi + Fv)), so MBC with an exact model holds the
  // pose from the first tick.
  Scenario s = one_law(preset("articulated-3r-gravity"), 0);
  s.move.goal = s.move.start;
  s.duration_s = 0.2;
  s.timing.mode = TimingMode::sampled;
  s.timing.rate_Hz = 10000;
  const LawResult r = simulate(s).laws[0];
  ASSERT_EQ(r.status, RunStatus::ok) << r.diverged_reason;
  EXPECT_LT(max_tip_error(r.metrics), 1e-9);
}

TEST(RobotsUnderGravity, VeryStiffJointsReproduceTheRigidRobotWhereTheRigidLawIsExact) {
  // No motor inertia: the rigid robot is then the links alone, the rigid
  // law's own model. Stiffness times 1, 100 and 10000 with the damping
  // ratio kept (damping times the square root).
  Scenario s = one_law(preset("articulated-3r-gravity"), 1);
  s.plant.motor_inertia_kg_m2.setZero();
  std::vector<double> errors;
  for (const double scale : {1.0, 100.0, 10000.0}) {
    Scenario stiff = s;
    for (auto& j : stiff.robot.joints) {
      j.stiffness_N_m_per_rad *= scale;
      j.damping_N_m_s_per_rad *= std::sqrt(scale);
    }
    const LawResult r = simulate(stiff).laws[0];
    ASSERT_EQ(r.status, RunStatus::ok) << scale << ": " << r.diverged_reason;
    errors.push_back(max_tip_error(r.metrics));
    ::testing::Test::RecordProperty("max_tip_error_m_at_stiffness_x" + format_number(scale), format_number(errors.back()));
  }
  // The error is the springs' deflection: a hundred times stiffer, about a hundred times smaller.
  EXPECT_GT(errors[0] / errors[1], 50);
  EXPECT_LT(errors[0] / errors[1], 200);
  EXPECT_GT(errors[1] / errors[2], 50);
  EXPECT_LT(errors[1] / errors[2], 200);
}

TEST(RobotsUnderGravity, MbcWithAnExactModelTracksTheSixAxisMoveToTheIntegratorsNoise) {
  const Scenario s = preset("puma560");
  const LawResult mbc = simulate(one_law(s, 0)).laws[0];
  ASSERT_EQ(mbc.status, RunStatus::ok) << mbc.diverged_reason;
  double worst_joint = 0;
  for (const Sample& sample : mbc.series) worst_joint = std::max(worst_joint, sample.joint_error().cwiseAbs().maxCoeff());
  ::testing::Test::RecordProperty("mbc_max_joint_error_rad", format_number(worst_joint));
  ::testing::Test::RecordProperty("mbc_max_tip_error_m", format_number(max_tip_error(mbc.metrics)));
  EXPECT_LT(worst_joint, 1e-7);
  EXPECT_LT(max_tip_error(mbc.metrics), 1e-7);
}

}  // namespace
}  // namespace flextune::api::test
