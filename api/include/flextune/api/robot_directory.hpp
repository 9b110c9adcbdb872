// Robots stored one per file, <dir>/<id>.json (presets/robots/).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "flextune/api/scenario_json.hpp"

namespace flextune::api {

/// A resolver reading <dir>/<id>.json with robot_from_json. The id must match
/// [a-z0-9-]{1,64} (so it cannot leave `dir`) and equal the file's "id".
/// Unknown ids throw ValidationError("robot", id, "unknown robot; known: a, b").
RobotResolver robots_from_directory(std::filesystem::path dir);

/// The ids of the robot files in `dir` (file names that are valid ids), sorted.
std::vector<std::string> robot_ids_in_directory(const std::filesystem::path& dir);

}  // namespace flextune::api
