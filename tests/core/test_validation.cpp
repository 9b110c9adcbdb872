// Scenario and robot validation: messages name the field, the value and the limit.
#include <gtest/gtest.h>

#include <string>

#include "flextune/errors.hpp"
#include "flextune/plant.hpp"
#include "flextune/simulation.hpp"
#include "paper_robot.hpp"
#include "validation_issues.hpp"

namespace flextune {
namespace {

using test::has_field;

/// The issues a scenario raises, or none.
std::vector<ValidationIssue> issues_of(const Scenario& s) {
  return test::issues_thrown_by([&] { validate_scenario(s); });
}

TEST(Validation, PaperScenarioIsValid) {
  EXPECT_TRUE(issues_of(test::paper_scenario(LawKind::mbc, 0.0143)).empty());
  EXPECT_NO_THROW(RobotModel{test::paper_robot_parameters()});  // braces: clang parses RobotModel(f()) as a declaration
}

TEST(Validation, RobotParameterMessagesNameFieldValueAndLimit) {
  RobotParameters p = test::paper_robot_parameters();
  p.joints[1].stiffness_N_m_per_rad = -5;
  p.joints[0].damping_N_m_s_per_rad = 0;  // must be > 0
  try {
    RobotModel robot(p);
    FAIL() << "invalid parameters must throw";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.issues().size(), 2u) << e.what();
    EXPECT_TRUE(has_field(e.issues(), "robot.joints[1].stiffness_N_m_per_rad")) << e.what();
    EXPECT_TRUE(has_field(e.issues(), "robot.joints[0].damping_N_m_s_per_rad")) << e.what();
    const std::string what = e.what();
    EXPECT_NE(what.find("robot.joints[1].stiffness_N_m_per_rad = -5: must be in (0, 1000000000]"), std::string::npos)
        << what;
  }
}

TEST(Validation, MotorInertiaMustBeBothZeroOrBothPositive) {
  const RobotModel robot(test::paper_robot_parameters());
  PlantSettings settings;
  settings.motor_inertia_kg_m2 = {1e-3, 0.0};
  EXPECT_THROW(FlexibleJointPlant(robot, settings), ValidationError);
  Scenario s = test::paper_scenario(LawKind::rigid, 0.3846);
  s.plant.motor_inertia_kg_m2 = {1e-3, 0.0};
  EXPECT_TRUE(has_field(issues_of(s), "plant.motor_inertia_kg_m2"));
}

TEST(Validation, ScenarioRangesAreChecked) {
  Scenario s = test::paper_scenario(LawKind::mbc, 0.0143);
  s.timing.rate_Hz = 5;              // below 10 Hz
  s.laws[0].tr5_s.reset();           // neither tr5 nor gains
  s.output_period_s = 1e-7;          // below 1e-5 s
  s.integrator.relative_tolerance = 0.5;
  const auto issues = issues_of(s);
  EXPECT_TRUE(has_field(issues, "timing.rate_Hz"));
  EXPECT_TRUE(has_field(issues, "laws[0]"));
  EXPECT_TRUE(has_field(issues, "output_period_s"));
  EXPECT_TRUE(has_field(issues, "integrator.relative_tolerance"));
  // All issues are reported at once.
  EXPECT_GE(issues.size(), 4u);
}

TEST(Validation, ContinuousTimingForbidsDelayAndQuantisation) {
  Scenario s = test::paper_scenario(LawKind::rigid, 0.3846);
  s.timing.mode = TimingMode::continuous;
  s.timing.delay_samples = 1;
  s.measurement.encoder_resolution_rad = 1e-5;
  const auto issues = issues_of(s);
  EXPECT_TRUE(has_field(issues, "timing.delay_samples"));
  EXPECT_TRUE(has_field(issues, "measurement.encoder_resolution_rad"));
}

TEST(Validation, SimulateValidatesFirst) {
  Scenario s = test::paper_scenario(LawKind::rigid, 0.3846);
  s.duration_s = -1;
  EXPECT_THROW(simulate_law(s, 0), ValidationError);
  s.duration_s = 1;
  EXPECT_THROW(simulate_law(s, 3), ValidationError);  // law index out of range
  // A too-short move duration is reported by the move, naming move.duration_s.
  s.move.duration_s = 0.5;
  try {
    simulate_law(s, 0);
    FAIL() << "a too-short move must throw";
  } catch (const ValidationError& e) {
    EXPECT_TRUE(has_field(e.issues(), "move.duration_s")) << e.what();
  }
}

}  // namespace
}  // namespace flextune
