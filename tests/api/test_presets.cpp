// Documents kept in the repository: every preset scenario and robot parses,
// validates, and matches its schema; so does every complete JSON example of
// docs/scenario-format.md (blocks fenced as ```json; fragments use jsonc).
#include <filesystem>
#include <iostream>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "flextune/api/document.hpp"
#include "flextune/api/result_json.hpp"
#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_file.hpp"
#include "schema_validator.hpp"
#include "test_support.hpp"

namespace flextune::api::test {
namespace {

const std::filesystem::path kPresets = FLEXTUNE_PRESET_DIR;

std::vector<std::filesystem::path> json_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".json") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string errors_text(const std::vector<std::string>& errors) {
  std::string text;
  for (const auto& e : errors) text += "\n  " + e;
  return text;
}

TEST(Presets, EveryScenarioParsesAndMatchesTheSchema) {
  const SchemaValidator schemas(FLEXTUNE_SCHEMA_DIR);
  const auto resolve = robots_from_directory(kPresets / "robots");
  const auto files = json_files(kPresets);
  ASSERT_FALSE(files.empty());
  for (const auto& file : files) {
    try {
      (void)load_scenario_file(file, resolve);
    } catch (const ValidationError& e) {
      ADD_FAILURE() << file.filename() << ": " << e.what();
    }
    const auto errors = schemas.validate(read_json_file(file), "scenario.schema.json");
    EXPECT_TRUE(errors.empty()) << file.filename() << errors_text(errors);
  }
}

TEST(Presets, EveryRobotParsesAndMatchesTheSchema) {
  const SchemaValidator schemas(FLEXTUNE_SCHEMA_DIR);
  const auto files = json_files(kPresets / "robots");
  ASSERT_FALSE(files.empty());
  const UrdfFileReader read_urdf = [](const std::string& urdf) {  // as robots_from_directory: below robots/
    std::ifstream in(kPresets / "robots" / urdf);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  for (const auto& file : files) {
    const json robot = read_json_file(file);
    try {
      EXPECT_EQ(robot_from_json(robot, "robot", read_urdf).id, file.stem().string());
    } catch (const ValidationError& e) {
      ADD_FAILURE() << file.filename() << ": " << e.what();
    }
    const auto errors = schemas.validate(robot, "robot.schema.json");
    EXPECT_TRUE(errors.empty()) << file.filename() << errors_text(errors);
  }
}

TEST(Presets, ThePaperRobotFileIsTheFixtureOfTheseTests) {
  json file = read_json_file(kPresets / "robots" / "scara-s600.json");
  json fixture = paper_robot_json();
  file.erase("source");
  fixture.erase("source");
  EXPECT_EQ(file, fixture);
}

TEST(Presets, TheThreeJointRobotIsThePapersTwoJointsAndAnOuterLink) {
  // What its file's source says, and what tests/core/planar_arms.hpp's three_joint_robot() builds.
  const json three = read_json_file(kPresets / "robots" / "planar-3r.json");
  const json paper = read_json_file(kPresets / "robots" / "scara-s600.json");
  ASSERT_EQ(three["joints"].size(), 3u);
  EXPECT_EQ(three["joints"][0], paper["joints"][0]);
  EXPECT_EQ(three["joints"][1], paper["joints"][1]);
  json outer = paper["joints"][1];
  outer["length_m"] = 0.12;
  outer["com_distance_m"] = 0.05;
  outer["mass_kg"] = 1.5;
  outer["inertia_kg_m2"] = 0.004;
  outer["stiffness_N_m_per_rad"] = 2500;
  outer["damping_N_m_s_per_rad"] = 2;
  EXPECT_EQ(three["joints"][2], outer);
  EXPECT_FALSE(three.contains("measured_modes"));
}

/// The index of the law labelled `label` in `scenario` (fails when absent).
std::size_t law_index(const Scenario& scenario, const std::string& label) {
  for (std::size_t i = 0; i < scenario.laws.size(); ++i) {
    if (scenario.laws[i].label == label) return i;
  }
  ADD_FAILURE() << "no law " << label;
  return 0;
}

TEST(Presets, TheUnstableLawsOfThePresetsAreClassifiedUnstable) {
  // DESIGN.md 6.2: sampled with Jm = 0, the rigid law at MBC's gains and
  // feedforward + PD at the paper's feed the motor speed back above xi + Fv.
  // CVODE is what stops them (CV_TOO_MUCH_WORK), with the motion running away;
  // it is selected explicitly (the default for these presets is the fixed
  // step, whose divergence tests/core/test_fixed_step*.cpp check).
  const SchemaValidator schemas(FLEXTUNE_SCHEMA_DIR);
  const auto resolve = robots_from_directory(kPresets / "robots");
  const std::vector<std::pair<std::string, std::string>> runs{{"rigid-at-mbc-gains", "Rigid tr5 0.0143 s"},
                                                              {"paper-table4-sampled", "Feedforward"}};
  for (const auto& [preset, label] : runs) {
    Scenario scenario = load_scenario_file(kPresets / (preset + ".json"), resolve);
    scenario.integrator.method = IntegrationMethod::cvode;
    const LawResult r = simulate_law(scenario, law_index(scenario, label));
    std::cout << preset << ", " << label << ": " << r.divergence_summary << " [" << r.diverged_reason << "]\n";
    ASSERT_EQ(r.status, RunStatus::diverged) << preset;
    EXPECT_EQ(r.divergence_kind, DivergenceKind::unstable) << preset << ": " << r.divergence_summary;
    EXPECT_NE(r.diverged_reason.find("CVODE"), std::string::npos) << r.diverged_reason;
    // The series reaches the divergence: its last sample is at end_time_s.
    ASSERT_FALSE(r.series.empty());
    EXPECT_DOUBLE_EQ(r.series.back().t_s, r.end_time_s);
    const json j = law_result_to_json(r, true);
    EXPECT_EQ(j["divergence"]["kind"], "unstable");
    EXPECT_EQ(j["divergence"]["summary"], r.divergence_summary);
    EXPECT_EQ(j["series"]["t_s"].back(), r.end_time_s);
    SimulationResult whole;
    whole.scenario_name = preset;
    whole.robot_id = scenario.robot.id;
    whole.link_lengths_m = RobotModel(scenario.robot).lengths_m();
    whole.laws.push_back(r);
    const auto errors = schemas.validate(simulation_result_to_json(whole, true), "result.schema.json");
    EXPECT_TRUE(errors.empty()) << errors_text(errors);
  }
}

TEST(Docs, EveryCompleteExampleOfTheScenarioFormatIsValid) {
  std::ifstream in(std::filesystem::path(FLEXTUNE_DOCS_DIR) / "scenario-format.md");
  ASSERT_TRUE(in) << "docs/scenario-format.md";
  const SchemaValidator schemas(FLEXTUNE_SCHEMA_DIR);
  const auto resolve = robots_from_directory(kPresets / "robots");
  std::string line, block;
  bool inside = false;
  int scenarios = 0, robots = 0;
  while (std::getline(in, line)) {
    if (!inside && line == "```json") {
      inside = true;
      block.clear();
    } else if (inside && line == "```") {
      inside = false;
      json doc;
      ASSERT_NO_THROW(doc = parse_json_document(block)) << block;
      if (doc.contains("laws")) {
        ++scenarios;
        EXPECT_NO_THROW((void)scenario_from_json(doc, resolve)) << block;
        EXPECT_TRUE(schemas.validate(doc, "scenario.schema.json").empty()) << block;
      } else {
        ++robots;
        EXPECT_NO_THROW((void)robot_from_json(doc)) << block;
        EXPECT_TRUE(schemas.validate(doc, "robot.schema.json").empty()) << block;
      }
    } else if (inside) {
      block += line + "\n";
    }
  }
  EXPECT_GE(scenarios, 1);
  EXPECT_GE(robots, 1);
}

}  // namespace
}  // namespace flextune::api::test
