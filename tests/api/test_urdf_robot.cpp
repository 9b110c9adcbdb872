// Robot files that name a URDF for their links (issue 17 point 1): the
// shipped scara-s600-urdf (presets/robots) runs the paper's comparison with
// the numbers of scara-s600's closed forms; what a URDF robot cannot have
// is refused by field: a link parameter beside the URDF, a file outside
// the robots folder, an inline robot naming one, a joint count other than
// the chain's, measured modes, and the two-link closed forms' features. Its
// eq. 10 gains scan each joint's own a_ii and c_ii.
#include <filesystem>
#include <fstream>
#include <string>

#include "flextune/api/robot_directory.hpp"
#include "flextune/api/robot_json.hpp"
#include "flextune/api/scenario_file.hpp"
#include "flextune/api/scenario_json.hpp"
#include "flextune/gains.hpp"
#include "flextune/simulation.hpp"
#include "schema_validator.hpp"
#include "test_support.hpp"

namespace flextune::api::test {
namespace {

const std::filesystem::path kRobots = std::filesystem::path(FLEXTUNE_PRESET_DIR) / "robots";

const SchemaValidator& validator() {
  static const SchemaValidator schemas(FLEXTUNE_SCHEMA_DIR);
  return schemas;
}

json urdf_robot_json() {
  std::ifstream in(kRobots / "scara-s600-urdf.json");
  return json::parse(in);
}

/// Reads the shipped URDFs, as robots_from_directory does.
std::string read_shipped(const std::string& file) {
  std::ifstream in(kRobots / file);
  if (!in) throw std::runtime_error("no such file");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// An issue at `field` whose value and limit contain these texts.
testing::AssertionResult has_issue_like(const std::vector<ValidationIssue>& issues, const std::string& field,
                                        const std::string& value_part, const std::string& limit_part) {
  for (const auto& i : issues) {
    if (i.field == field && i.value.find(value_part) != std::string::npos && i.limit.find(limit_part) != std::string::npos) {
      return testing::AssertionSuccess();
    }
  }
  return testing::AssertionFailure() << "no issue at " << field << " like {" << value_part << ": " << limit_part << "} among"
                                     << describe(issues);
}

std::vector<ValidationIssue> issues_of_robot(const json& robot, const UrdfFileReader& reader = read_shipped) {
  return issues_of([&] { (void)robot_from_json(robot, "robot", reader); });
}

TEST(UrdfRobot, TheShippedOneRunsThePapersComparisonWithTheClosedFormsNumbers) {
  const auto resolve = robots_from_directory(kRobots);
  const RobotParameters from_urdf = resolve("scara-s600-urdf");
  ASSERT_TRUE(from_urdf.urdf.has_value());
  EXPECT_EQ(from_urdf.urdf->file, "urdf/scara-s600.urdf");
  EXPECT_EQ(RobotModel(from_urdf).lengths_m(), RobotModel(resolve("scara-s600")).lengths_m());
  Scenario closed_forms = load_scenario_file(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "paper-table4.json", resolve);
  Scenario urdf = closed_forms;  // its three laws at the paper's gains (given, so no eq. 10 scan)
  urdf.robot = from_urdf;
  const SimulationResult a = simulate(closed_forms), b = simulate(urdf);
  ASSERT_EQ(a.laws.size(), b.laws.size());
  for (size_t i = 0; i < a.laws.size(); ++i) {
    const LawMetrics &ma = a.laws[i].metrics, &mb = b.laws[i].metrics;
    ASSERT_EQ(b.laws[i].status, a.laws[i].status) << a.laws[i].label;
    ::testing::Test::RecordProperty(a.laws[i].label + "_max_abs_ex_m", format_number(ma.max_abs_ex_m) + " / " +
                                                                           format_number(mb.max_abs_ex_m));
    // The rigid law and feedforward + PD lag by about 0.25 mm: the same within 1e-5 of it (measured: 2e-9
    // and 1.7e-6). MBC's error is integration noise (2.6 nm with the closed forms, 1.3 nm through KDL),
    // which the two right-hand sides' round-off reshuffles: both under 10 nm.
    if (a.laws[i].settings.kind == LawKind::mbc) {
      EXPECT_LT(std::max(ma.max_abs_ex_m, ma.max_abs_ey_m), 1e-8);
      EXPECT_LT(std::max(mb.max_abs_ex_m, mb.max_abs_ey_m), 1e-8);
      continue;
    }
    EXPECT_NEAR(mb.max_abs_ex_m, ma.max_abs_ex_m, 1e-5 * ma.max_abs_ex_m) << a.laws[i].label;
    EXPECT_NEAR(mb.max_abs_ey_m, ma.max_abs_ey_m, 1e-5 * ma.max_abs_ey_m) << a.laws[i].label;
  }
}

TEST(UrdfRobot, ItRoundTripsWithItsFileAndNoLinkParameters) {
  const RobotParameters robot = robot_from_json(urdf_robot_json(), "robot", read_shipped);
  const json written = robot_to_json(robot);
  EXPECT_EQ(written["urdf"], urdf_robot_json()["urdf"]);
  for (const json& joint : written["joints"]) EXPECT_FALSE(joint.contains("length_m") || joint.contains("mass_kg"));
  const RobotParameters again = robot_from_json(written, "robot", read_shipped);
  EXPECT_EQ(again.urdf->text, robot.urdf->text);
  EXPECT_EQ(again.joints[1].stiffness_N_m_per_rad, 12062);
}

TEST(UrdfRobot, WhatItCannotHaveIsRefusedByField) {
  json with_link = urdf_robot_json();
  with_link["joints"][0]["mass_kg"] = 12;
  EXPECT_TRUE(has_issue_like(issues_of_robot(with_link), "robot.joints[0].mass_kg", "12", "must be absent"));

  for (const char* file : {"../scara-s600.urdf", "/etc/passwd.urdf", "urdf//x.urdf", "urdf/scara-s600.xml", "URDF/a.urdf"}) {
    json outside = urdf_robot_json();
    outside["urdf"]["file"] = file;
    EXPECT_TRUE(has_issue_like(issues_of_robot(outside), "robot.urdf.file", "", kUrdfFileRule)) << file;
  }
  json missing = urdf_robot_json();
  missing["urdf"]["file"] = "urdf/none.urdf";
  EXPECT_TRUE(has_issue_like(issues_of_robot(missing), "robot.urdf.file", "urdf/none.urdf", "cannot be read"));
  EXPECT_TRUE(has_issue_like(issues_of_robot(urdf_robot_json(), {}), "robot.urdf.file", "", "a robot given inline cannot"));

  json three = urdf_robot_json();
  three["joints"].push_back(three["joints"][1]);
  EXPECT_TRUE(has_issue_like(issues_of_robot(three), "robot.joints", "3 entries", "one per moving joint"));
  json tip = urdf_robot_json();
  tip["urdf"]["tip_link"] = "gripper";
  EXPECT_TRUE(has_issue_like(issues_of_robot(tip), "robot.urdf.tip_link", "gripper", "must be a link of the URDF"));
  json modes = urdf_robot_json();
  modes["measured_modes"] = paper_robot_json()["measured_modes"];
  EXPECT_TRUE(has_issue_like(issues_of_robot(modes), "robot.measured_modes", "3 entries", "must be empty for a robot of a URDF"));
}

TEST(UrdfRobot, EveryKeyOfItsUrdfIsRequired) {
  const json& schema = validator().schema("robot.schema.json");
  EXPECT_EQ(schema["properties"]["urdf"]["required"], json::parse(R"(["file", "base_link", "tip_link"])"));
  for (const char* key : {"file", "base_link", "tip_link"}) {
    json robot = urdf_robot_json();
    robot["urdf"].erase(key);
    EXPECT_TRUE(has_issue_like(issues_of_robot(robot), std::string("robot.urdf.") + key, "(missing)", "is required"));
    EXPECT_FALSE(validator().validate(robot, "robot.schema.json").empty()) << key;
  }
  EXPECT_TRUE(validator().validate(urdf_robot_json(), "robot.schema.json").empty());
  json with_link = urdf_robot_json();
  with_link["joints"][0]["length_m"] = 0.3;  // a joint with a link and without: neither of the schema's two kinds
  with_link["joints"][0]["mass_kg"] = 12;
  EXPECT_FALSE(validator().validate(with_link, "robot.schema.json").empty());
}

TEST(UrdfRobot, EqTenScansEachJointsOwnAiiAndCiiJointOnesAreThePapersA11AndC11) {
  // Feedforward + PD's gains from t_r5% alone: on the closed forms the
  // paper's rule (joint 1's a11 and c11 for both joints); on the URDF each
  // joint's own, joint 1's from KDL's A and dc/d(dq) along the same move.
  const auto resolve = robots_from_directory(kRobots);
  Scenario closed = load_scenario_file(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "paper-table4.json", resolve);
  closed.laws[2].gains.reset();
  Scenario urdf = closed;
  urdf.robot = resolve("scara-s600-urdf");
  const Gains paper = resolve_law_gains(closed, 2), from_kdl = resolve_law_gains(urdf, 2);
  // The per-joint scan takes 101 samples (gains.hpp), the paper's 2001: at
  // the same 101 the closed forms give KDL's joint 1 to round-off, and the
  // paper's finer scan moves Kd by 1.8e-7 relative.
  const PointToPointMove move = resolve_move(closed, RobotModel(closed.robot));
  const FeedforwardGainInputs coarse = feedforward_gain_inputs(inertial_constants(closed.robot), move, 101);
  const Gains paper_at_101 = feedforward_gains(*closed.laws[2].tr5_s, coarse, 1.0, 2);
  EXPECT_NEAR(from_kdl.kp(0), paper_at_101.kp(0), 1e-12 * paper.kp(0));
  EXPECT_NEAR(from_kdl.kd(0), paper_at_101.kd(0), 1e-9 * paper.kd(0));
  EXPECT_NEAR(from_kdl.kp(0), paper.kp(0), 1e-12 * paper.kp(0));
  ::testing::Test::RecordProperty("kd_relative_to_the_papers_scan",
                                  format_number(std::abs(from_kdl.kd(0) - paper.kd(0)) / paper.kd(0)));
  EXPECT_NEAR(from_kdl.kd(0), paper.kd(0), 1e-6 * paper.kd(0));
  // Joint 2: A22 = I2 + m2 Lc2^2 at every pose and c2 = h dq1^2 has no dq2 (Table 2).
  const double a22 = 0.212 + 6.21 * 0.225 * 0.225, wd = 5 / *closed.laws[2].tr5_s;
  EXPECT_NEAR(from_kdl.kp(1), a22 * wd * wd, 1e-12 * a22 * wd * wd);
  EXPECT_NEAR(from_kdl.kd(1), 2 * a22 * wd, 1e-9 * a22 * wd);
}

TEST(UrdfRobot, TheTwoLinkClosedFormsFeaturesAreRefusedByField) {
  const auto resolve = robots_from_directory(kRobots);
  Scenario s = load_scenario_file(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "paper-table4.json", resolve);
  s.robot = resolve("scara-s600-urdf");
  Scenario cartesian = load_scenario_file(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "cartesian-pick.json", resolve);
  cartesian.robot = s.robot;
  EXPECT_TRUE(has_issue_like(issues_of([&] { validate_scenario(cartesian); }), "move.space", "cartesian", "URDF"));
}

}  // namespace
}  // namespace flextune::api::test
