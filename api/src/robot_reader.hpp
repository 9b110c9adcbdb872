// The structural half of robot_from_json, shared with the scenario parser
// (an inline robot). Internal to flextune_api.
#pragma once

#include <string>

#include "flextune/robot.hpp"
#include "json_reader.hpp"

namespace flextune::api::detail {

/// Reads a robot object at `path` into `out`, reporting structural issues
/// only (core's range checks run later, on the whole scenario or robot).
void read_robot(IssueList& issues, const json& robot, const std::string& path, RobotParameters& out);

}  // namespace flextune::api::detail
