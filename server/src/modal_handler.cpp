// GET /api/v1/modal?q2=DEG|pose=DEG,...[&robot=ID]: the natural frequencies
// (paper eq. 4) of a robot with the motors locked, one per joint, at a pose:
// joint 2 at q2 and the others at 0, or every joint given.
#include "flextune/api/robot_json.hpp"
#include "flextune/api/sensitivity_json.hpp"
#include "flextune/arm_model.hpp"
#include "flextune/modal.hpp"
#include "flextune/robot.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_checks.hpp"

namespace flextune::server {

/// The paper's robot, used when the request names none.
inline constexpr const char* kDefaultRobotId = "scara-s600";
/// Angles are accepted over one full turn either way (deg).
inline constexpr double kMaxAbsAngle_deg = 360.0;

Response handle_modal(const Request& request, Context& context, const RequestTarget& target) {
  if (request.method() != http::verb::get && request.method() != http::verb::head) throw method_not_allowed("GET, HEAD");
  const auto q2_deg = query_number(target, "q2", -kMaxAbsAngle_deg, kMaxAbsAngle_deg);
  const bool has_pose = target.query.contains("pose");
  if (!q2_deg && !has_pose) {
    throw HttpError(http::status::bad_request, "query parameter q2 or pose is required",
                    {{"q2", "(absent)", "must be a number in [-360, 360] (deg), or pose one angle per joint"}});
  }
  if (q2_deg && has_pose) {
    throw HttpError(http::status::bad_request, "query parameters q2 and pose are both given",
                    {{"pose", target.query.at("pose"), "must be absent when q2 is given (q2 is joint 2 of a pose)"}});
  }
  const auto robot_it = target.query.find("robot");
  const std::string robot_id = robot_it == target.query.end() ? kDefaultRobotId : robot_it->second;
  if (!api::is_valid_robot_id(robot_id)) {
    throw HttpError(http::status::bad_request, "bad robot id", {{"robot", robot_id, api::kRobotIdRule}});
  }
  RobotParameters parameters;
  try {
    parameters = context.robots(robot_id);
  } catch (const ValidationError& e) {
    throw HttpError(http::status::not_found, "no robot \"" + robot_id + "\"", e.issues());
  }
  const RobotModel robot(parameters);
  const int joints = robot.joint_count();
  JointVector pose_deg = JointVector::Zero(joints);
  if (q2_deg) {
    if (joints < 2) {
      throw HttpError(http::status::bad_request, "this robot has no joint 2",
                      {{"q2", target.query.at("q2"), "this robot has 1 joint: give pose, one angle (deg)"}});
    }
    pose_deg(1) = *q2_deg;
  } else {
    const auto angles = *query_numbers(target, "pose", joints, -kMaxAbsAngle_deg, kMaxAbsAngle_deg);
    for (int i = 0; i < joints; ++i) pose_deg(i) = angles[static_cast<size_t>(i)];
  }
  const ArmModes modes = locked_motor_modes(*make_arm(robot.parameters()), robot.stiffness(), pose_deg * kDegToRad);
  return json_response(request, api::modal_result_to_json(robot_id, pose_deg, modes));
}

}  // namespace flextune::server
