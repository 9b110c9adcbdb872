// Scenario documents: defaults, the mapping of every field, and every
// structural message (type, unknown key, missing key, enum, integer,
// non-finite), each naming the field, the value and the limit.
#include <cmath>
#include <limits>
#include <string>

#include "flextune/api/keys.hpp"
#include "test_support.hpp"

namespace flextune::api::test {
namespace {

Scenario parse(const json& document) { return scenario_from_json(document, paper_resolver()); }

TEST(ScenarioJson, AMinimalDocumentTakesTheStructDefaults) {
  const Scenario s = parse(minimal_scenario());
  const Scenario d;  // core's defaults
  EXPECT_EQ(s.name, "");
  EXPECT_EQ(s.robot.id, "scara-s600");
  EXPECT_EQ(s.plant.motor_inertia_kg_m2, d.plant.motor_inertia_kg_m2);
  EXPECT_EQ(s.plant.dry_friction_velocity_scale_rad_per_s, d.plant.dry_friction_velocity_scale_rad_per_s);
  EXPECT_EQ(s.plant.dry_friction, d.plant.dry_friction);
  EXPECT_EQ(s.move.space, MoveSpace::joint);
  EXPECT_EQ(s.move.elbow, Elbow::negative);
  EXPECT_EQ(s.move.start, Vec2(1.5707963267948966, -1.5707963267948966));
  EXPECT_EQ(s.move.goal, Vec2(2.356194490192345, -1.0));
  EXPECT_EQ(s.move.duration_s, 0.0);
  EXPECT_EQ(s.duration_s, d.duration_s);
  EXPECT_EQ(s.timing.mode, TimingMode::sampled);  // core's default: sampled at 10 kHz
  EXPECT_EQ(s.timing.rate_Hz, 10000.0);
  EXPECT_EQ(s.timing.delay_samples, 0);
  EXPECT_EQ(s.measurement.velocity, VelocityMeasurement::exact);
  EXPECT_EQ(s.model_error.damping, 0.0);
  ASSERT_EQ(s.laws.size(), 1u);
  EXPECT_EQ(s.laws[0].kind, LawKind::mbc);
  EXPECT_EQ(s.laws[0].label, "");
  EXPECT_EQ(s.laws[0].tr5_s, 0.0143);
  EXPECT_FALSE(s.laws[0].gains);
  EXPECT_FALSE(s.laws[0].model_error);
  EXPECT_EQ(s.laws[0].mbc_deflection_rate, MbcDeflectionRate::automatic);
  EXPECT_EQ(s.precision_band_m, d.precision_band_m);
  EXPECT_EQ(s.output_period_s, d.output_period_s);
  EXPECT_EQ(s.divergence_tip_error_m, d.divergence_tip_error_m);
  EXPECT_EQ(s.wall_clock_budget_s, d.wall_clock_budget_s);
  EXPECT_EQ(s.integrator.relative_tolerance, d.integrator.relative_tolerance);
  EXPECT_EQ(s.integrator.max_steps, d.integrator.max_steps);
  EXPECT_FALSE(s.integrator.reinit_at_ticks);
  EXPECT_EQ(s.integrator.method, IntegrationMethod::automatic);
  EXPECT_EQ(s.integrator.substeps_per_tick, 0);
}

/// The brief's complete example.
json full_scenario() {
  return json::parse(R"({
    "name": "paper-table4", "description": "text",
    "robot": "scara-s600",
    "plant": {"motor_inertia_kg_m2": [0, 0], "dry_friction_velocity_scale_rad_per_s": 1e-4, "dry_friction": true},
    "move": {"space": "joint", "start": [1.5707963267948966, -1.5707963267948966], "goal": [2.356194490192345, -1.0],
             "elbow": "positive", "start_time_s": 0.1, "duration_s": 0,
             "max_velocity_rad_per_s": [0, 0], "max_acceleration_rad_per_s2": [0, 0]},
    "duration_s": 2.0,
    "timing": {"mode": "continuous"},
    "measurement": {"encoder_resolution_rad": 0, "velocity": "exact"},
    "model_error_percent": {"inertia": 12, "stiffness": -3, "damping": 0, "friction": 5},
    "laws": [
      {"law": "mbc", "label": "MBC", "gains": {"kp": [122500, 122500], "kd": [700, 700]}},
      {"law": "rigid", "tr5_s": 0.3846},
      {"law": "feedforward_pd", "tr5_s": 0.103, "a11_kg_m2": 1.9117, "c11_N_m_s": 1.14,
       "model_error_percent": {"damping": -10}, "model_coupling_com_distance_m": 0.12,
       "mbc_deflection_rate": "implicit"}
    ],
    "precision_band_m": 1e-6, "output_period_s": 1e-4, "divergence_tip_error_m": 0.05, "wall_clock_budget_s": 30,
    "integrator": {"method": "cvode", "substeps_per_tick": 3, "relative_tolerance": 1e-8,
                   "absolute_tolerance": 1e-10, "max_step_s": 0.001, "reinit_at_ticks": true, "max_steps": 3000000}
  })");
}

TEST(ScenarioJson, EveryFieldOfTheFullExampleIsMapped) {
  const Scenario s = parse(full_scenario());
  EXPECT_EQ(s.name, "paper-table4");
  EXPECT_EQ(s.description, "text");
  EXPECT_EQ(s.plant.dry_friction_velocity_scale_rad_per_s, 1e-4);
  EXPECT_EQ(s.move.elbow, Elbow::positive);
  EXPECT_EQ(s.move.start_time_s, 0.1);
  EXPECT_EQ(s.timing.mode, TimingMode::continuous);
  EXPECT_EQ(s.model_error.inertia, 12);
  EXPECT_EQ(s.model_error.stiffness, -3);
  EXPECT_EQ(s.model_error.friction, 5);
  ASSERT_EQ(s.laws.size(), 3u);
  EXPECT_EQ(s.laws[0].label, "MBC");
  ASSERT_TRUE(s.laws[0].gains);
  EXPECT_EQ(s.laws[0].gains->kp, Vec2(122500, 122500));
  EXPECT_EQ(s.laws[0].gains->kd, Vec2(700, 700));
  EXPECT_EQ(s.laws[1].kind, LawKind::rigid);
  EXPECT_EQ(s.laws[1].tr5_s, 0.3846);
  const LawSettings& ff = s.laws[2];
  EXPECT_EQ(ff.kind, LawKind::feedforward_pd);
  EXPECT_EQ(ff.a11_kg_m2, 1.9117);
  EXPECT_EQ(ff.c11_N_m_s, 1.14);
  ASSERT_TRUE(ff.model_error);
  // A partial object: the law's other errors are 0, not the scenario's 12 % / -3 % / 5 %.
  EXPECT_EQ(ff.model_error->damping, -10);
  EXPECT_EQ(ff.model_error->inertia, 0);
  EXPECT_EQ(ff.model_error->stiffness, 0);
  EXPECT_EQ(ff.model_error->friction, 0);
  EXPECT_EQ(ff.model_coupling_com_distance_m, 0.12);
  EXPECT_EQ(ff.mbc_deflection_rate, MbcDeflectionRate::implicit);
  EXPECT_EQ(s.wall_clock_budget_s, 30);
  EXPECT_EQ(s.integrator.max_step_s, 0.001);
  EXPECT_TRUE(s.integrator.reinit_at_ticks);
  EXPECT_EQ(s.integrator.max_steps, 3000000);
  EXPECT_EQ(s.integrator.method, IntegrationMethod::cvode);
  EXPECT_EQ(s.integrator.substeps_per_tick, 3);
}

TEST(ScenarioJson, SampledTimingAndCartesianMovesAreMapped) {
  json j = minimal_scenario();
  j["timing"] = {{"mode", "sampled"}, {"rate_Hz", 5000}, {"delay_samples", 2}};
  j["measurement"] = {{"encoder_resolution_rad", 1e-5}, {"velocity", "backward_difference"}};
  j["move"] = {{"space", "cartesian"}, {"start", {0.45, 0.20}}, {"goal", {0.10, 0.45}}};
  j["laws"][0]["mbc_deflection_rate"] = "previous_torque";
  const Scenario s = parse(j);
  EXPECT_EQ(s.timing.rate_Hz, 5000);
  EXPECT_EQ(s.timing.delay_samples, 2);
  EXPECT_EQ(s.measurement.velocity, VelocityMeasurement::backward_difference);
  EXPECT_EQ(s.measurement.encoder_resolution_rad, 1e-5);
  EXPECT_EQ(s.move.space, MoveSpace::cartesian);
  EXPECT_EQ(s.move.goal, Vec2(0.10, 0.45));
  EXPECT_EQ(s.laws[0].mbc_deflection_rate, MbcDeflectionRate::previous_torque);
}

TEST(ScenarioJson, AnInlineRobotNeedsNoResolver) {
  json j = minimal_scenario();
  j["robot"] = paper_robot_json();
  const Scenario s = scenario_from_json(j, {});
  EXPECT_EQ(s.robot.joints[1].stiffness_N_m_per_rad, 12062);
}

TEST(ScenarioJson, IntegersMayBeWrittenWithAZeroFraction) {
  json j = minimal_scenario();
  j["timing"] = {{"delay_samples", 2.0}};
  j["integrator"] = {{"max_steps", 1e6}};
  const Scenario s = parse(j);
  EXPECT_EQ(s.timing.delay_samples, 2);
  EXPECT_EQ(s.integrator.max_steps, 1000000);
}

// ---- the document and the robot ----

TEST(ScenarioJson, TheDocumentMustBeAnObject) {
  EXPECT_TRUE(only_issue(scenario_issues(json::array({1, 2})), "(document)", "[1,2]", "must be an object"));
}

TEST(ScenarioJson, RequiredKeys) {
  for (const char* key : {"robot", "move", "laws"}) {
    json j = minimal_scenario();
    j.erase(key);
    EXPECT_TRUE(only_issue(scenario_issues(j), key, "(missing)", "is required")) << key;
  }
  for (const char* key : {"start", "goal"}) {
    json j = minimal_scenario();
    j["move"].erase(key);
    EXPECT_TRUE(only_issue(scenario_issues(j), std::string("move.") + key, "(missing)", "is required")) << key;
  }
  json j = minimal_scenario();
  j["laws"][0].erase("law");
  EXPECT_TRUE(only_issue(scenario_issues(j), "laws[0].law", "(missing)", "is required"));
}

TEST(ScenarioJson, RobotMustBeAnIdOrAnObject) {
  json j = minimal_scenario();
  j["robot"] = 600;
  EXPECT_TRUE(only_issue(scenario_issues(j), "robot", "600", "must be a string (a robot id) or an object (a robot)"));
}

TEST(ScenarioJson, AnUnknownRobotIdComesFromTheResolver) {
  json j = minimal_scenario();
  j["robot"] = "scara-s800";
  EXPECT_TRUE(only_issue(scenario_issues(j), "robot", "scara-s800", "unknown robot; known: scara-s600"));
}

TEST(ScenarioJson, WithoutAResolverAnIdCannotBeUsed) {
  const auto issues = issues_of([] { (void)scenario_from_json(minimal_scenario(), {}); });
  EXPECT_TRUE(only_issue(issues, "robot", "\"scara-s600\"",
                         "robot ids cannot be resolved here; give an inline robot object"));
}

TEST(ScenarioJson, InlineRobotIssuesArePrefixedWithRobot) {
  json j = minimal_scenario();
  j["robot"] = paper_robot_json();
  j["robot"]["joints"][0].erase("mass_kg");
  j["robot"]["joints"][1]["damping_N_m_s_per_rad"] = 0;
  const auto issues = scenario_issues(j);
  EXPECT_EQ(issues.size(), 2u) << describe(issues);
  EXPECT_TRUE(has_issue(issues, "robot.joints[0].mass_kg", "(missing)", "is required"));
  EXPECT_TRUE(has_issue(issues, "robot.joints[1].damping_N_m_s_per_rad", "0", "must be in (0, 10000000]"));
}

// ---- unknown keys: every object of the format rejects a typo ----

struct UnknownKeyCase {
  const char* pointer;  // JSON pointer of the object
  const char* field;    // expected field of the issue
  std::span<const std::string_view> allowed;
};

std::string joined(std::span<const std::string_view> keys) {
  std::string text;
  for (const auto& k : keys) text += (text.empty() ? "" : ", ") + std::string(k);
  return text;
}

TEST(ScenarioJson, UnknownKeysAreRejectedInEveryObject) {
  const UnknownKeyCase cases[] = {
      {"", "durationn_s", kScenarioKeys},
      {"/plant", "plant.durationn_s", kPlantKeys},
      {"/move", "move.durationn_s", kMoveKeys},
      {"/timing", "timing.durationn_s", kTimingKeys},
      {"/measurement", "measurement.durationn_s", kMeasurementKeys},
      {"/model_error_percent", "model_error_percent.durationn_s", kModelErrorKeys},
      {"/laws/1", "laws[1].durationn_s", kLawKeys},
      {"/laws/0/gains", "laws[0].gains.durationn_s", kGainsKeys},
      {"/laws/2/model_error_percent", "laws[2].model_error_percent.durationn_s", kModelErrorKeys},
      {"/integrator", "integrator.durationn_s", kIntegratorKeys},
  };
  for (const auto& c : cases) {
    json j = full_scenario();
    j[json::json_pointer(c.pointer)]["durationn_s"] = 2;
    EXPECT_TRUE(only_issue(scenario_issues(j), c.field, "durationn_s", "unknown field; allowed: " + joined(c.allowed)))
        << c.pointer;
  }
}

TEST(ScenarioJson, TheMessageForAnUnknownTopLevelKeyListsTheFormat) {
  json j = minimal_scenario();
  j["laws_"] = json::array();
  EXPECT_TRUE(only_issue(scenario_issues(j), "laws_", "laws_",
                         "unknown field; allowed: name, description, robot, plant, move, duration_s, timing, "
                         "measurement, model_error_percent, laws, precision_band_m, output_period_s, "
                         "divergence_tip_error_m, wall_clock_budget_s, integrator"));
}

TEST(ScenarioJson, AHugeUnknownKeyIsTruncatedInTheMessage) {
  json j = minimal_scenario();
  j[std::string(1000, 'k')] = 1;
  const auto issues = scenario_issues(j);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, std::string(57, 'k') + "...");
  EXPECT_EQ(issues[0].value, std::string(57, 'k') + "...");
}

// ---- wrong types ----

struct TypeCase {
  const char* pointer;
  json value;
  const char* field;
  const char* value_text;
  const char* limit;
};

TEST(ScenarioJson, WrongTypesNameTheExpectedType) {
  const TypeCase cases[] = {
      {"/name", 5, "name", "5", "must be a string"},
      {"/description", json::array(), "description", "[]", "must be a string"},
      {"/duration_s", "2", "duration_s", "\"2\"", "must be a number"},
      {"/duration_s", true, "duration_s", "true", "must be a number"},
      {"/duration_s", nullptr, "duration_s", "null", "must be a number"},
      {"/precision_band_m", {1e-6}, "precision_band_m", "[1e-06]", "must be a number"},
      {"/output_period_s", "1e-4", "output_period_s", "\"1e-4\"", "must be a number"},
      {"/divergence_tip_error_m", json::object(), "divergence_tip_error_m", "{}", "must be a number"},
      {"/wall_clock_budget_s", "none", "wall_clock_budget_s", "\"none\"", "must be a number"},
      {"/plant", 5, "plant", "5", "must be an object"},
      {"/plant/motor_inertia_kg_m2", 0, "plant.motor_inertia_kg_m2", "0", "must be an array of 2 numbers"},
      {"/plant/dry_friction_velocity_scale_rad_per_s", "1e-4", "plant.dry_friction_velocity_scale_rad_per_s",
       "\"1e-4\"", "must be a number"},
      {"/move", json::array(), "move", "[]", "must be an object"},
      {"/move/start", {1.0}, "move.start", "[1.0]", "must be an array of 2 numbers"},
      {"/move/goal", {1, 2, 3}, "move.goal", "[1,2,3]", "must be an array of 2 numbers"},
      {"/move/goal", "home", "move.goal", "\"home\"", "must be an array of 2 numbers"},
      {"/move/start/1", "-pi/2", "move.start[1]", "\"-pi/2\"", "must be a number"},
      {"/move/start_time_s", "0", "move.start_time_s", "\"0\"", "must be a number"},
      {"/move/duration_s", false, "move.duration_s", "false", "must be a number"},
      {"/move/max_velocity_rad_per_s", 7, "move.max_velocity_rad_per_s", "7", "must be an array of 2 numbers"},
      {"/move/max_acceleration_rad_per_s2/0", nullptr, "move.max_acceleration_rad_per_s2[0]", "null",
       "must be a number"},
      {"/move/space", 1, "move.space", "1", "must be a string"},
      {"/timing", "continuous", "timing", "\"continuous\"", "must be an object"},
      {"/timing/rate_Hz", "10 kHz", "timing.rate_Hz", "\"10 kHz\"", "must be a number"},
      {"/measurement", true, "measurement", "true", "must be an object"},
      {"/measurement/encoder_resolution_rad", "0", "measurement.encoder_resolution_rad", "\"0\"",
       "must be a number"},
      {"/model_error_percent", 10, "model_error_percent", "10", "must be an object"},
      {"/model_error_percent/damping", "-10%", "model_error_percent.damping", "\"-10%\"", "must be a number"},
      {"/laws", json::object(), "laws", "{}", "must be an array"},
      {"/laws/1", "rigid", "laws[1]", "\"rigid\"", "must be an object"},
      {"/laws/0/label", 1, "laws[0].label", "1", "must be a string"},
      {"/laws/1/tr5_s", "0.3846", "laws[1].tr5_s", "\"0.3846\"", "must be a number"},
      {"/laws/0/gains", {1, 2}, "laws[0].gains", "[1,2]", "must be an object"},
      {"/laws/0/gains/kp/0", "a", "laws[0].gains.kp[0]", "\"a\"", "must be a number"},
      {"/laws/0/gains/kd", 700, "laws[0].gains.kd", "700", "must be an array of 2 numbers"},
      {"/laws/2/a11_kg_m2", "1.9", "laws[2].a11_kg_m2", "\"1.9\"", "must be a number"},
      {"/laws/2/c11_N_m_s", nullptr, "laws[2].c11_N_m_s", "null", "must be a number"},
      {"/laws/2/model_error_percent", -10, "laws[2].model_error_percent", "-10", "must be an object"},
      {"/laws/2/model_coupling_com_distance_m", "0", "laws[2].model_coupling_com_distance_m", "\"0\"",
       "must be a number"},
      {"/laws/2/mbc_deflection_rate", 0, "laws[2].mbc_deflection_rate", "0", "must be a string"},
      {"/integrator", 1, "integrator", "1", "must be an object"},
      {"/integrator/relative_tolerance", "1e-8", "integrator.relative_tolerance", "\"1e-8\"", "must be a number"},
      {"/integrator/reinit_at_ticks", 1, "integrator.reinit_at_ticks", "1", "must be a boolean"},
      {"/plant/dry_friction", "no", "plant.dry_friction", "\"no\"", "must be a boolean"},
      {"/integrator/reinit_at_ticks", "true", "integrator.reinit_at_ticks", "\"true\"", "must be a boolean"},
      {"/integrator/method", "rk4", "integrator.method", "\"rk4\"", "must be one of: automatic, cvode, fixed_step"},
      {"/integrator/substeps_per_tick", 1.5, "integrator.substeps_per_tick", "1.5", "must be an integer"},
  };
  for (const auto& c : cases) {
    json j = full_scenario();
    j[json::json_pointer(c.pointer)] = c.value;
    EXPECT_TRUE(only_issue(scenario_issues(j), c.field, c.value_text, c.limit)) << c.pointer;
  }
}

TEST(ScenarioJson, LawMustBeGiven) {
  json j = minimal_scenario();
  j["laws"][0]["law"] = nullptr;
  EXPECT_TRUE(only_issue(scenario_issues(j), "laws[0].law", "null", "must be a string"));
}

TEST(ScenarioJson, GainsNeedBothKpAndKd) {
  json j = minimal_scenario();
  j["laws"][0] = {{"law", "mbc"}, {"gains", {{"kp", {1, 1}}}}};
  const auto issues = scenario_issues(j);
  EXPECT_TRUE(has_issue(issues, "laws[0].gains.kd", "(missing)", "is required"));
}

// ---- enumerations ----

TEST(ScenarioJson, BadEnumNamesListTheChoices) {
  const TypeCase cases[] = {
      {"/timing/mode", "sampeld", "timing.mode", "\"sampeld\"", "must be one of: continuous, sampled"},
      {"/move/space", "task", "move.space", "\"task\"", "must be one of: joint, cartesian"},
      {"/move/elbow", "up", "move.elbow", "\"up\"", "must be one of: negative, positive"},
      {"/move/profile", "cubic", "move.profile", "\"cubic\"", "must be one of: quintic, septic"},
      {"/measurement/velocity", "estimated", "measurement.velocity", "\"estimated\"",
       "must be one of: exact, backward_difference"},
      {"/laws/1/law", "pid", "laws[1].law", "\"pid\"", "must be one of: mbc, rigid, feedforward_pd, composite, torque_feedback, flatness"},
      {"/laws/1/law", "MBC", "laws[1].law", "\"MBC\"", "must be one of: mbc, rigid, feedforward_pd, composite, torque_feedback, flatness"},
      {"/laws/2/mbc_deflection_rate", "explicit", "laws[2].mbc_deflection_rate", "\"explicit\"",
       "must be one of: automatic, implicit, previous_torque"},
  };
  for (const auto& c : cases) {
    json j = full_scenario();
    j[json::json_pointer(c.pointer)] = c.value;
    EXPECT_TRUE(only_issue(scenario_issues(j), c.field, c.value_text, c.limit)) << c.pointer;
  }
}

// ---- integers ----

TEST(ScenarioJson, IntegersMustBeWholeNumbersInRange) {
  const TypeCase cases[] = {
      {"/timing/delay_samples", 1.5, "timing.delay_samples", "1.5", "must be an integer"},
      {"/timing/delay_samples", "1", "timing.delay_samples", "\"1\"", "must be an integer"},
      {"/timing/delay_samples", 3000000000LL, "timing.delay_samples", "3000000000",
       "must be an integer in [-2147483648, 2147483647]"},
      {"/timing/delay_samples", -3e9, "timing.delay_samples", "-3000000000.0",
       "must be an integer in [-2147483648, 2147483647]"},
      {"/integrator/max_steps", 2.5e6 + 0.5, "integrator.max_steps", "2500000.5", "must be an integer"},
      {"/integrator/max_steps", 18446744073709551615ULL, "integrator.max_steps", "18446744073709551615",
       "must be an integer in [-9223372036854775808, 9223372036854775807]"},
      {"/integrator/max_steps", 1e19, "integrator.max_steps", "1e+19",
       "must be an integer in [-9223372036854775808, 9223372036854775807]"},
      {"/integrator/max_steps", true, "integrator.max_steps", "true", "must be an integer"},
  };
  for (const auto& c : cases) {
    json j = full_scenario();
    j["timing"] = {{"mode", "sampled"}};
    j[json::json_pointer(c.pointer)] = c.value;
    EXPECT_TRUE(only_issue(scenario_issues(j), c.field, c.value_text, c.limit)) << c.pointer;
  }
}

// ---- non-finite numbers (from code: JSON text cannot hold them) ----

TEST(ScenarioJson, NonFiniteNumbersAreRejectedBeforeCoreSeesThem) {
  json j = minimal_scenario();
  j["duration_s"] = std::numeric_limits<double>::infinity();
  j["move"]["goal"][1] = -std::numeric_limits<double>::infinity();
  j["laws"][0]["tr5_s"] = std::nan("");
  const auto issues = scenario_issues(j);
  EXPECT_EQ(issues.size(), 3u) << describe(issues);
  EXPECT_TRUE(has_issue(issues, "duration_s", "inf", "must be a finite number"));
  EXPECT_TRUE(has_issue(issues, "move.goal[1]", "-inf", "must be a finite number"));
  EXPECT_TRUE(has_issue(issues, "laws[0].tr5_s", "NaN", "must be a finite number"));
}

// ---- values are JSON text, truncated ----

TEST(ScenarioJson, LongValuesAreTruncatedToSixtyCharacters) {
  json j = minimal_scenario();
  j["duration_s"] = std::string(100, 'x');
  const auto issues = scenario_issues(j);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].value, "\"" + std::string(56, 'x') + "...");
  EXPECT_EQ(issues[0].value.size(), 60u);
}

// ---- every issue at once, without echoes ----

TEST(ScenarioJson, AllStructuralAndSemanticIssuesComeInOneError) {
  json j = full_scenario();
  j["timing"]["mode"] = "sampeld";            // structural
  j["laws"][1]["tr5_s"] = 0;                  // core: out of range
  j["integrator"]["max_steps"] = 0;           // core: out of range
  j["move"]["goal"] = "home";                 // structural
  j["plant"]["dry_friction_velocity_scale_rad_per_s"] = -1;  // core
  j["colour"] = "red";                        // structural
  const auto issues = scenario_issues(j);
  EXPECT_EQ(issues.size(), 6u) << describe(issues);
  EXPECT_TRUE(has_issue(issues, "timing.mode", "\"sampeld\"", "must be one of: continuous, sampled"));
  EXPECT_TRUE(has_issue(issues, "laws[1].tr5_s", "0", "must be in [0.0001, 100]"));
  EXPECT_TRUE(has_issue(issues, "integrator.max_steps", "0", "must be in [1, 100000000]"));
  EXPECT_TRUE(has_issue(issues, "move.goal", "\"home\"", "must be an array of 2 numbers"));
  EXPECT_TRUE(has_issue(issues, "plant.dry_friction_velocity_scale_rad_per_s", "-1", "must be in (0, 1]"));
  EXPECT_TRUE(has_issue(issues, "colour", "colour", "unknown field; allowed: name, description, robot, plant, move, "
                                                    "duration_s, timing, measurement, model_error_percent, laws, "
                                                    "precision_band_m, output_period_s, divergence_tip_error_m, "
                                                    "wall_clock_budget_s, integrator"));
}

TEST(ScenarioJson, AFieldThatCouldNotBeReadIsNotReportedAgainByCore) {
  // A law that is not an object keeps the defaults (no tr5_s, no gains); core
  // would add "laws[0] = mbc: needs tr5_s or gains".
  json j = minimal_scenario();
  j["laws"][0] = 5;
  EXPECT_TRUE(only_issue(scenario_issues(j), "laws[0]", "5", "must be an object"));
  // A missing robot leaves zero parameters, which core would reject field by field.
  j = minimal_scenario();
  j.erase("robot");
  EXPECT_TRUE(only_issue(scenario_issues(j), "robot", "(missing)", "is required"));
}

TEST(ScenarioJson, ValidationErrorTextJoinsEveryIssue) {
  json j = minimal_scenario();
  j["duration_s"] = "2";
  j["name"] = 1;
  try {
    (void)parse(j);
    FAIL() << "expected a ValidationError";
  } catch (const ValidationError& e) {
    EXPECT_STREQ(e.what(), "name = 1: must be a string; duration_s = \"2\": must be a number");
  }
}

}  // namespace
}  // namespace flextune::api::test
