// Numerical faults through the api, as a request or a preset brings them:
// zero, negative, overflowing (1e400) and non-JSON (NaN) parameters are
// refused with an issue naming the field; stiff extremes (joint stiffness
// 1e9 N m/rad, motor inertia 1e-9 kg m^2) and diverging scenarios end, for
// every law and both timings, as ok or diverged within the wall-clock
// budget, never a hang, and never a non-finite number in the result.
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "flextune/api/document.hpp"
#include "flextune/api/result_json.hpp"
#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_json.hpp"
#include "flextune/errors.hpp"
#include "flextune/simulation.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using nlohmann::json;

/// The wall-clock budget of each extreme run (s), and how far past it a run
/// may end: the budget is read every 64 samples and between CVODE calls.
constexpr double kBudget_s = 2.0;
constexpr double kBudgetSlack_s = 1.0;

const api::RobotResolver& robots() {
  static const api::RobotResolver resolver =
      api::robots_from_directory(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "robots");
  return resolver;
}

/// The sampled paper comparison with the robot inline (so its joints can be
/// changed), shortened to `duration_s`.
json base_scenario(double duration_s = 1.0) {
  json s = json::parse(preset_text("paper-table4-sampled"));
  json robot = json::parse([] {
    std::ifstream in(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "robots" / "scara-s600.json");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }());
  robot.erase("source");
  s["robot"] = robot;
  s["duration_s"] = duration_s;
  s.erase("description");
  return s;
}

/// The issues of the ValidationError that parsing `text` throws (none: fails).
std::vector<ValidationIssue> refusal(const std::string& text) {
  try {
    (void)api::scenario_from_json(api::parse_json_document(text), robots());
  } catch (const ValidationError& e) {
    return e.issues();
  }
  ADD_FAILURE() << "accepted: " << text.substr(0, 300);
  return {};
}

bool names_field(const std::vector<ValidationIssue>& issues, const std::string& field) {
  for (const auto& issue : issues) {
    if (issue.field == field && !issue.limit.empty()) return true;
  }
  return false;
}

std::string describe(const std::vector<ValidationIssue>& issues) {
  std::string text;
  for (const auto& issue : issues) text += issue.message() + "\n";
  return text;
}

struct BadValue {
  std::string pointer;  ///< JSON pointer of the value to replace
  std::string value;    ///< JSON text put there (may overflow a double)
  std::string field;    ///< the field the refusal must name
};

std::vector<BadValue> bad_values() {
  const std::string k0 = "robot.joints[0].stiffness_N_m_per_rad";
  return {
      {"/robot/joints/0/stiffness_N_m_per_rad", "0", k0},
      {"/robot/joints/0/stiffness_N_m_per_rad", "-1", k0},
      {"/robot/joints/0/stiffness_N_m_per_rad", "2e9", k0},
      {"/robot/joints/0/stiffness_N_m_per_rad", "1e400", k0},
      {"/robot/joints/0/stiffness_N_m_per_rad", "-1e400", k0},
      {"/robot/joints/1/mass_kg", "0", "robot.joints[1].mass_kg"},
      {"/robot/joints/1/inertia_kg_m2", "-1e-9", "robot.joints[1].inertia_kg_m2"},
      {"/robot/joints/1/length_m", "0", "robot.joints[1].length_m"},
      {"/robot/joints/1/damping_N_m_s_per_rad", "1e400", "robot.joints[1].damping_N_m_s_per_rad"},
      {"/plant/motor_inertia_kg_m2/0", "-1e-9", "plant.motor_inertia_kg_m2[0]"},
      {"/plant/motor_inertia_kg_m2/1", "1e400", "plant.motor_inertia_kg_m2[1]"},
      {"/duration_s", "0", "duration_s"},
      {"/duration_s", "-2", "duration_s"},
      {"/duration_s", "1e400", "duration_s"},
      {"/timing/rate_Hz", "0", "timing.rate_Hz"},
      {"/timing/rate_Hz", "1e400", "timing.rate_Hz"},
      {"/output_period_s", "0", "output_period_s"},
      {"/laws/0/tr5_s", "0", "laws[0].tr5_s"},
      {"/laws/0/tr5_s", "-0.05", "laws[0].tr5_s"},
      {"/laws/0/gains/kp/0", "0", "laws[0].gains.kp[0]"},
      {"/laws/0/gains/kd/1", "-1", "laws[0].gains.kd[1]"},
      {"/laws/0/gains/kp/1", "1e400", "laws[0].gains.kp[1]"},
      {"/integrator/relative_tolerance", "0", "integrator.relative_tolerance"},
      {"/precision_band_m", "-1e-6", "precision_band_m"},
  };
}

/// `document` with the value at `pointer` replaced by the raw JSON text
/// `value`, which may be a number no double holds.
std::string with_raw_value(json document, const std::string& pointer, const std::string& value) {
  constexpr const char* kMarker = "\"@@value@@\"";
  document[json::json_pointer(pointer)] = "@@value@@";
  std::string text = document.dump();
  text.replace(text.find(kMarker), std::string(kMarker).size(), value);
  return text;
}

TEST(NumericalFaults, BadParametersAreRefusedNamingTheField) {
  json base = base_scenario();
  // gains.kp/kd exist only on laws with explicit gains.
  base["laws"][0]["gains"] = {{"kp", {122500, 122500}}, {"kd", {700, 700}}};
  if (!base.contains("integrator")) base["integrator"] = json::object();
  if (!base.contains("plant")) base["plant"] = json::object();
  base["plant"]["motor_inertia_kg_m2"] = {0, 0};
  base["output_period_s"] = 1e-3;
  base["precision_band_m"] = 1e-6;
  base["integrator"]["relative_tolerance"] = 1e-8;
  ASSERT_NO_THROW(api::scenario_from_json(base, robots()));
  for (const auto& bad : bad_values()) {
    const auto issues = refusal(with_raw_value(base, bad.pointer, bad.value));
    EXPECT_TRUE(names_field(issues, bad.field)) << bad.pointer << " = " << bad.value << ":\n" << describe(issues);
  }
}

TEST(NumericalFaults, NanAndInfinityAreNotJson) {
  const std::string text = base_scenario().dump();
  for (const char* token : {"NaN", "Infinity", "-Infinity", "nan", "inf"}) {
    std::string bad = text;
    const std::string key = "\"duration_s\":1.0";
    ASSERT_NE(bad.find(key), std::string::npos);
    bad.replace(bad.find(key), key.size(), std::string("\"duration_s\":") + token);
    EXPECT_TRUE(names_field(refusal(bad), "(document)")) << token;
  }
}

/// Every number of the result JSON is finite; non-finite values would have
/// to be written as null on purpose, and null only where the schema allows.
void expect_finite_numbers(const json& node, const std::string& path) {
  if (node.is_number_float()) {
    EXPECT_TRUE(std::isfinite(node.get<double>())) << path;
  } else if (node.is_structured()) {
    for (const auto& [key, value] : node.items()) expect_finite_numbers(value, path + "/" + key);
  }
}

struct Extreme {
  const char* name;
  double stiffness_N_m_per_rad;  ///< both joints; 0: the robot's
  double motor_inertia_kg_m2;    ///< both motors; 0: none (the reduced order)
};

void run_extreme(const Extreme& extreme, const char* timing) {
  json s = base_scenario(1.0);
  if (extreme.stiffness_N_m_per_rad > 0) {
    for (auto& joint : s["robot"]["joints"]) joint["stiffness_N_m_per_rad"] = extreme.stiffness_N_m_per_rad;
  }
  s["plant"]["motor_inertia_kg_m2"] = {extreme.motor_inertia_kg_m2, extreme.motor_inertia_kg_m2};
  s["timing"]["mode"] = timing;
  s["wall_clock_budget_s"] = kBudget_s;
  const Scenario scenario = api::scenario_from_json(s, robots());
  SimulationOptions options;
  options.record_series = true;
  for (std::size_t law = 0; law < scenario.laws.size(); ++law) {
    const auto start = std::chrono::steady_clock::now();
    const LawResult r = simulate_law(scenario, law, options);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "[extreme] " << extreme.name << ", " << timing << ", " << r.label << ": " << run_status_name(r.status)
              << " at t = " << r.end_time_s << " s after " << wall_s << " s wall"
              << (r.diverged_reason.empty() ? "" : " (" + r.diverged_reason + ")") << " ["
              << divergence_kind_name(r.divergence_kind) << ": " << r.divergence_summary << "]" << std::endl;
    EXPECT_LT(wall_s, kBudget_s + kBudgetSlack_s) << extreme.name << " " << timing << " " << r.label;
    if (r.status == RunStatus::diverged) {
      EXPECT_FALSE(r.diverged_reason.empty());
      EXPECT_NE(r.divergence_kind, DivergenceKind::none);
      EXPECT_FALSE(r.divergence_summary.empty());
      // The budget is a budget, whatever the state: never called unstable.
      if (r.diverged_reason.find("wall-clock budget") != std::string::npos) {
        EXPECT_EQ(r.divergence_kind, DivergenceKind::budget) << r.divergence_summary;
      }
    } else {
      EXPECT_EQ(r.divergence_kind, DivergenceKind::none);
    }
    expect_finite_numbers(api::law_result_to_json(r, true), r.label);
  }
}

class StiffExtremes : public ::testing::TestWithParam<Extreme> {};

TEST_P(StiffExtremes, EndWithinTheBudgetSampled) { run_extreme(GetParam(), "sampled"); }
TEST_P(StiffExtremes, EndWithinTheBudgetContinuous) { run_extreme(GetParam(), "continuous"); }

// Names are test names: letters, digits and underscores only.
INSTANTIATE_TEST_SUITE_P(NumericalFaults, StiffExtremes,
                         ::testing::Values(Extreme{"stiffness_1e9", 1e9, 0}, Extreme{"motor_inertia_1em9", 0, 1e-9},
                                           Extreme{"stiffness_1e9_motor_inertia_1em9", 1e9, 1e-9}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(NumericalFaults, AnUnstableLoopEndsAsDivergedWithinTheBudget) {
  // Sampled at 50 Hz, far too slow for feedforward + PD's gains: its tip
  // error grows past the divergence bound (the other laws may hold).
  json s = base_scenario(5.0);
  s["timing"] = {{"mode", "sampled"}, {"rate_Hz", 50}};
  s["wall_clock_budget_s"] = kBudget_s;
  const Scenario scenario = api::scenario_from_json(s, robots());
  for (std::size_t law = 0; law < scenario.laws.size(); ++law) {
    const auto start = std::chrono::steady_clock::now();
    const LawResult r = simulate_law(scenario, law, {});
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "[diverging] " << r.label << ": " << run_status_name(r.status) << " at t = " << r.end_time_s
              << " s after " << wall_s << " s wall (" << r.diverged_reason << ")" << std::endl;
    if (scenario.laws[law].kind == LawKind::feedforward_pd) {
      EXPECT_EQ(r.status, RunStatus::diverged) << r.label;
    }
    EXPECT_EQ(r.status == RunStatus::diverged, !r.diverged_reason.empty()) << r.label;
    EXPECT_LT(wall_s, kBudget_s + kBudgetSlack_s);
    expect_finite_numbers(api::law_result_to_json(r, true), r.label);
  }
}

}  // namespace
}  // namespace flextune::server::test
