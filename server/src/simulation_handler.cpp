// POST /api/v1/simulations[?points=N][&format=json|csv][&columns=a,b,...][&check_convergence=true]
#include <algorithm>
#include <sstream>

#include "flextune/api/result_csv.hpp"
#include "flextune/api/result_json.hpp"
#include "flextune/arm_model.hpp"
#include "flextune/server/content_hash.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_checks.hpp"
#include "flextune/server/request_work.hpp"
#include "flextune/server/series_decimation.hpp"
#include "flextune/simulation.hpp"
#include "scenario_input.hpp"

namespace flextune::server {

Response handle_simulation(const Request& request, Context& context, const RequestTarget& target,
                           const RunControl& control) {
  if (request.method() != http::verb::post) throw method_not_allowed("POST");
  const std::size_t points = query_size(target, "points", kDefaultSeriesPoints, 0, kMaxSeriesPoints);
  const OutputFormat format = output_format(request, target, "json, csv");
  // Each law runs a second time at ten times tighter integration (convergence.hpp).
  const bool check_convergence = query_flag(target, "check_convergence", false);
  const nlohmann::json body = parse_json_body(request);
  const ValidatedScenario validated = scenario_from_request_json(body, context);  // the request's one validation
  const Scenario& scenario = *validated;
  // The columns are the robot's: one qd, q, qe, ... per joint, and z for a spatial arm.
  const std::vector<api::SeriesColumn> columns = query_series_columns(
      target, static_cast<int>(scenario.robot.joints.size()), make_arm(scenario.robot)->spatial());
  check_request_work(runs_per_law(check_convergence) * static_cast<double>(scenario.laws.size()) *
                         samples_per_run(scenario),
                     "laws", runs_times_samples(law_runs_text(scenario.laws.size(), check_convergence), scenario));

  // The same request again (a reload, an undo) is answered from the cache: a run is a pure
  // function of its scenario (the robot files are read once at start), the query and the format.
  std::string key = content_etag(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)) + " points=" + std::to_string(points) +
                    (format == OutputFormat::csv ? " csv" : " json") + (check_convergence ? " checked" : "") + " columns=";
  for (const auto& column : columns) key += std::string(column.name) + ",";
  const char* content_type = format == OutputFormat::csv ? "text/csv; charset=utf-8" : "application/json";
  if (auto cached = context.simulation_cache.find(key)) {
    Response response = text_response(request, std::move(*cached), content_type);
    response.set("X-FlexTune-Cache", "hit");
    return response;
  }

  SimulationOptions options;
  options.record_series = points > 0;
  options.max_series_points = points;  // thinned while it runs: memory follows `points`
  options.control = &control;
  options.check_convergence = check_convergence;
  SimulationResult result = simulate(validated, options);

  std::string text;
  if (format == OutputFormat::csv) {
    std::ostringstream csv;
    api::write_series_csv(csv, result);
    text = std::move(csv).str();
  } else {
    text = api::simulation_result_to_json(result, points > 0, columns)
               .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  // A run cut short by the wall-clock budget depends on the machine's load: not stored.
  const bool repeatable = std::none_of(result.laws.begin(), result.laws.end(),
                                       [](const LawResult& law) { return law.divergence_kind == DivergenceKind::budget; });
  if (repeatable) context.simulation_cache.store(key, text);
  Response response = text_response(request, std::move(text), content_type);
  response.set("X-FlexTune-Cache", "miss");
  return response;
}

}  // namespace flextune::server
