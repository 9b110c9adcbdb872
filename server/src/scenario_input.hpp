// Scenarios as requests bring them: an inline document or a preset's name,
// validated by api, with the server's wall-clock budget applied.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "flextune/scenario.hpp"
#include "flextune/server/context.hpp"

namespace flextune::server {

/// Parses and validates a scenario document, once (ValidationError on
/// failure, with each field prefixed by `field_prefix`, e.g. "scenarios[1].")
/// and caps its budget.
ValidatedScenario scenario_from_request_json(const nlohmann::json& document, Context& context,
                                    const std::string& field_prefix = "");

/// The scenario of a stored preset (404 when there is none).
ValidatedScenario scenario_from_preset(const std::string& name, Context& context, const std::string& field);

/// A request's scenario field `field`: a preset name or a scenario object
/// (ValidationError naming `field` for anything else).
ValidatedScenario scenario_from_request_value(const nlohmann::json& value, Context& context, const std::string& field);

/// The scenario with the server's budget when it asks for none or more.
ValidatedScenario apply_wall_clock_budget(const ValidatedScenario& scenario, const Context& context);

}  // namespace flextune::server
