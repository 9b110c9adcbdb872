// POST /api/v1/sensitivity: a parameter sweep of a scenario (core's
// run_sweep), or the smallest tr5 that still settles (core's
// find_minimum_settling_tr5, the paper's Table 5), optionally for each value
// of a swept parameter. Body:
//   {"scenario": "preset" | {...}, "mode": "sweep" | "minimum_tr5", "law": "MBC",
//    "parameter": "model_error_percent.damping", "from": -20, "to": 20, "step": 10,
//    "tr5_min_s": 0.005, "tr5_max_s": 1.0}
#include <algorithm>
#include <optional>
#include <set>

#include "flextune/api/sensitivity_json.hpp"
#include "flextune/errors.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_checks.hpp"
#include "flextune/server/request_work.hpp"
#include "flextune/stability_search.hpp"
#include "flextune/sweep.hpp"
#include "scenario_input.hpp"

namespace flextune::server {
namespace {

/// Grid points of one sweep over HTTP (each a full simulation of every law).
constexpr std::size_t kMaxSweepPoints = 101;
/// Values of a minimum-tr5 request (each a search of about 25 simulations).
constexpr std::size_t kMaxSearchRows = 11;

const std::set<std::string> kSensitivityKeys{"scenario", "mode", "law", "parameter", "from", "to", "step",
                                             "tr5_min_s", "tr5_max_s"};

struct SensitivityRequest {
  explicit SensitivityRequest(ValidatedScenario parsed) : scenario(std::move(parsed)) {}
  ValidatedScenario scenario;  ///< validated once, where it was parsed
  std::string mode = "sweep";
  std::string law;
  std::string parameter;
  std::vector<double> values;  ///< empty: no sweep (minimum_tr5 of the scenario as is)
  double tr5_min_s = StabilitySearchSettings{}.tr5_min_s;
  double tr5_max_s = StabilitySearchSettings{}.tr5_max_s;
};

double number_field(const nlohmann::json& body, const std::string& key, IssueCollector& issues) {
  if (!body.contains(key)) {
    issues.add(key, "(absent)", "is required with \"parameter\"");
    return 0;
  }
  if (!body[key].is_number()) {
    issues.add(key, body[key].dump(), "must be a number");
    return 0;
  }
  return body[key].get<double>();
}

SensitivityRequest parse_request(const nlohmann::json& body, Context& context) {
  if (!body.is_object()) throw ValidationError("(body)", body.dump().substr(0, 80), "must be an object");
  IssueCollector issues;
  for (const auto& [key, value] : body.items()) {
    if (!kSensitivityKeys.count(key)) issues.add(key, value.dump().substr(0, 80), "unknown key");
  }
  for (const auto* key : {"mode", "law", "parameter"}) {
    if (body.contains(key) && !body[key].is_string()) issues.add(key, body[key].dump(), "must be a string");
  }
  for (const auto* key : {"tr5_min_s", "tr5_max_s"}) {
    if (body.contains(key) && !body[key].is_number()) issues.add(key, body[key].dump(), "must be a number (s)");
  }
  if (!body.contains("scenario")) issues.add("scenario", "(absent)", "is required: a preset name or a scenario object");
  issues.throw_if_any();

  const std::string mode = body.value("mode", std::string("sweep"));
  if (mode != "sweep" && mode != "minimum_tr5") throw ValidationError("mode", mode, "must be one of: sweep, minimum_tr5");
  SensitivityRequest r(scenario_from_request_value(body["scenario"], context, "scenario"));
  r.mode = mode;
  r.law = body.value("law", std::string());
  r.parameter = body.value("parameter", std::string());
  r.tr5_min_s = body.value("tr5_min_s", r.tr5_min_s);
  r.tr5_max_s = body.value("tr5_max_s", r.tr5_max_s);

  if (r.parameter.empty()) {
    if (r.mode == "sweep") throw ValidationError("parameter", "(absent)", "is required with mode sweep");
    return r;
  }
  const double from = number_field(body, "from", issues);
  const double to = number_field(body, "to", issues);
  const double step = number_field(body, "step", issues);
  issues.throw_if_any();
  r.values = sweep_grid(from, to, step);
  const std::size_t cap = r.mode == "sweep" ? kMaxSweepPoints : kMaxSearchRows;
  if (r.values.size() > cap) {
    throw ValidationError("step", format_number(step),
                          "gives " + std::to_string(r.values.size()) + " values; at most " + std::to_string(cap) +
                              " per request in mode " + r.mode);
  }
  return r;
}

/// Refuses a request whose runs together pass kMaxRequestSamples (request_work.hpp).
void check_work(const SensitivityRequest& r, const StabilitySearchSettings& search) {
  const double values = static_cast<double>(std::max<std::size_t>(r.values.size(), 1));
  const double laws = r.mode == "minimum_tr5" || !r.law.empty() ? 1.0 : static_cast<double>(r.scenario->laws.size());
  const double runs_per_value = r.mode == "minimum_tr5" ? max_search_simulations(search) : laws;
  const std::string per_value = r.mode == "minimum_tr5"
                                    ? std::to_string(max_search_simulations(search)) + " search runs"
                                    : format_number(laws) + " laws";
  check_request_work(values * runs_per_value * samples_per_run(r.scenario), r.values.empty() ? "scenario" : "step",
                     runs_times_samples(format_number(values) + " values x " + per_value, r.scenario));
}

StabilitySearchSettings search_settings(const SensitivityRequest& r, Context& context, const RunControl& control) {
  StabilitySearchSettings settings;
  settings.tr5_min_s = r.tr5_min_s;
  settings.tr5_max_s = r.tr5_max_s;
  settings.control = &control;
  settings.post = context.post_work;
  return settings;
}

nlohmann::json sweep_response(const SensitivityRequest& r, Context& context, const RunControl& control) {
  SweepOptions options{r.law, context.settings.threads, &control, context.post_work};
  return api::sweep_result_to_json(r.parameter, run_sweep(r.scenario, r.parameter, r.values, options));
}

nlohmann::json minimum_tr5_response(const SensitivityRequest& r, Context& context, const RunControl& control) {
  const StabilitySearchSettings settings = search_settings(r, context, control);
  const std::vector<StabilitySearchResult> results =
      minimum_settling_tr5_sweep(r.scenario, r.parameter, r.values, r.law, settings, context.settings.threads);
  return api::minimum_tr5_result_to_json(r.values.empty() ? std::nullopt : std::optional<std::string>(r.parameter),
                                         r.values, results);
}

}  // namespace

Response handle_sensitivity(const Request& request, Context& context, const RunControl& control) {
  if (request.method() != http::verb::post) throw method_not_allowed("POST");
  const SensitivityRequest r = parse_request(parse_json_body(request), context);
  check_work(r, search_settings(r, context, control));
  return json_response(request, r.mode == "sweep" ? sweep_response(r, context, control)
                                                  : minimum_tr5_response(r, context, control));
}

}  // namespace flextune::server
