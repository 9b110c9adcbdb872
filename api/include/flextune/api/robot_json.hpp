// Robot files (presets/robots/<id>.json) <-> flextune::RobotParameters.
// JSON carries the paper's units where they differ from the engine's: the
// trajectory limits in deg/s and deg/s^2, the measured configurations in deg.
#pragma once

#include <functional>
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
///
/// A robot may name a URDF for its links ("urdf": {"file", "base_link",
/// "tip_link"}; its joints then give only their drives): `read_urdf` reads
/// the file (a relative path, checked here against kUrdfFileRule) and throws
/// what it cannot read. Without it (an inline robot) a URDF is refused by field.
using UrdfFileReader = std::function<std::string(const std::string& file)>;
RobotParameters robot_from_json(const nlohmann::json& robot, const std::string& field_prefix = "robot",
                                const UrdfFileReader& read_urdf = {});

/// A URDF file named by a robot file: below its folder, no ".." and no absolute path.
bool is_valid_urdf_file(const std::string& file);
inline constexpr const char* kUrdfFileRule =
    "must be a path below the robots folder, [a-z0-9_-] names separated by '/', ending in .urdf (at most 200 characters)";

/// The robot as JSON. Degrees are written so that robot_from_json gives the
/// same doubles back: robot_from_json(robot_to_json(p)) == p for every p that
/// came from JSON. NaN damping ratios are left out; other non-finite values
/// become null (JSON has no NaN), which robot_from_json rejects.
nlohmann::json robot_to_json(const RobotParameters& robot);

/// What a page draws and sizes its per-joint controls and charts by:
/// {"id", "lengths_m" (one per joint), "spatial" (ArmModel::spatial: its
/// tips carry z and the page adds a side view)}, in a result and in a live `started`.
nlohmann::json robot_summary_json(const std::string& id, const JointVector& lengths_m, bool spatial);

/// Ids name files and URLs: [a-z0-9-]{1,64}.
bool is_valid_robot_id(const std::string& id);
inline constexpr const char* kRobotIdRule = "must match [a-z0-9-]{1,64}";

}  // namespace flextune::api
