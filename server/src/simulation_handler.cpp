// POST /api/v1/simulations[?points=N][&format=json|csv]
#include <sstream>

#include "flextune/api/result_csv.hpp"
#include "flextune/api/result_json.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_checks.hpp"
#include "flextune/server/series_decimation.hpp"
#include "flextune/simulation.hpp"
#include "scenario_input.hpp"

namespace flextune::server {

Response handle_simulation(const Request& request, Context& context, const RequestTarget& target) {
  if (request.method() != http::verb::post) throw method_not_allowed("POST");
  const std::size_t points = query_size(target, "points", kDefaultSeriesPoints, 0, kMaxSeriesPoints);
  const OutputFormat format = output_format(request, target, "json, csv");
  const Scenario scenario = scenario_from_request_json(parse_json_body(request), context);

  SimulationOptions options;
  options.record_series = points > 0;
  SimulationResult result = simulate(scenario, options);
  decimate_result(result, points);

  if (format == OutputFormat::csv) {
    std::ostringstream csv;
    api::write_series_csv(csv, result);
    return text_response(request, std::move(csv).str(), "text/csv; charset=utf-8");
  }
  return json_response(request, api::simulation_result_to_json(result, points > 0));
}

}  // namespace flextune::server
