// Scenario documents <-> flextune::Scenario: the structural parse (types,
// keys, enums; every issue collected), then core's validate_scenario (and
// resolve_move, which checks that Cartesian points are reachable and the move
// duration feasible), so the caller gets one ValidationError with every issue.
#pragma once

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "flextune/scenario.hpp"

namespace flextune::api {

/// Turns a robot id ("scara-s600") into parameters; throws ValidationError
/// ("robot", id, "unknown robot; known: ...") when it does not know the id.
using RobotResolver = std::function<RobotParameters(const std::string& id)>;

/// Parses and validates a scenario (validate_scenario runs once). "robot" is an id given to `resolve` (an
/// empty resolver accepts inline robots only) or an inline robot object.
/// Every key except "robot", "move.start", "move.goal" and "laws" (and "law"
/// in each law) is optional and defaults to the struct's default.
ValidatedScenario validated_scenario_from_json(const nlohmann::json& document, const RobotResolver& resolve);

/// The same, as a plain Scenario (for callers that change it before running it).
Scenario scenario_from_json(const nlohmann::json& document, const RobotResolver& resolve);

/// The scenario as JSON, with every field written and the robot inline, so
/// scenario_from_json(scenario_to_json(s), {}) reproduces s field by field.
/// Non-finite numbers become null (JSON has no NaN), which the parser rejects.
nlohmann::json scenario_to_json(const Scenario& scenario);

/// One law of a scenario as JSON (the elements of "laws"); results use it too.
nlohmann::json law_settings_to_json(const LawSettings& law);

}  // namespace flextune::api
