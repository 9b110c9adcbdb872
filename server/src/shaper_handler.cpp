// POST /api/v1/shapers: for each law of a scenario (the body, as POST
// /simulations takes it) that has an input shaper, the modes it is timed on
// and the plant's, its impulses and delay, and its residual vibration
// against the frequency error (core shaper_robustness.hpp). Bounded by the
// scenario's 16 laws and the curve's fixed 101 points: a few eigenvalue
// problems and ~3000 sums per law, milliseconds, on an analysis slot beside
// the page's previews.
#include "flextune/api/shaper_json.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_checks.hpp"
#include "flextune/shaper_robustness.hpp"
#include "scenario_input.hpp"

namespace flextune::server {

Response handle_shapers(const Request& request, Context& context) {
  if (request.method() != http::verb::post) throw method_not_allowed("POST");
  const Scenario scenario = *scenario_from_request_json(parse_json_body(request), context);
  return json_response(request, api::shaper_reports_to_json(scenario.name, scenario_shaper_reports(scenario)));
}

}  // namespace flextune::server
