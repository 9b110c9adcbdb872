// Scenarios as requests bring them: an inline document or a preset's name,
// validated by api, with the server's wall-clock budget applied.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "flextune/scenario.hpp"
#include "flextune/server/context.hpp"

namespace flextune::server {

/// Parses and validates a scenario document (ValidationError on failure, with
/// each field prefixed by `field_prefix`, e.g. "scenarios[1].") and caps its
/// budget.
Scenario scenario_from_request_json(const nlohmann::json& document, Context& context,
                                    const std::string& field_prefix = "");

/// The scenario of a stored preset (404 when there is none).
Scenario scenario_from_preset(const std::string& name, Context& context, const std::string& field);

/// A request's scenario field `field`: a preset name or a scenario object
/// (ValidationError naming `field` for anything else).
Scenario scenario_from_request_value(const nlohmann::json& value, Context& context, const std::string& field);

/// Sets the budget to the server's when the scenario asks for none or more.
void apply_wall_clock_budget(Scenario& scenario, const Context& context);

}  // namespace flextune::server
