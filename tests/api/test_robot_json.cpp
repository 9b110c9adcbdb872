// Robot files: the mapping to RobotParameters (units), round trips, every
// structural message and every range check of core's
// validate_robot_parameters as it reaches a JSON user.
#include <cmath>
#include <limits>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "flextune/api/keys.hpp"
#include "flextune/types.hpp"
#include "test_support.hpp"

namespace flextune::api::test {
namespace {

std::vector<ValidationIssue> robot_issues(const json& robot, const std::string& prefix = "robot") {
  return issues_of([&] { (void)robot_from_json(robot, prefix); });
}

/// Field-by-field equality; NaN equals NaN (a mode's unmeasured damping).
void expect_same_robot(const RobotParameters& a, const RobotParameters& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.name, b.name);
  for (size_t i = 0; i < 2; ++i) {
    const auto &x = a.joints[i], &y = b.joints[i];
    EXPECT_EQ(x.length_m, y.length_m);
    EXPECT_EQ(x.mass_kg, y.mass_kg);
    EXPECT_EQ(x.com_distance_m, y.com_distance_m);
    EXPECT_EQ(x.inertia_kg_m2, y.inertia_kg_m2);
    EXPECT_EQ(x.dry_friction_N_m, y.dry_friction_N_m);
    EXPECT_EQ(x.viscous_friction_N_m_s_per_rad, y.viscous_friction_N_m_s_per_rad);
    EXPECT_EQ(x.stiffness_N_m_per_rad, y.stiffness_N_m_per_rad);
    EXPECT_EQ(x.damping_N_m_s_per_rad, y.damping_N_m_s_per_rad);
    EXPECT_EQ(x.max_velocity_rad_per_s, y.max_velocity_rad_per_s);
    EXPECT_EQ(x.max_acceleration_rad_per_s2, y.max_acceleration_rad_per_s2);
  }
  ASSERT_EQ(a.measured_modes.size(), b.measured_modes.size());
  for (size_t m = 0; m < a.measured_modes.size(); ++m) {
    const auto &x = a.measured_modes[m], &y = b.measured_modes[m];
    EXPECT_EQ(x.q2_rad, y.q2_rad);
    for (size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(x.frequencies_Hz[k], y.frequencies_Hz[k]);
      if (std::isnan(x.damping_ratios[k])) {
        EXPECT_TRUE(std::isnan(y.damping_ratios[k]));
      } else {
        EXPECT_EQ(x.damping_ratios[k], y.damping_ratios[k]);
      }
    }
  }
}

TEST(RobotJson, MapsThePaperRobotWithDegreesConvertedToRadians) {
  const RobotParameters r = robot_from_json(paper_robot_json());
  EXPECT_EQ(r.id, "scara-s600");
  EXPECT_EQ(r.name, "Adept Cobra S600, axes 1 and 2");
  EXPECT_EQ(r.joints[0].length_m, 0.324489);
  EXPECT_EQ(r.joints[1].mass_kg, 6.21);
  EXPECT_EQ(r.joints[0].stiffness_N_m_per_rad, 124743);
  EXPECT_EQ(r.joints[1].damping_N_m_s_per_rad, 12.983);
  EXPECT_EQ(r.joints[0].max_velocity_rad_per_s, 386 * kDegToRad);
  EXPECT_EQ(r.joints[1].max_acceleration_rad_per_s2, 720 * kDegToRad);
  EXPECT_NEAR(r.joints[1].max_velocity_rad_per_s, 12.566370614359172, 1e-15);  // 720 deg/s = 4 pi rad/s
  ASSERT_EQ(r.measured_modes.size(), 3u);
  EXPECT_EQ(r.measured_modes[1].q2_rad, 45 * kDegToRad);
  EXPECT_EQ(r.measured_modes[0].damping_ratios[0], 0.0951);
  EXPECT_EQ(r.measured_modes[2].frequencies_Hz[1], 75.01);
  EXPECT_TRUE(std::isnan(r.measured_modes[1].damping_ratios[0]));
  EXPECT_TRUE(std::isnan(r.measured_modes[1].damping_ratios[1]));
}

TEST(RobotJson, SourceAndMeasuredModesAreOptional) {
  json j = paper_robot_json();
  j.erase("source");
  j.erase("measured_modes");
  const RobotParameters r = robot_from_json(j);
  EXPECT_TRUE(r.measured_modes.empty());
}

TEST(RobotJson, JsonToStructToJsonGivesTheFileBackWithoutSource) {
  json j = paper_robot_json();
  const json written = robot_to_json(robot_from_json(j));
  j.erase("source");  // RobotParameters has no place for it
  EXPECT_EQ(written, j) << written.dump(2);
  // The limits are written in rad/s, to the bit (386 deg/s).
  EXPECT_EQ(written["joints"][0]["max_velocity_rad_per_s"].dump(), "6.736970912698112");
}

TEST(RobotJson, StructToJsonToStructIsExact) {
  const RobotParameters r = robot_from_json(paper_robot_json());
  expect_same_robot(robot_from_json(robot_to_json(r)), r);
  // The text too: a file written and read back gives the same doubles.
  expect_same_robot(robot_from_json(json::parse(robot_to_json(r).dump())), r);
}

TEST(RobotJson, DegreesRoundTripExactlyOverManyValues) {
  // Every quarter degree over q2's range, and decimals that do not divide
  // evenly: the measured modes' q2_deg written is the value that was read.
  RobotParameters r = robot_from_json(paper_robot_json());
  int mismatches = 0;
  for (int i = -1436; i <= 1436 && mismatches < 5; ++i) {
    const double degrees = i * 0.25 + (i % 7) * 0.001;
    r.measured_modes[1].q2_rad = degrees * kDegToRad;
    const json j = robot_to_json(r);
    const double written = j["measured_modes"][1]["q2_deg"].get<double>();
    if (written != degrees) {
      ++mismatches;
      ADD_FAILURE() << degrees << " deg written as " << j["measured_modes"][1]["q2_deg"].dump();
    }
    if (robot_from_json(j).measured_modes[1].q2_rad != r.measured_modes[1].q2_rad) {
      ++mismatches;
      ADD_FAILURE() << degrees << " deg does not read back to the same radians";
    }
  }
}

TEST(RobotJson, AJointLimitInDegreesIsReadAsRadiansAndWrittenInRadians) {
  // One unit per concept: the move limits are rad/s and rad/s^2 in robot and
  // scenario files alike; a datasheet's deg/s is read and converted.
  json j = paper_robot_json();
  for (json& joint : j["joints"]) {
    joint["max_velocity_deg_per_s"] = 386;
    joint.erase("max_velocity_rad_per_s");
  }
  const RobotParameters r = robot_from_json(j);
  EXPECT_EQ(r.joints[0].max_velocity_rad_per_s, 386 * kDegToRad);
  EXPECT_EQ(r.joints[1].max_velocity_rad_per_s, 386 * kDegToRad);
  const json written = robot_to_json(r);
  EXPECT_EQ(written["joints"][0]["max_velocity_rad_per_s"].get<double>(), 386 * kDegToRad);
  EXPECT_FALSE(written["joints"][0].contains("max_velocity_deg_per_s"));
  // Both units at once, or a degree value out of range, are refused by name.
  json both = paper_robot_json();
  both["joints"][0]["max_acceleration_deg_per_s2"] = 386;
  EXPECT_TRUE(only_issue(robot_issues(both), "robot.joints[0].max_acceleration_deg_per_s2", "386",
                         "must be absent when max_acceleration_rad_per_s2 is given (one unit per limit)"));
  json fast = j;
  fast["joints"][1]["max_velocity_deg_per_s"] = 2e5;
  EXPECT_TRUE(only_issue(robot_issues(fast), "robot.joints[1].max_velocity_deg_per_s", "200000", "must be in (0, 100000]"));
  json none = paper_robot_json();
  none["joints"][0].erase("max_velocity_rad_per_s");
  EXPECT_TRUE(only_issue(robot_issues(none), "robot.joints[0].max_velocity_rad_per_s", "(missing)", "is required"));
  json zero = paper_robot_json();
  zero["joints"][0]["max_velocity_rad_per_s"] = 0;
  EXPECT_TRUE(only_issue(robot_issues(zero), "robot.joints[0].max_velocity_rad_per_s", "0", "must be in (0, 2000]"));
}

TEST(RobotJson, NaNDampingRatiosAreLeftOutAndOtherNonFiniteValuesBecomeNull) {
  RobotParameters r = robot_from_json(paper_robot_json());
  const json j = robot_to_json(r);
  EXPECT_FALSE(j["measured_modes"][1].contains("damping_ratios"));
  r.joints[0].mass_kg = std::numeric_limits<double>::infinity();
  r.measured_modes[0].damping_ratios[1] = std::numeric_limits<double>::quiet_NaN();
  const json k = robot_to_json(r);
  EXPECT_TRUE(k["joints"][0]["mass_kg"].is_null());
  EXPECT_TRUE(k["measured_modes"][0]["damping_ratios"][1].is_null());
  EXPECT_EQ(k.dump().find("NaN"), std::string::npos);
  // ...and the parser says what is wrong with the null.
  EXPECT_TRUE(has_issue(robot_issues(k), "robot.joints[0].mass_kg", "null", "must be a number"));
}

// ---- structural issues ----

TEST(RobotJson, NotAnObject) {
  EXPECT_TRUE(only_issue(robot_issues(json(5)), "robot", "5", "must be an object"));
  EXPECT_TRUE(only_issue(robot_issues(json::array(), ""), "(document)", "[]", "must be an object"));
}

TEST(RobotJson, FieldPrefixNamesTheFields) {
  json j = paper_robot_json();
  j.erase("id");
  EXPECT_TRUE(only_issue(robot_issues(j, "arm"), "arm.id", "(missing)", "is required"));
}

TEST(RobotJson, RequiredTopLevelKeys) {
  for (const char* key : {"id", "name", "joints"}) {
    json j = paper_robot_json();
    j.erase(key);
    EXPECT_TRUE(only_issue(robot_issues(j), std::string("robot.") + key, "(missing)", "is required"));
  }
}

TEST(RobotJson, UnknownKeyListsTheAllowedOnes) {
  json j = paper_robot_json();
  j["colour"] = "grey";
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.colour", "colour",
                         "unknown field; allowed: id, name, source, urdf, joints, measured_modes"));
}

TEST(RobotJson, UnknownJointKeyCatchesATypo) {
  json j = paper_robot_json();
  j["joints"][1]["stifness_N_m_per_rad"] = j["joints"][1]["stiffness_N_m_per_rad"];
  j["joints"][1].erase("stiffness_N_m_per_rad");
  const auto issues = robot_issues(j);
  ASSERT_EQ(issues.size(), 2u) << describe(issues);
  EXPECT_TRUE(has_issue(issues, "robot.joints[1].stifness_N_m_per_rad", "stifness_N_m_per_rad",
                        "unknown field; allowed: length_m, mass_kg, com_distance_m, inertia_kg_m2, "
                        "dry_friction_N_m, viscous_friction_N_m_s_per_rad, stiffness_N_m_per_rad, "
                        "damping_N_m_s_per_rad, max_velocity_rad_per_s, max_acceleration_rad_per_s2, "
                        "max_velocity_deg_per_s, max_acceleration_deg_per_s2"));
  // The value it then lacks is reported once, not again as "0: must be in (0, ...]".
  EXPECT_TRUE(has_issue(issues, "robot.joints[1].stiffness_N_m_per_rad", "(missing)", "is required"));
}

TEST(RobotJson, EveryJointKeyIsRequiredAndMustBeANumber) {
  // The SI keys; the last two, the limits in degrees, are their alternatives
  // (AJointLimitInDegreesIsReadAsRadiansAndWrittenInRadians).
  for (const auto& key : std::span(kJointKeys).first(kJointKeys.size() - 2)) {
    const std::string field = "robot.joints[0]." + std::string(key);
    json missing = paper_robot_json();
    missing["joints"][0].erase(std::string(key));
    EXPECT_TRUE(only_issue(robot_issues(missing), field, "(missing)", "is required")) << key;
    json text = paper_robot_json();
    text["joints"][0][std::string(key)] = "12";
    EXPECT_TRUE(only_issue(robot_issues(text), field, "\"12\"", "must be a number")) << key;
  }
}

TEST(RobotJson, IdMustBeAShortLowerCaseName) {
  json j = paper_robot_json();
  j["id"] = "../Scara S600";
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.id", "\"../Scara S600\"", "must match [a-z0-9-]{1,64}"));
  j["id"] = std::string(65, 'a');
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.id", "\"" + std::string(56, 'a') + "...",
                         "must match [a-z0-9-]{1,64}"));
  j["id"] = 600;
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.id", "600", "must be a string"));
}

TEST(RobotJson, NameMustBeAString) {
  json j = paper_robot_json();
  j["name"] = nullptr;
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.name", "null", "must be a string"));
}

TEST(RobotJson, JointsAreOneToEightObjects) {
  json j = paper_robot_json();
  j.erase("measured_modes");  // two-link identification data
  j["joints"].push_back(j["joints"][1]);
  EXPECT_EQ(robot_from_json(j).joints.size(), 3u);
  for (int i = 0; i < 6; ++i) j["joints"].push_back(j["joints"][1]);  // nine
  const auto issues = robot_issues(j);
  ASSERT_EQ(issues.size(), 1u) << describe(issues);
  EXPECT_EQ(issues[0].field, "robot.joints");
  EXPECT_EQ(issues[0].limit, "must be an array of 1 to 8 objects, one per joint from the base");
  EXPECT_EQ(issues[0].value.size(), 60u);  // truncated JSON text
  EXPECT_EQ(issues[0].value.substr(57), "...");
  j["joints"] = json::array();
  EXPECT_TRUE(has_issue(robot_issues(j), "robot.joints", "[]", "must be an array of 1 to 8 objects, one per joint from the base"));
  j["joints"] = json::array({1, 2});
  EXPECT_TRUE(has_issue(robot_issues(j), "robot.joints[0]", "1", "must be an object"));
  EXPECT_TRUE(has_issue(robot_issues(j), "robot.joints[1]", "2", "must be an object"));
  // Measured modes are the two-link identification's: refused on another arm.
  json three = paper_robot_json();
  three["joints"].push_back(three["joints"][1]);
  EXPECT_TRUE(has_issue(robot_issues(three), "robot.measured_modes", "3 entries",
                        "must be empty for an arm of 3 joints (modal identification is written for two links)"));
}

TEST(RobotJson, MeasuredModesStructure) {
  json j = paper_robot_json();
  j["measured_modes"] = "none";
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.measured_modes", "\"none\"", "must be an array"));
  j = paper_robot_json();
  j["measured_modes"][2] = 90;
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.measured_modes[2]", "90", "must be an object"));
  j = paper_robot_json();
  j["measured_modes"][1].erase("q2_deg");
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.measured_modes[1].q2_deg", "(missing)", "is required"));
  j = paper_robot_json();
  j["measured_modes"][1].erase("frequencies_Hz");
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.measured_modes[1].frequencies_Hz", "(missing)", "is required"));
  j = paper_robot_json();
  j["measured_modes"][0]["frequencies_Hz"] = {20.33};
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.measured_modes[0].frequencies_Hz", "[20.33]",
                         "must be an array of 2 numbers"));
  j = paper_robot_json();
  j["measured_modes"][0]["damping_ratios"] = {0.1, "x"};
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.measured_modes[0].damping_ratios[1]", "\"x\"", "must be a number"));
  j = paper_robot_json();
  j["measured_modes"][0]["zeta"] = 1;
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.measured_modes[0].zeta", "zeta",
                         "unknown field; allowed: q2_deg, frequencies_Hz, damping_ratios"));
}

TEST(RobotJson, NonFiniteNumbersBuiltInCodeAreRejected) {
  // JSON text cannot hold inf (parse_json_document rejects 1e400), but a
  // document built in code can.
  json j = paper_robot_json();
  j["joints"][0]["stiffness_N_m_per_rad"] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.joints[0].stiffness_N_m_per_rad", "inf", "must be a finite number"));
  j["joints"][0]["stiffness_N_m_per_rad"] = -std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.joints[0].stiffness_N_m_per_rad", "NaN", "must be a finite number"));
}

TEST(RobotJson, AllIssuesAreCollected) {
  json j = paper_robot_json();
  j.erase("name");
  j["joints"][0]["mass_kg"] = -1;
  j["joints"][1]["length_m"] = "long";
  j["measured_modes"][0]["frequencies_Hz"] = {0, 81.96};
  const auto issues = robot_issues(j);
  EXPECT_EQ(issues.size(), 4u) << describe(issues);
  EXPECT_TRUE(has_issue(issues, "robot.name", "(missing)", "is required"));
  EXPECT_TRUE(has_issue(issues, "robot.joints[1].length_m", "\"long\"", "must be a number"));
  EXPECT_TRUE(has_issue(issues, "robot.joints[0].mass_kg", "-1", "must be in (0, 10000]"));
  EXPECT_TRUE(has_issue(issues, "robot.measured_modes[0].frequencies_Hz[0]", "0", "must be > 0"));
}

// ---- core's range checks (validate_robot_parameters), one per rule ----

struct RangeCase {
  const char* key;
  double bad;
  const char* value;
  const char* limit;
};

// Readable parameter names in test listings (gtest would print raw bytes).
void PrintTo(const RangeCase& c, std::ostream* out) { *out << c.key << " = " << c.value; }

class RobotJointRange : public testing::TestWithParam<RangeCase> {};

TEST_P(RobotJointRange, NamesFieldValueAndLimitOnBothJoints) {
  const RangeCase c = GetParam();
  for (int joint = 0; joint < 2; ++joint) {
    json j = paper_robot_json();
    j["joints"][static_cast<size_t>(joint)][c.key] = c.bad;
    EXPECT_TRUE(only_issue(robot_issues(j), "robot.joints[" + std::to_string(joint) + "]." + c.key, c.value, c.limit));
  }
}

INSTANTIATE_TEST_SUITE_P(
    CoreRanges, RobotJointRange,
    testing::Values(RangeCase{"length_m", 0, "0", "must be in (0, 10]"},
                    RangeCase{"length_m", 10.5, "10.5", "must be in (0, 10]"},
                    RangeCase{"mass_kg", 0, "0", "must be in (0, 10000]"},
                    RangeCase{"mass_kg", 2e4, "20000", "must be in (0, 10000]"},
                    RangeCase{"com_distance_m", -0.1, "-0.1", "must be in [0, 10]"},
                    RangeCase{"com_distance_m", 11, "11", "must be in [0, 10]"},
                    RangeCase{"inertia_kg_m2", -0.01, "-0.01", "must be in [0, 10000]"},
                    RangeCase{"inertia_kg_m2", 2e4, "20000", "must be in [0, 10000]"},
                    RangeCase{"dry_friction_N_m", -1, "-1", "must be in [0, 10000]"},
                    RangeCase{"dry_friction_N_m", 2e4, "20000", "must be in [0, 10000]"},
                    RangeCase{"viscous_friction_N_m_s_per_rad", -1, "-1", "must be in [0, 100000]"},
                    RangeCase{"viscous_friction_N_m_s_per_rad", 2e5, "200000", "must be in [0, 100000]"},
                    RangeCase{"stiffness_N_m_per_rad", 0, "0", "must be in (0, 1000000000]"},
                    RangeCase{"stiffness_N_m_per_rad", 2e9, "2000000000", "must be in (0, 1000000000]"},
                    RangeCase{"damping_N_m_s_per_rad", 0, "0", "must be in (0, 10000000]"},
                    RangeCase{"damping_N_m_s_per_rad", 2e7, "20000000", "must be in (0, 10000000]"},
                    RangeCase{"max_velocity_rad_per_s", 0, "0", "must be in (0, 2000]"},
                    RangeCase{"max_velocity_rad_per_s", -10, "-10", "must be in (0, 2000]"},
                    RangeCase{"max_velocity_rad_per_s", 2e5, "200000", "must be in (0, 2000]"},
                    RangeCase{"max_acceleration_rad_per_s2", 0, "0", "must be in (0, 200000]"},
                    RangeCase{"max_acceleration_rad_per_s2", 2e7, "20000000", "must be in (0, 200000]"}));

TEST(RobotJson, Link2InertiaMustMakeTheInertiaMatrixPositiveDefinite) {
  json j = paper_robot_json();
  j["joints"][1]["com_distance_m"] = 0;
  j["joints"][1]["inertia_kg_m2"] = 0;
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.joints[1].inertia_kg_m2", "0",
                         "m2 Lc2^2 + I2 must be > 0 for a positive definite inertia matrix"));
}

TEST(RobotJson, Link1InertiaMustMakeTheInertiaMatrixPositiveDefinite) {
  json j = paper_robot_json();
  j["joints"][0]["com_distance_m"] = 0;
  j["joints"][0]["inertia_kg_m2"] = 0;
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.joints[0].inertia_kg_m2", "0",
                         "m1 Lc1^2 + I1 must be > 0 for a positive definite inertia matrix"));
}

TEST(RobotJson, MeasuredModeConfigurationWithinOneTurnEachWay) {
  json j = paper_robot_json();
  j["measured_modes"][2]["q2_deg"] = 400;
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.measured_modes[2].q2_deg", "400", "must be in [-360, 360]"));
  j["measured_modes"][2]["q2_deg"] = -360;
  EXPECT_NO_THROW((void)robot_from_json(j));
}

TEST(RobotJson, MeasuredFrequenciesMustBePositive) {
  json j = paper_robot_json();
  j["measured_modes"][1]["frequencies_Hz"][1] = -80;
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.measured_modes[1].frequencies_Hz[1]", "-80", "must be > 0"));
}

TEST(RobotJson, MeasuredDampingRatiosWithinZeroAndOne) {
  json j = paper_robot_json();
  j["measured_modes"][0]["damping_ratios"][0] = 9.51;  // percent instead of a ratio
  EXPECT_TRUE(only_issue(robot_issues(j), "robot.measured_modes[0].damping_ratios[0]", "9.51", "must be in [0, 1]"));
}

}  // namespace
}  // namespace flextune::api::test
