// Robots resolved from a directory of <id>.json files: known ids, the list of
// known ids in the message, no path traversal, and the file's own issues.
#include <filesystem>
#include <fstream>
#include <string>

#include "flextune/api/robot_directory.hpp"
#include "test_support.hpp"

namespace flextune::api::test {
namespace {

class RobotDirectory : public testing::Test {
 protected:
  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(testing::TempDir()) / (std::string("robots-") + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    write("scara-s600.json", paper_robot_json().dump(2));
    json other = paper_robot_json();
    other["id"] = "scara-s800";
    other["joints"][0]["length_m"] = 0.425;
    write("scara-s800.json", other.dump());
    write("README.md", "not a robot");
    write("Not-An-Id.json", "{}");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }

  std::filesystem::path dir_;
};

TEST_F(RobotDirectory, ResolvesAKnownId) {
  const auto resolve = robots_from_directory(dir_);
  EXPECT_EQ(resolve("scara-s800").joints[0].length_m, 0.425);
  EXPECT_EQ(resolve("scara-s600").joints[0].length_m, 0.324489);
}

TEST_F(RobotDirectory, ListsTheIdsItHolds) {
  EXPECT_EQ(robot_ids_in_directory(dir_), (std::vector<std::string>{"scara-s600", "scara-s800"}));
  EXPECT_TRUE(robot_ids_in_directory(dir_ / "missing").empty());
}

TEST_F(RobotDirectory, AnUnknownIdListsTheKnownOnes) {
  const auto resolve = robots_from_directory(dir_);
  EXPECT_TRUE(only_issue(issues_of([&] { (void)resolve("scara-s700"); }), "robot", "scara-s700",
                         "unknown robot; known: scara-s600, scara-s800"));
}

TEST_F(RobotDirectory, AMissingDirectoryKnowsNoRobot) {
  const auto resolve = robots_from_directory(dir_ / "missing");
  EXPECT_TRUE(only_issue(issues_of([&] { (void)resolve("scara-s600"); }), "robot", "scara-s600",
                         "unknown robot; known: (none)"));
}

TEST_F(RobotDirectory, IdsThatCouldLeaveTheDirectoryAreRejected) {
  std::ofstream(dir_.parent_path() / "outside.json") << paper_robot_json().dump();
  const auto resolve = robots_from_directory(dir_);
  for (const std::string& id : std::vector<std::string>{"../outside", "/etc/passwd", "Scara-S600", "scara_s600", "", "a/b", "scara-s600.json",
                               std::string(65, 'a')}) {
    const auto issues = issues_of([&] { (void)resolve(id); });
    ASSERT_EQ(issues.size(), 1u) << id;
    EXPECT_EQ(issues[0].field, "robot");
    EXPECT_EQ(issues[0].limit, "must match [a-z0-9-]{1,64}") << id;
  }
}

TEST_F(RobotDirectory, ScenarioNamesTheRobotThroughTheDirectory) {
  json j = minimal_scenario();
  j["robot"] = "scara-s800";
  EXPECT_EQ(scenario_from_json(j, robots_from_directory(dir_)).robot.joints[0].length_m, 0.425);
  j["robot"] = "../outside";
  const auto issues = issues_of([&] { (void)scenario_from_json(j, robots_from_directory(dir_)); });
  EXPECT_TRUE(only_issue(issues, "robot", "../outside", "must match [a-z0-9-]{1,64}"));
}

TEST_F(RobotDirectory, TheFileMustCarryTheIdOfItsName) {
  json renamed = paper_robot_json();
  renamed["id"] = "scara-s900";
  write("scara-s901.json", renamed.dump());
  const auto resolve = robots_from_directory(dir_);
  const auto issues = issues_of([&] { (void)resolve("scara-s901"); });
  ASSERT_EQ(issues.size(), 1u) << describe(issues);
  EXPECT_EQ(issues[0].field, "robot.id");
  EXPECT_EQ(issues[0].value, "\"scara-s900\"");
  EXPECT_EQ(issues[0].limit.rfind("must equal the file name's id \"scara-s901\"", 0), 0u) << issues[0].limit;
}

TEST_F(RobotDirectory, IssuesInTheFileAreReportedUnderRobot) {
  json broken = paper_robot_json();
  broken["joints"][1]["stiffness_N_m_per_rad"] = -1;
  write("broken.json", broken.dump());
  write("syntax.json", "{\"id\": ");
  write("overflow.json", R"({"id": "overflow", "joints": [{"mass_kg": 1e999}]})");
  const auto resolve = robots_from_directory(dir_);
  EXPECT_TRUE(has_issue(issues_of([&] { (void)resolve("broken"); }), "robot.joints[1].stiffness_N_m_per_rad", "-1",
                        "must be in (0, 1000000000]"));
  const auto syntax = issues_of([&] { (void)resolve("syntax"); });
  ASSERT_EQ(syntax.size(), 1u);
  EXPECT_EQ(syntax[0].field, "robot");
  EXPECT_EQ(syntax[0].limit, "must be valid JSON");
  EXPECT_TRUE(only_issue(issues_of([&] { (void)resolve("overflow"); }), "robot.joints[0].mass_kg", "1e999",
                         "must be a finite number"));
}

}  // namespace
}  // namespace flextune::api::test
