// Every semantic check of core's validate_scenario (core/src/scenario.cpp)
// and of resolve_move, as a JSON user meets it: one test per rule, asserting
// the field, the value and the limit texts.
#include <string>

#include "flextune/api/robot_json.hpp"
#include "flextune/kinematics.hpp"
#include "flextune/trajectory.hpp"
#include "test_support.hpp"

namespace flextune::api::test {
namespace {

/// The minimal scenario with one change at a JSON pointer.
json with(const std::string& pointer, const json& value, json document = minimal_scenario()) {
  document[json::json_pointer(pointer)] = value;
  return document;
}

json continuous(json document = minimal_scenario()) {
  document["timing"] = {{"mode", "continuous"}};
  return document;
}

TEST(ScenarioSemantics, TheMinimalScenarioIsValid) { EXPECT_NO_THROW((void)scenario_from_json(minimal_scenario(), paper_resolver())); }

// ---- robot (core's validate_robot_parameters, see test_robot_json.cpp for every rule) ----

TEST(ScenarioSemantics, RobotRangesAreReportedUnderRobot) {
  json j = minimal_scenario();
  j["robot"] = paper_robot_json();
  j["robot"]["joints"][0]["length_m"] = 0;
  EXPECT_TRUE(only_issue(scenario_issues(j), "robot.joints[0].length_m", "0", "must be in (0, 10]"));
}

// ---- plant ----

TEST(ScenarioSemantics, MotorInertiaRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/plant/motor_inertia_kg_m2", {-1, 0})), "plant.motor_inertia_kg_m2[0]",
                         "-1", "must be in [0, 1000]"));
  EXPECT_TRUE(has_issue(scenario_issues(with("/plant/motor_inertia_kg_m2", {1, 2000})), "plant.motor_inertia_kg_m2[1]",
                        "2000", "must be in [0, 1000]"));
}

TEST(ScenarioSemantics, MotorInertiaZeroOnBothJointsOrPositiveOnBoth) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/plant/motor_inertia_kg_m2", {1e-3, 0})), "plant.motor_inertia_kg_m2",
                         "0.001, 0", "must be zero on both joints (reduced order) or positive on both (full order)"));
}

TEST(ScenarioSemantics, DryFrictionVelocityScaleRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/plant/dry_friction_velocity_scale_rad_per_s", 0)),
                         "plant.dry_friction_velocity_scale_rad_per_s", "0", "must be in (0, 1]"));
  EXPECT_TRUE(only_issue(scenario_issues(with("/plant/dry_friction_velocity_scale_rad_per_s", 2)),
                         "plant.dry_friction_velocity_scale_rad_per_s", "2", "must be in (0, 1]"));
}

// ---- duration and move ----

TEST(ScenarioSemantics, DurationRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/duration_s", 61)), "duration_s", "61", "must be in (0, 60]"));
  // 0 also empties move.start_time_s's range [0, duration_s).
  const auto issues = scenario_issues(with("/duration_s", 0));
  EXPECT_TRUE(has_issue(issues, "duration_s", "0", "must be in (0, 60]"));
  EXPECT_TRUE(has_issue(issues, "move.start_time_s", "0", "must be in [0, 0)"));
}

TEST(ScenarioSemantics, MoveLimitOverridesMustNotBeNegative) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/move/max_velocity_rad_per_s", {0, -1})),
                         "move.max_velocity_rad_per_s[1]", "-1", "must be >= 0"));
  EXPECT_TRUE(only_issue(scenario_issues(with("/move/max_acceleration_rad_per_s2", {-2, 0})),
                         "move.max_acceleration_rad_per_s2[0]", "-2", "must be >= 0"));
}

TEST(ScenarioSemantics, MoveStartsBeforeTheEnd) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/move/start_time_s", 2)), "move.start_time_s", "2",
                         "must be in [0, 2)"));
  EXPECT_TRUE(only_issue(scenario_issues(with("/move/start_time_s", -0.5)), "move.start_time_s", "-0.5",
                         "must be in [0, 2)"));
}

TEST(ScenarioSemantics, MoveDurationRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/move/duration_s", 61)), "move.duration_s", "61", "must be in [0, 60]"));
}

TEST(ScenarioSemantics, MoveDurationNoShorterThanTheLimitsAllow) {
  // resolve_move: the paper's move needs T = 0.8204 s at the robot's limits.
  const RobotParameters robot = robot_from_json(paper_robot_json());
  const double t_min = PointToPointMove::minimum_duration(
      Vec2(2.356194490192345 - 1.5707963267948966, -1.0 + 1.5707963267948966),
      {robot.joints[0].max_velocity_rad_per_s, robot.joints[1].max_velocity_rad_per_s},
      {robot.joints[0].max_acceleration_rad_per_s2, robot.joints[1].max_acceleration_rad_per_s2});
  EXPECT_NEAR(t_min, 0.8204, 1e-4);
  EXPECT_TRUE(only_issue(scenario_issues(with("/move/duration_s", 0.5)), "move.duration_s", "0.5",
                         "must be >= " + format_number(t_min) + " s, the shortest the limits allow"));
  EXPECT_NO_THROW((void)scenario_from_json(with("/move/duration_s", 1.0), paper_resolver()));
}

TEST(ScenarioSemantics, CartesianPointsMustBeReachable) {
  json j = minimal_scenario();
  j["move"] = {{"space", "cartesian"}, {"start", {0.45, 0.20}}, {"goal", {1, 0}}};
  EXPECT_TRUE(only_issue(scenario_issues(j), "move.goal", "(1, 0) m at distance 1 m",
                         "out of reach: the distance from the base must be in [0.04947, 0.599508] m"));
  j["move"]["start"] = {0.01, 0.0};  // inside the inner radius |L1 - L2|
  const auto issues = scenario_issues(j);
  EXPECT_EQ(issues.size(), 2u) << describe(issues);
  EXPECT_TRUE(has_issue(issues, "move.start", "(0.01, 0) m at distance 0.01 m",
                        "out of reach: the distance from the base must be in [0.04947, 0.599508] m"));
}

// ---- timing ----

TEST(ScenarioSemantics, SampledRateRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/timing", {{"rate_Hz", 5}})), "timing.rate_Hz", "5",
                         "must be in [10, 1000000]"));
  EXPECT_TRUE(only_issue(scenario_issues(with("/timing", {{"rate_Hz", 2e6}})), "timing.rate_Hz", "2000000",
                         "must be in [10, 1000000]"));
  // The rate does not apply to continuous timing.
  EXPECT_NO_THROW((void)scenario_from_json(with("/timing", {{"mode", "continuous"}, {"rate_Hz", 5}}), paper_resolver()));
}

TEST(ScenarioSemantics, SampledRunsHaveAtMostTwentyMillionTicks) {
  json j = with("/timing", {{"rate_Hz", 1e6}});
  j["duration_s"] = 30;
  EXPECT_TRUE(only_issue(scenario_issues(j), "timing.rate_Hz", "1000000",
                         "duration_s * rate_Hz must be <= 2e7 control ticks (duration_s = 30)"));
}

TEST(ScenarioSemantics, DelayRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/timing", {{"delay_samples", 1001}})), "timing.delay_samples", "1001",
                         "must be in [0, 1000]"));
  EXPECT_TRUE(only_issue(scenario_issues(with("/timing", {{"delay_samples", -1}})), "timing.delay_samples", "-1",
                         "must be in [0, 1000]"));
}

TEST(ScenarioSemantics, NoDelayWithContinuousTiming) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/timing", {{"mode", "continuous"}, {"delay_samples", 1}})),
                         "timing.delay_samples", "1", "must be 0 with continuous timing (a delay is counted in samples)"));
}

// ---- measurement ----

TEST(ScenarioSemantics, EncoderResolutionRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/measurement/encoder_resolution_rad", 0.2)),
                         "measurement.encoder_resolution_rad", "0.2", "must be in [0, 0.1]"));
  EXPECT_TRUE(only_issue(scenario_issues(with("/measurement/encoder_resolution_rad", -1e-6)),
                         "measurement.encoder_resolution_rad", "-1e-06", "must be in [0, 0.1]"));
}

TEST(ScenarioSemantics, BackwardDifferenceNeedsSampledTiming) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/measurement/velocity", "backward_difference", continuous())),
                         "measurement.velocity", "backward_difference", "needs timing.mode = sampled"));
}

TEST(ScenarioSemantics, NoQuantisationWithContinuousTiming) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/measurement/encoder_resolution_rad", 1e-6, continuous())),
                         "measurement.encoder_resolution_rad", "1e-06",
                         "must be 0 with continuous timing (quantisation makes the right-hand side discontinuous)"));
}

// ---- model errors ----

TEST(ScenarioSemantics, ModelErrorRangeForEveryParameter) {
  for (const char* key : {"inertia", "stiffness", "damping", "friction"}) {
    EXPECT_TRUE(only_issue(scenario_issues(with(std::string("/model_error_percent/") + key, -95)),
                           std::string("model_error_percent.") + key, "-95", "must be in [-90, 200]"))
        << key;
    EXPECT_TRUE(only_issue(scenario_issues(with(std::string("/laws/0/model_error_percent/") + key, 250)),
                           std::string("laws[0].model_error_percent.") + key, "250", "must be in [-90, 200]"))
        << key;
  }
}

// ---- laws ----

TEST(ScenarioSemantics, OneToSixteenLaws) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/laws", json::array())), "laws", "0 laws", "must hold 1 to 16 laws"));
  json many = json::array();
  for (int i = 0; i < 17; ++i) many.push_back({{"law", "rigid"}, {"tr5_s", 0.3846}});
  EXPECT_TRUE(only_issue(scenario_issues(with("/laws", many)), "laws", "17 laws", "must hold 1 to 16 laws"));
}

TEST(ScenarioSemantics, ALawNeedsTr5OrGains) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/laws/0", {{"law", "feedforward_pd"}})), "laws[0]", "feedforward_pd",
                         "needs tr5_s or gains"));
}

TEST(ScenarioSemantics, Tr5Range) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/laws/0/tr5_s", 0)), "laws[0].tr5_s", "0", "must be in [0.0001, 100]"));
  EXPECT_TRUE(only_issue(scenario_issues(with("/laws/0/tr5_s", 101)), "laws[0].tr5_s", "101",
                         "must be in [0.0001, 100]"));
}

TEST(ScenarioSemantics, ExplicitGainRanges) {
  json j = with("/laws/0/gains", {{"kp", {122500, 0}}, {"kd", {-1, 700}}});
  const auto issues = scenario_issues(j);
  EXPECT_EQ(issues.size(), 2u) << describe(issues);
  EXPECT_TRUE(has_issue(issues, "laws[0].gains.kp[1]", "0", "must be in (0, 1e+12]"));
  EXPECT_TRUE(has_issue(issues, "laws[0].gains.kd[0]", "-1", "must be in [0, 1000000000]"));
}

TEST(ScenarioSemantics, FeedforwardOverridesRanges) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/laws/0/a11_kg_m2", 0)), "laws[0].a11_kg_m2", "0",
                         "must be in (0, 1000000]"));
  EXPECT_TRUE(only_issue(scenario_issues(with("/laws/0/c11_N_m_s", -1)), "laws[0].c11_N_m_s", "-1",
                         "must be in [0, 1000000]"));
}

TEST(ScenarioSemantics, PreviousTorqueDeflectionRateNeedsSampledTiming) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/laws/0/mbc_deflection_rate", "previous_torque", continuous())),
                         "laws[0].mbc_deflection_rate", "previous_torque", "needs timing.mode = sampled"));
  EXPECT_NO_THROW((void)scenario_from_json(with("/laws/0/mbc_deflection_rate", "previous_torque"), paper_resolver()));
}

TEST(ScenarioSemantics, ModelCouplingComDistanceRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/laws/0/model_coupling_com_distance_m", -0.1)),
                         "laws[0].model_coupling_com_distance_m", "-0.1", "must be in [0, 10]"));
}

TEST(ScenarioSemantics, EveryLawIsCheckedAndNamedByIndex) {
  json j = minimal_scenario();
  j["laws"].push_back({{"law", "rigid"}, {"tr5_s", 0}});
  j["laws"].push_back({{"law", "rigid"}, {"tr5_s", 200}});
  const auto issues = scenario_issues(j);
  EXPECT_EQ(issues.size(), 2u) << describe(issues);
  EXPECT_TRUE(has_issue(issues, "laws[1].tr5_s", "0", "must be in [0.0001, 100]"));
  EXPECT_TRUE(has_issue(issues, "laws[2].tr5_s", "200", "must be in [0.0001, 100]"));
}

// ---- outputs and budgets ----

TEST(ScenarioSemantics, PrecisionBandRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/precision_band_m", 0)), "precision_band_m", "0", "must be in (0, 1]"));
}

TEST(ScenarioSemantics, OutputPeriodRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/output_period_s", 1e-6)), "output_period_s", "1e-06",
                         "must be in [1e-05, 1]"));
  EXPECT_TRUE(only_issue(scenario_issues(with("/output_period_s", 2)), "output_period_s", "2", "must be in [1e-05, 1]"));
}

TEST(ScenarioSemantics, AtMostTwoMillionSamples) {
  json j = with("/output_period_s", 1e-5);
  j["duration_s"] = 60;
  EXPECT_TRUE(only_issue(scenario_issues(j), "output_period_s", "1e-05",
                         "gives more than 2000000 samples over duration_s = 60"));
}

TEST(ScenarioSemantics, DivergenceBoundRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/divergence_tip_error_m", 0)), "divergence_tip_error_m", "0",
                         "must be in (0, 10]"));
}

TEST(ScenarioSemantics, WallClockBudgetRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/wall_clock_budget_s", 4000)), "wall_clock_budget_s", "4000",
                         "must be in [0, 3600]"));
}

// ---- integrator ----

TEST(ScenarioSemantics, RelativeToleranceRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/integrator/relative_tolerance", 1)), "integrator.relative_tolerance",
                         "1", "must be in [1e-14, 0.01]"));
}

TEST(ScenarioSemantics, AbsoluteToleranceRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/integrator/absolute_tolerance", 0)), "integrator.absolute_tolerance",
                         "0", "must be in [1e-16, 0.01]"));
}

TEST(ScenarioSemantics, MaxStepRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/integrator/max_step_s", 2)), "integrator.max_step_s", "2",
                         "must be in [0, 1]"));
}

TEST(ScenarioSemantics, MaxStepsRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/integrator/max_steps", 0)), "integrator.max_steps", "0",
                         "must be in [1, 100000000]"));
  EXPECT_TRUE(only_issue(scenario_issues(with("/integrator/max_steps", 200000000)), "integrator.max_steps",
                         "200000000", "must be in [1, 100000000]"));
}

TEST(ScenarioSemantics, SubstepsPerTickRange) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/integrator/substeps_per_tick", -1)), "integrator.substeps_per_tick",
                         "-1", "must be in [0, 10000] (0: from the plant's stiffness)"));
  EXPECT_TRUE(only_issue(scenario_issues(with("/integrator/substeps_per_tick", 10001)),
                         "integrator.substeps_per_tick", "10001", "must be in [0, 10000] (0: from the plant's stiffness)"));
}

TEST(ScenarioSemantics, FixedStepNeedsSampledTiming) {
  EXPECT_TRUE(only_issue(scenario_issues(with("/integrator/method", "fixed_step", continuous())), "integrator.method",
                         "fixed_step",
                         "needs timing.mode = sampled (continuous control has no tick for the fixed step to align with)"));
  EXPECT_NO_THROW((void)scenario_from_json(with("/integrator/method", "fixed_step"), paper_resolver()));  // sampled
}

}  // namespace
}  // namespace flextune::api::test
