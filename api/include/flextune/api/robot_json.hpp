// Robot files (presets/robots/<id>.json) <-> flextune::RobotParameters.
// JSON carries the paper's units where they differ from the engine's: the
// trajectory limits in deg/s and deg/s^2, the measured configurations in deg.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "flextune/robot.hpp"

namespace flextune::api {

/// Parses and validates a robot object. Structural issues (types, unknown or
/// missing keys) and core's range checks (validate_robot_parameters) come
/// back together in one ValidationError; fields are prefixed with
/// `field_prefix` ("robot.joints[1].mass_kg"). "source" is accepted and
/// dropped: RobotParameters has no place for it. A missing damping ratio of a
/// measured mode becomes NaN.
RobotParameters robot_from_json(const nlohmann::json& robot, const std::string& field_prefix = "robot");

/// The robot as JSON. Degrees are written so that robot_from_json gives the
/// same doubles back: robot_from_json(robot_to_json(p)) == p for every p that
/// came from JSON. NaN damping ratios are left out; other non-finite values
/// become null (JSON has no NaN), which robot_from_json rejects.
nlohmann::json robot_to_json(const RobotParameters& robot);

/// What a page draws and sizes its per-joint controls and charts by:
/// {"id", "lengths_m" (one per joint)}, in a result and in a live `started`.
nlohmann::json robot_summary_json(const std::string& id, const JointVector& lengths_m);

/// Ids name files and URLs: [a-z0-9-]{1,64}.
bool is_valid_robot_id(const std::string& id);
inline constexpr const char* kRobotIdRule = "must match [a-z0-9-]{1,64}";

}  // namespace flextune::api
