// POST /api/v1/comparisons[?format=json|csv|markdown|bundle][&points=N]
// Body: {"scenarios": ["preset-name" | {scenario}, ...]}. Every law of every
// scenario becomes one row of the Table 4 columns.
#include <cmath>
#include <cstdio>

#include "flextune/api/comparison_table.hpp"
#include "flextune/api/enum_names.hpp"
#include "flextune/api/result_json.hpp"
#include "flextune/api/scenario_json.hpp"
#include "flextune/errors.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_checks.hpp"
#include "flextune/server/request_work.hpp"
#include "flextune/server/series_decimation.hpp"
#include "flextune/simulation.hpp"
#include "scenario_input.hpp"

namespace flextune::server {
namespace {

/// Scenarios in one comparison; each may run up to 16 laws.
constexpr std::size_t kMaxComparedScenarios = 8;
constexpr double kMetresToMillimetres = 1e3;
constexpr double kRadiansToMilliradians = 1e3;

nlohmann::json number_or_null(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }
nlohmann::json number_or_null(const std::optional<double>& value) {
  return value ? number_or_null(*value) : nlohmann::json(nullptr);
}
nlohmann::json pair_or_null(const Vec2& v, double scale = 1.0) {
  return {number_or_null(v(0) * scale), number_or_null(v(1) * scale)};
}

struct ComparedScenario {
  Scenario scenario;
  SimulationResult result;
};

std::vector<Scenario> scenarios_of(const nlohmann::json& body, Context& context) {
  if (!body.is_object() || !body.contains("scenarios") || !body["scenarios"].is_array()) {
    throw ValidationError("scenarios", body.is_object() && body.contains("scenarios") ? body["scenarios"].dump() : "(absent)",
                          "must be an array of preset names or scenario objects");
  }
  for (const auto& [key, value] : body.items()) {
    if (key != "scenarios") throw ValidationError(key, value.dump(), "unknown key; known: scenarios");
  }
  const auto& items = body["scenarios"];
  if (items.empty() || items.size() > kMaxComparedScenarios) {
    throw ValidationError("scenarios", std::to_string(items.size()) + " items",
                          "must hold 1 to " + std::to_string(kMaxComparedScenarios) + " scenarios");
  }
  std::vector<Scenario> scenarios;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string field = "scenarios[" + std::to_string(i) + "]";
    if (items[i].is_string()) {
      scenarios.push_back(scenario_from_preset(items[i].get<std::string>(), context, field));
    } else if (items[i].is_object()) {
      scenarios.push_back(scenario_from_request_json(items[i], context, field + "."));
    } else {
      throw ValidationError(field, items[i].dump(), "must be a preset name or a scenario object");
    }
  }
  return scenarios;
}

nlohmann::json table_rows(const std::vector<ComparedScenario>& compared) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& c : compared) {
    for (const auto& law : c.result.laws) {
      const auto& m = law.metrics;
      rows.push_back({
          {"scenario", c.result.scenario_name},
          {"label", law.label},
          {"law", std::string(api::enum_to_name(api::kLawKindNames, law.settings.kind))},
          {"status", run_status_name(law.status)},
          {"max_abs_ex_mm", number_or_null(m.max_abs_ex_m * kMetresToMillimetres)},
          {"max_abs_ey_mm", number_or_null(m.max_abs_ey_m * kMetresToMillimetres)},
          {"kp", pair_or_null(law.gains.kp)},
          {"kd", pair_or_null(law.gains.kd)},
          {"time_to_precision_s", number_or_null(m.time_to_precision_s)},
          {"time_to_goal_precision_s", number_or_null(m.time_to_goal_precision_s)},
          {"final_tip_error_m", number_or_null(m.final_tip_error_m)},
          {"peak_deflection_mrad", pair_or_null(m.peak_deflection_rad, kRadiansToMilliradians)},
          {"settling_time_5pct_s", number_or_null(m.settling_time_5pct_s)},
      });
    }
  }
  return rows;
}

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

std::string table_csv(const nlohmann::json& rows) {
  std::string csv =
      "scenario,label,law,status,max_abs_ex_mm,max_abs_ey_mm,kp1,kp2,kd1,kd2,time_to_precision_s,"
      "time_to_goal_precision_s,final_tip_error_m,peak_deflection1_mrad,peak_deflection2_mrad,settling_time_5pct_s\r\n";
  for (const auto& r : rows) {
    csv += csv_text(r["scenario"]) + "," + csv_text(r["label"]) + "," + csv_text(r["law"]) + "," +
           csv_text(r["status"]) + "," + csv_number(r["max_abs_ex_mm"]) + "," + csv_number(r["max_abs_ey_mm"]) + "," +
           csv_number(r["kp"][0]) + "," + csv_number(r["kp"][1]) + "," + csv_number(r["kd"][0]) + "," +
           csv_number(r["kd"][1]) + "," + csv_number(r["time_to_precision_s"]) + "," +
           csv_number(r["time_to_goal_precision_s"]) + "," +
           csv_number(r["final_tip_error_m"]) + "," + csv_number(r["peak_deflection_mrad"][0]) + "," +
           csv_number(r["peak_deflection_mrad"][1]) + "," + csv_number(r["settling_time_5pct_s"]) + "\r\n";
  }
  return csv;
}

std::string table_markdown(const std::vector<ComparedScenario>& compared) {
  std::string markdown;
  for (const auto& c : compared) {
    if (!markdown.empty()) markdown += "\n";
    markdown += "### " + c.result.scenario_name + "\n\n" +
                api::comparison_table_markdown(c.result, c.scenario.precision_band_m);
  }
  return markdown;
}

}  // namespace

Response handle_comparison(const Request& request, Context& context, const RequestTarget& target,
                           const RunControl& control) {
  if (request.method() != http::verb::post) throw method_not_allowed("POST");
  const OutputFormat format = output_format(request, target, "json, csv, markdown, bundle");
  const std::size_t points = query_size(target, "points", kDefaultSeriesPoints, 0, kMaxSeriesPoints);
  const bool with_series = format == OutputFormat::bundle && points > 0;

  std::vector<Scenario> compared_scenarios = scenarios_of(parse_json_body(request), context);
  double samples = 0;
  std::string how;
  for (const auto& scenario : compared_scenarios) {
    samples += static_cast<double>(scenario.laws.size()) * samples_per_run(scenario);
    how += (how.empty() ? "" : " + ") + runs_times_samples(std::to_string(scenario.laws.size()) + " laws", scenario);
  }
  check_request_work(samples, "scenarios", how);

  std::vector<ComparedScenario> compared;
  for (auto& scenario : compared_scenarios) {
    SimulationOptions options;
    options.record_series = with_series;
    options.max_series_points = points;
    options.control = &control;
    SimulationResult result = simulate(scenario, options);
    compared.push_back({std::move(scenario), std::move(result)});
  }
  const nlohmann::json rows = table_rows(compared);

  switch (format) {
    case OutputFormat::csv:
      return text_response(request, table_csv(rows), "text/csv; charset=utf-8");
    case OutputFormat::markdown:
      return text_response(request, table_markdown(compared), "text/markdown; charset=utf-8");
    case OutputFormat::bundle: {
      nlohmann::json scenarios = nlohmann::json::array();
      nlohmann::json results = nlohmann::json::array();
      for (const auto& c : compared) {
        scenarios.push_back(api::scenario_to_json(c.scenario));
        results.push_back(api::simulation_result_to_json(c.result, with_series));
      }
      Response response = json_response(request, {{"kind", "flextune-comparison-bundle"},
                                                  {"version", 1},
                                                  {"scenarios", std::move(scenarios)},
                                                  {"results", std::move(results)},
                                                  {"table", rows},
                                                  {"markdown", table_markdown(compared)}});
      response.set(http::field::content_disposition, "attachment; filename=\"flextune-comparison.json\"");
      return response;
    }
    case OutputFormat::json:
      break;
  }
  return json_response(request, {{"rows", rows}});
}

}  // namespace flextune::server
