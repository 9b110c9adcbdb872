// POST /api/v1/comparisons[?format=json|csv|markdown|bundle][&points=N][&check_convergence=true]
// Body: {"scenarios": ["preset-name" | {scenario}, ...]}. Every law of every
// scenario becomes one row of the Table 4 columns.
#include "flextune/api/comparison_json.hpp"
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

using api::ComparedScenario;

std::vector<ValidatedScenario> scenarios_of(const nlohmann::json& body, Context& context) {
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
  std::vector<ValidatedScenario> scenarios;
  for (std::size_t i = 0; i < items.size(); ++i) {
    scenarios.push_back(scenario_from_request_value(items[i], context, "scenarios[" + std::to_string(i) + "]"));
  }
  return scenarios;
}

}  // namespace

Response handle_comparison(const Request& request, Context& context, const RequestTarget& target,
                           const RunControl& control) {
  if (request.method() != http::verb::post) throw method_not_allowed("POST");
  const OutputFormat format = output_format(request, target, "json, csv, markdown, bundle");
  const std::size_t points = query_size(target, "points", kDefaultSeriesPoints, 0, kMaxSeriesPoints);
  const bool with_series = format == OutputFormat::bundle && points > 0;
  // Each law runs a second time at ten times tighter integration: the Markdown
  // marks what did not converge, the bundle's results carry the verdicts.
  const bool check_convergence = query_flag(target, "check_convergence", false);

  const std::vector<ValidatedScenario> compared_scenarios = scenarios_of(parse_json_body(request), context);
  double samples = 0;
  std::string how;
  for (const auto& validated : compared_scenarios) {
    const Scenario& scenario = *validated;
    samples += runs_per_law(check_convergence) * static_cast<double>(scenario.laws.size()) * samples_per_run(scenario);
    how += (how.empty() ? "" : " + ") + runs_times_samples(law_runs_text(scenario.laws.size(), check_convergence), scenario);
  }
  check_request_work(samples, "scenarios", how);

  std::vector<ComparedScenario> compared;
  for (const auto& scenario : compared_scenarios) {
    SimulationOptions options;
    options.record_series = with_series;
    options.max_series_points = points;
    options.control = &control;
    options.check_convergence = check_convergence;
    SimulationResult result = simulate(scenario, options);
    compared.push_back({*scenario, std::move(result)});
  }
  switch (format) {
    case OutputFormat::csv:
      return text_response(request, api::comparison_rows_csv(api::comparison_rows_json(compared)),
                           "text/csv; charset=utf-8");
    case OutputFormat::markdown:
      return text_response(request, api::comparison_markdown(compared), "text/markdown; charset=utf-8");
    case OutputFormat::bundle: {
      Response response = json_response(request, api::comparison_bundle_json(compared, with_series));
      response.set(http::field::content_disposition, "attachment; filename=\"flextune-comparison.json\"");
      return response;
    }
    case OutputFormat::json:
      break;
  }
  return json_response(request, {{"rows", api::comparison_rows_json(compared)}});
}

}  // namespace flextune::server
