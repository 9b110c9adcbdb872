// A comparison of scenarios (POST /api/v1/comparisons) as JSON rows of the
// Table 4 columns, as CSV, as Markdown, and as a bundle of scenarios,
// results and table: written here, not in the server's handler (issue 14
// point 4).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flextune/scenario.hpp"
#include "flextune/simulation.hpp"

namespace flextune::api {

struct ComparedScenario {
  Scenario scenario;
  SimulationResult result;
};

/// One row per law of every scenario: {scenario, label, law, status, max_abs_ex_mm, max_abs_ey_mm,
/// kp, kd, time_to_precision_s, time_to_goal_precision_s, final_tip_error_m, peak_deflection_mrad,
/// settling_time_5pct_s}, numbers finite or null.
nlohmann::json comparison_rows_json(const std::vector<ComparedScenario>& compared);

/// The rows as CSV (CRLF lines, empty cells for null, 17 significant digits).
std::string comparison_rows_csv(const nlohmann::json& rows);

/// One Markdown table per scenario, each under a "### name" heading.
std::string comparison_markdown(const std::vector<ComparedScenario>& compared);

/// {kind: "flextune-comparison-bundle", version: 1, scenarios, results, table, markdown}.
nlohmann::json comparison_bundle_json(const std::vector<ComparedScenario>& compared, bool with_series);

}  // namespace flextune::api
