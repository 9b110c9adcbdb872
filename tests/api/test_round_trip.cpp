// scenario_from_json(scenario_to_json(s)) reproduces s field by field, for
// documents that use every field, both timings and both move spaces.
#include <cmath>
#include <limits>

#include "test_support.hpp"

namespace flextune::api::test {
namespace {

void expect_same_errors(const ModelErrorPercent& a, const ModelErrorPercent& b) {
  EXPECT_EQ(a.inertia, b.inertia);
  EXPECT_EQ(a.stiffness, b.stiffness);
  EXPECT_EQ(a.damping, b.damping);
  EXPECT_EQ(a.friction, b.friction);
}

void expect_same_scenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(robot_to_json(a.robot), robot_to_json(b.robot));
  EXPECT_EQ(a.robot.joints[0].max_velocity_rad_per_s, b.robot.joints[0].max_velocity_rad_per_s);
  EXPECT_EQ(a.robot.joints[1].max_acceleration_rad_per_s2, b.robot.joints[1].max_acceleration_rad_per_s2);
  EXPECT_EQ(a.plant.motor_inertia_kg_m2, b.plant.motor_inertia_kg_m2);
  EXPECT_EQ(a.plant.dry_friction_velocity_scale_rad_per_s, b.plant.dry_friction_velocity_scale_rad_per_s);
  EXPECT_EQ(a.plant.dry_friction, b.plant.dry_friction);
  EXPECT_EQ(a.move.space, b.move.space);
  EXPECT_EQ(a.move.start, b.move.start);
  EXPECT_EQ(a.move.goal, b.move.goal);
  EXPECT_EQ(a.move.elbow, b.move.elbow);
  EXPECT_EQ(a.move.start_time_s, b.move.start_time_s);
  EXPECT_EQ(a.move.duration_s, b.move.duration_s);
  EXPECT_EQ(a.move.max_velocity_rad_per_s, b.move.max_velocity_rad_per_s);
  EXPECT_EQ(a.move.max_acceleration_rad_per_s2, b.move.max_acceleration_rad_per_s2);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.timing.mode, b.timing.mode);
  EXPECT_EQ(a.timing.rate_Hz, b.timing.rate_Hz);
  EXPECT_EQ(a.timing.delay_samples, b.timing.delay_samples);
  EXPECT_EQ(a.measurement.encoder_resolution_rad, b.measurement.encoder_resolution_rad);
  EXPECT_EQ(a.measurement.velocity, b.measurement.velocity);
  expect_same_errors(a.model_error, b.model_error);
  ASSERT_EQ(a.laws.size(), b.laws.size());
  for (size_t i = 0; i < a.laws.size(); ++i) {
    const LawSettings &x = a.laws[i], &y = b.laws[i];
    EXPECT_EQ(x.kind, y.kind) << i;
    EXPECT_EQ(x.label, y.label) << i;
    EXPECT_EQ(x.tr5_s, y.tr5_s) << i;
    ASSERT_EQ(x.gains.has_value(), y.gains.has_value()) << i;
    if (x.gains) {
      EXPECT_EQ(x.gains->kp, y.gains->kp) << i;
      EXPECT_EQ(x.gains->kd, y.gains->kd) << i;
    }
    EXPECT_EQ(x.a11_kg_m2, y.a11_kg_m2) << i;
    EXPECT_EQ(x.c11_N_m_s, y.c11_N_m_s) << i;
    ASSERT_EQ(x.model_error.has_value(), y.model_error.has_value()) << i;
    if (x.model_error) expect_same_errors(*x.model_error, *y.model_error);
    EXPECT_EQ(x.model_coupling_com_distance_m, y.model_coupling_com_distance_m) << i;
    EXPECT_EQ(x.mbc_deflection_rate, y.mbc_deflection_rate) << i;
  }
  EXPECT_EQ(a.precision_band_m, b.precision_band_m);
  EXPECT_EQ(a.output_period_s, b.output_period_s);
  EXPECT_EQ(a.divergence_tip_error_m, b.divergence_tip_error_m);
  EXPECT_EQ(a.wall_clock_budget_s, b.wall_clock_budget_s);
  EXPECT_EQ(a.integrator.relative_tolerance, b.integrator.relative_tolerance);
  EXPECT_EQ(a.integrator.absolute_tolerance, b.integrator.absolute_tolerance);
  EXPECT_EQ(a.integrator.max_step_s, b.integrator.max_step_s);
  EXPECT_EQ(a.integrator.reinit_at_ticks, b.integrator.reinit_at_ticks);
  EXPECT_EQ(a.integrator.max_steps, b.integrator.max_steps);
  EXPECT_EQ(a.integrator.method, b.integrator.method);
  EXPECT_EQ(a.integrator.substeps_per_tick, b.integrator.substeps_per_tick);
}

/// Round trip through the object and through the text (what a file holds).
void expect_round_trip(const Scenario& s) {
  const json j = scenario_to_json(s);
  expect_same_scenario(scenario_from_json(j, {}), s);
  expect_same_scenario(scenario_from_json(json::parse(j.dump()), {}), s);
  EXPECT_EQ(scenario_to_json(scenario_from_json(j, {})), j);
}

TEST(RoundTrip, EveryFieldSurvives) {
  const json document = json::parse(R"({
    "name": "all-fields", "description": "every key set away from its default",
    "robot": "scara-s600",
    "plant": {"motor_inertia_kg_m2": [0.001, 0.002], "dry_friction_velocity_scale_rad_per_s": 0.0003,
              "dry_friction": false},
    "move": {"space": "joint", "start": [0.1, -0.2], "goal": [0.7, 0.3], "elbow": "positive",
             "start_time_s": 0.05, "duration_s": 1.25,
             "max_velocity_rad_per_s": [5, 6], "max_acceleration_rad_per_s2": [7, 8]},
    "duration_s": 1.75,
    "timing": {"mode": "sampled", "rate_Hz": 5000, "delay_samples": 3},
    "measurement": {"encoder_resolution_rad": 5.992112452678286e-06, "velocity": "backward_difference"},
    "model_error_percent": {"inertia": 12, "stiffness": -3, "damping": -10, "friction": 7.5},
    "laws": [
      {"law": "mbc", "label": "MBC, \"quoted\" | piped", "gains": {"kp": [122500, 100000], "kd": [700, 650]},
       "mbc_deflection_rate": "previous_torque"},
      {"law": "rigid", "tr5_s": 0.3846},
      {"law": "feedforward_pd", "tr5_s": 0.103, "a11_kg_m2": 1.9117, "c11_N_m_s": 1.14,
       "model_error_percent": {"damping": -10}, "model_coupling_com_distance_m": 0.12, "mbc_deflection_rate": "implicit"}
    ],
    "precision_band_m": 2e-6, "output_period_s": 0.0005, "divergence_tip_error_m": 0.02, "wall_clock_budget_s": 12.5,
    "integrator": {"method": "fixed_step", "substeps_per_tick": 4, "relative_tolerance": 1e-7,
                   "absolute_tolerance": 1e-9, "max_step_s": 0.0001, "reinit_at_ticks": true, "max_steps": 123456}
  })");
  expect_round_trip(scenario_from_json(document, paper_resolver()));
}

TEST(RoundTrip, DefaultsSurvive) { expect_round_trip(scenario_from_json(minimal_scenario(), paper_resolver())); }

TEST(RoundTrip, ContinuousCartesianSurvives) {
  json j = minimal_scenario();
  j["timing"] = {{"mode", "continuous"}};
  j["move"] = {{"space", "cartesian"}, {"start", {0.45, 0.20}}, {"goal", {0.10, 0.45}}, {"elbow", "negative"}};
  expect_round_trip(scenario_from_json(j, paper_resolver()));
}

/// A three-joint inline robot (the paper's two and a copy of joint 2) and
/// a scenario whose every per-joint array has three entries.
json three_joint_scenario() {
  json robot = paper_robot_json();
  robot.erase("measured_modes");  // two-link identification data
  robot["id"] = "three-joints";
  robot["joints"].push_back(robot["joints"][1]);
  json j = minimal_scenario();
  j["robot"] = robot;
  j["plant"] = {{"motor_inertia_kg_m2", {0.001, 0.002, 0.003}}};
  j["move"] = {{"start", {0.1, -0.2, 0.3}}, {"goal", {0.7, 0.3, -0.4}},
               {"max_velocity_rad_per_s", {5, 0, 6}}, {"max_acceleration_rad_per_s2", {0, 7, 8}}};
  j["laws"] = json::array({{{"law", "mbc"}, {"gains", {{"kp", {1e4, 2e4, 3e4}}, {"kd", {200, 280, 340}}}},
                            {"notch", {{"frequency_Hz", {0, 80, 120}}}}},
                           {{"law", "rigid"}, {"tr5_s", 0.05}}});
  return j;
}

TEST(RoundTrip, AThreeJointScenarioSurvivesWithEveryArrayPerJoint) {
  const Scenario s = scenario_from_json(three_joint_scenario(), {});
  ASSERT_EQ(s.robot.joints.size(), 3u);
  EXPECT_EQ(s.move.goal, (JointVector{0.7, 0.3, -0.4}));
  EXPECT_EQ(s.laws[0].notch.frequency_Hz, (JointVector{0, 80, 120}));
  EXPECT_EQ(s.laws[1].notch.frequency_Hz, JointVector::Zero(3));  // absent: no notch on any of the three
  EXPECT_EQ(s.move.max_velocity_rad_per_s.size(), 3);
  expect_round_trip(s);
  // Every array is sized by the robot: two entries are refused by name.
  for (const char* pointer : {"/move/start", "/move/max_velocity_rad_per_s", "/plant/motor_inertia_kg_m2",
                              "/laws/0/gains/kp", "/laws/0/notch/frequency_Hz"}) {
    json j = three_joint_scenario();
    j[json::json_pointer(pointer)] = {1, 2};
    std::string field = std::string(pointer).substr(1);
    for (char& c : field) c = c == '/' ? '.' : c;
    if (field.rfind("laws.0.", 0) == 0) field = "laws[0]." + field.substr(7);
    EXPECT_TRUE(has_issue(scenario_issues(j), field, "[1,2]", "must be an array of 3 numbers")) << pointer;
  }
}

TEST(RoundTrip, TheRobotIsWrittenInlineSoNoResolverIsNeeded) {
  const json j = scenario_to_json(scenario_from_json(minimal_scenario(), paper_resolver()));
  ASSERT_TRUE(j["robot"].is_object());
  EXPECT_EQ(j["robot"]["id"], "scara-s600");
}

TEST(RoundTrip, NonFiniteValuesAreWrittenAsNullAndThenRejected) {
  Scenario s = scenario_from_json(minimal_scenario(), paper_resolver());
  s.duration_s = std::numeric_limits<double>::quiet_NaN();
  s.move.goal(0) = std::numeric_limits<double>::infinity();
  const json j = scenario_to_json(s);
  EXPECT_TRUE(j["duration_s"].is_null());
  EXPECT_TRUE(j["move"]["goal"][0].is_null());
  const auto issues = issues_of([&] { (void)scenario_from_json(j, {}); });
  EXPECT_TRUE(has_issue(issues, "duration_s", "null", "must be a number"));
  EXPECT_TRUE(has_issue(issues, "move.goal[0]", "null", "must be a number"));
}

}  // namespace
}  // namespace flextune::api::test
