#include "flextune/api/comparison_json.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "flextune/api/comparison_table.hpp"
#include "flextune/api/enum_names.hpp"
#include "flextune/api/json_writer.hpp"
#include "flextune/api/result_json.hpp"
#include "flextune/api/scenario_json.hpp"
#include "flextune/convergence.hpp"

namespace flextune::api {
namespace {

constexpr double kMetresToMillimetres = 1e3;
constexpr double kRadiansToMilliradians = 1e3;

/// One entry per joint, times `scale`.
nlohmann::json scaled_joints(const JointVector& v, double scale = 1.0) { return joint_json(v * scale); }

std::string csv_number(const nlohmann::json& value) {
  if (!value.is_number()) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value.get<double>());
  return text;
}

std::string csv_text(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

/// A checked law's verdicts for its row: the metrics (by the result's keys)
/// below resolution and not converged; null when the law was not checked.
nlohmann::json row_convergence(const LawResult& law) {
  if (!law.convergence) return nullptr;
  nlohmann::json below = nlohmann::json::array();
  nlohmann::json moved = nlohmann::json::array();
  for (const auto& m : law.convergence->metrics) {
    if (m.verdict == Convergence::below_resolution) below.push_back(m.name);
    if (m.verdict == Convergence::not_converged) moved.push_back(m.name);
  }
  return {{"converged", law.convergence->converged()}, {"below_resolution", std::move(below)},
          {"not_converged", std::move(moved)}};
}

/// "a;b;c" (one CSV cell).
std::string joined(const nlohmann::json& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ";") + n.get<std::string>();
  return text;
}

/// One CSV column of a comparison row: its header and the cell it prints from the row's JSON.
struct CsvColumn {
  std::string header;
  std::function<std::string(const nlohmann::json& row)> cell;
};

/// The columns in order, the per-joint ones (kp<j>, kd<j>, peak_deflection<j>_mrad)
/// once per joint; a row of fewer joints leaves the others' cells empty.
std::vector<CsvColumn> comparison_csv_columns(std::size_t joints) {
  std::vector<CsvColumn> columns;
  const auto text = [&](const std::string& key) {
    columns.push_back({key, [key](const nlohmann::json& r) { return csv_text(r[key].get<std::string>()); }});
  };
  const auto number = [&](const std::string& key) {
    columns.push_back({key, [key](const nlohmann::json& r) { return csv_number(r[key]); }});
  };
  const auto per_joint = [&](const std::string& key, const std::string& stem, const std::string& unit) {
    for (std::size_t j = 0; j < joints; ++j) {
      columns.push_back({stem + std::to_string(j + 1) + unit, [key, j](const nlohmann::json& r) {
                           const nlohmann::json& values = r[key];
                           return j < values.size() ? csv_number(values[j]) : std::string();
                         }});
    }
  };
  text("scenario");
  text("label");
  text("law");
  text("status");
  number("max_abs_ex_mm");
  number("max_abs_ey_mm");
  per_joint("kp", "kp", "");
  per_joint("kd", "kd", "");
  number("time_to_precision_s");
  number("time_to_goal_precision_s");
  number("final_tip_error_m");
  per_joint("peak_deflection_mrad", "peak_deflection", "_mrad");
  number("settling_time_5pct_s");
  return columns;
}

}  // namespace

nlohmann::json comparison_rows_json(const std::vector<ComparedScenario>& compared) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& c : compared) {
    for (const auto& law : c.result.laws) {
      const auto& m = law.metrics;
      rows.push_back({
          {"scenario", c.result.scenario_name},
          {"label", law.label},
          {"law", std::string(enum_to_name(kLawKindNames, law.settings.kind))},
          {"status", run_status_name(law.status)},
          {"max_abs_ex_mm", number_or_null(m.max_abs_ex_m * kMetresToMillimetres)},
          {"max_abs_ey_mm", number_or_null(m.max_abs_ey_m * kMetresToMillimetres)},
          {"kp", scaled_joints(law.gains.kp)},
          {"kd", scaled_joints(law.gains.kd)},
          {"time_to_precision_s", number_or_null(m.time_to_precision_s)},
          {"time_to_goal_precision_s", number_or_null(m.time_to_goal_precision_s)},
          {"final_tip_error_m", number_or_null(m.final_tip_error_m)},
          {"peak_deflection_mrad", scaled_joints(m.peak_deflection_rad, kRadiansToMilliradians)},
          {"settling_time_5pct_s", number_or_null(m.settling_time_5pct_s)},
      });
      if (law.convergence) rows.back()["convergence"] = row_convergence(law);
    }
  }
  return rows;
}

std::string comparison_rows_csv(const nlohmann::json& rows) {
  // A checked comparison ends each row with its verdicts (three more columns).
  bool checked = false;
  std::size_t joints = 0;
  for (const auto& r : rows) {
    checked = checked || r.contains("convergence");
    joints = std::max(joints, r["kp"].size());
  }
  const std::vector<CsvColumn> columns = comparison_csv_columns(rows.empty() ? std::size_t{kJoints} : joints);
  std::string csv;
  for (const auto& column : columns) csv += (csv.empty() ? "" : ",") + column.header;
  csv += checked ? ",convergence,not_converged,below_resolution\r\n" : "\r\n";
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < columns.size(); ++c) csv += (c ? "," : "") + columns[c].cell(r);
    if (checked) {
      const auto c = r.find("convergence");
      if (c == r.end() || c->is_null()) {
        csv += ",,,";
      } else {
        csv += std::string(",") + ((*c)["converged"].get<bool>() ? "converged" : "not converged") + "," +
               csv_text(joined((*c)["not_converged"])) + "," + csv_text(joined((*c)["below_resolution"]));
      }
    }
    csv += "\r\n";
  }
  return csv;
}

std::string comparison_markdown(const std::vector<ComparedScenario>& compared) {
  std::string markdown;
  for (const auto& c : compared) {
    if (!markdown.empty()) markdown += "\n";
    markdown += "### " + c.result.scenario_name + "\n\n" +
                comparison_table_markdown(c.result, c.scenario.precision_band_m);
  }
  return markdown;
}

nlohmann::json comparison_bundle_json(const std::vector<ComparedScenario>& compared, bool with_series) {
  nlohmann::json scenarios = nlohmann::json::array();
  nlohmann::json results = nlohmann::json::array();
  for (const auto& c : compared) {
    scenarios.push_back(scenario_to_json(c.scenario));
    results.push_back(simulation_result_to_json(c.result, with_series));
  }
  return {{"kind", "flextune-comparison-bundle"},
          {"version", 1},
          {"scenarios", std::move(scenarios)},
          {"results", std::move(results)},
          {"table", comparison_rows_json(compared)},
          {"markdown", comparison_markdown(compared)}};
}

}  // namespace flextune::api
