// Scenario files: read, parse and validate in one call.
#pragma once

#include <filesystem>

#include "flextune/api/scenario_json.hpp"

namespace flextune::api {

/// Reads a scenario file. JSON syntax errors throw ValidationError with field
/// "(document)" and the value "byte N (line L, column C): <parser message>";
/// otherwise as scenario_from_json.
Scenario load_scenario_file(const std::filesystem::path& path, const RobotResolver& resolve);

}  // namespace flextune::api
