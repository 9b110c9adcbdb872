// Shared fixtures of the API tests: the paper's robot and a minimal valid
// scenario as JSON, and helpers that catch a ValidationError and look for one
// issue by its field, value and limit texts.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "flextune/api/robot_json.hpp"
#include "flextune/api/scenario_json.hpp"
#include "flextune/errors.hpp"

namespace flextune::api::test {

using nlohmann::json;

/// presets/robots/scara-s600.json as the brief fixes it (paper Table 2).
inline json paper_robot_json() {
  return json::parse(R"({
    "id": "scara-s600",
    "name": "Adept Cobra S600, axes 1 and 2",
    "source": "paper Table 2",
    "joints": [
      {"length_m": 0.324489, "mass_kg": 12, "com_distance_m": 0.12, "inertia_kg_m2": 0.082,
       "dry_friction_N_m": 2.73, "viscous_friction_N_m_s_per_rad": 23.12,
       "stiffness_N_m_per_rad": 124743, "damping_N_m_s_per_rad": 57.484,
       "max_velocity_rad_per_s": 6.736970912698112, "max_acceleration_rad_per_s2": 6.736970912698112},
      {"length_m": 0.275019, "mass_kg": 6.21, "com_distance_m": 0.225, "inertia_kg_m2": 0.212,
       "dry_friction_N_m": 3.61, "viscous_friction_N_m_s_per_rad": 8.915,
       "stiffness_N_m_per_rad": 12062, "damping_N_m_s_per_rad": 12.983,
       "max_velocity_rad_per_s": 12.566370614359172, "max_acceleration_rad_per_s2": 12.566370614359172}
    ],
    "measured_modes": [
      {"q2_deg": 0, "frequencies_Hz": [20.33, 81.96], "damping_ratios": [0.0951, 0.0218]},
      {"q2_deg": 45, "frequencies_Hz": [24, 80]},
      {"q2_deg": 90, "frequencies_Hz": [31.98, 75.01]}
    ]
  })");
}

/// Knows one robot, "scara-s600".
inline RobotResolver paper_resolver() {
  return [](const std::string& id) -> RobotParameters {
    if (id != "scara-s600") throw ValidationError("robot", id, "unknown robot; known: scara-s600");
    return robot_from_json(paper_robot_json());
  };
}

/// The smallest valid scenario: the paper's move, one MBC law.
inline json minimal_scenario() {
  return json::parse(R"({
    "robot": "scara-s600",
    "move": {"start": [1.5707963267948966, -1.5707963267948966], "goal": [2.356194490192345, -1.0]},
    "laws": [{"law": "mbc", "tr5_s": 0.0143}]
  })");
}

/// The issues `action` throws; a failure is recorded when it throws none.
inline std::vector<ValidationIssue> issues_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const ValidationError& e) {
    EXPECT_FALSE(e.issues().empty()) << "a ValidationError without issues";
    return e.issues();
  }
  ADD_FAILURE() << "expected a ValidationError";
  return {};
}

inline std::vector<ValidationIssue> scenario_issues(const json& document) {
  return issues_of([&] { (void)scenario_from_json(document, paper_resolver()); });
}

inline std::string describe(const std::vector<ValidationIssue>& issues) {
  std::string text;
  for (const auto& i : issues) text += "\n  " + i.message();
  return text.empty() ? "\n  (none)" : text;
}

/// True when exactly this issue is among `issues`.
inline testing::AssertionResult has_issue(const std::vector<ValidationIssue>& issues, const std::string& field,
                                          const std::string& value, const std::string& limit) {
  for (const auto& i : issues) {
    if (i.field == field && i.value == value && i.limit == limit) return testing::AssertionSuccess();
  }
  return testing::AssertionFailure() << "no issue {" << field << " = " << value << ": " << limit << "} among"
                                     << describe(issues);
}

/// True when `issues` holds exactly this one issue.
inline testing::AssertionResult only_issue(const std::vector<ValidationIssue>& issues, const std::string& field,
                                           const std::string& value, const std::string& limit) {
  if (issues.size() != 1) {
    return testing::AssertionFailure() << "expected one issue {" << field << " = " << value << ": " << limit
                                       << "}, got" << describe(issues);
  }
  return has_issue(issues, field, value, limit);
}

}  // namespace flextune::api::test
