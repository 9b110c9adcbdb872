#include "scenario_input.hpp"

#include "flextune/api/document.hpp"
#include "flextune/api/scenario_json.hpp"
#include "flextune/errors.hpp"
#include "flextune/server/problem.hpp"

namespace flextune::server {

ValidatedScenario apply_wall_clock_budget(const ValidatedScenario& scenario, const Context& context) {
  const double budget = context.settings.simulation_budget_s;
  const double asked = scenario->wall_clock_budget_s;
  return asked <= 0 || asked > budget ? scenario.with_wall_clock_budget(budget) : scenario;
}

ValidatedScenario scenario_from_request_json(const nlohmann::json& document, Context& context,
                                             const std::string& field_prefix) {
  try {
    return apply_wall_clock_budget(api::validated_scenario_from_json(document, context.robots), context);
  } catch (const ValidationError& e) {
    if (field_prefix.empty()) throw;
    std::vector<ValidationIssue> issues = e.issues();
    for (auto& issue : issues) issue.field = field_prefix + issue.field;
    throw ValidationError(std::move(issues));
  }
}

ValidatedScenario scenario_from_request_value(const nlohmann::json& value, Context& context, const std::string& field) {
  if (value.is_string()) return scenario_from_preset(value.get<std::string>(), context, field);
  if (value.is_object()) return scenario_from_request_json(value, context, field + ".");
  throw ValidationError(field, value.dump().substr(0, 80), "must be a preset name or a scenario object");
}

ValidatedScenario scenario_from_preset(const std::string& name, Context& context, const std::string& field) {
  const auto preset = context.presets.find(name);
  if (!preset) {
    throw HttpError(http::status::not_found, "no preset named \"" + name + "\"",
                    {{field, name, "must name a preset (GET /api/v1/presets lists them)"}});
  }
  return scenario_from_request_json(api::parse_json_document(preset->content, field), context, field + ".");
}

}  // namespace flextune::server
