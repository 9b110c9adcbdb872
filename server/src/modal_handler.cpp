// GET /api/v1/modal?q2=DEG[&robot=ID]: the natural frequencies (paper eq. 4)
// of a robot with the motors locked, at elbow angle q2.
#include "flextune/api/robot_json.hpp"
#include "flextune/api/sensitivity_json.hpp"
#include "flextune/modal.hpp"
#include "flextune/robot.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_checks.hpp"

namespace flextune::server {

/// The paper's robot, used when the request names none.
inline constexpr const char* kDefaultRobotId = "scara-s600";
/// q2 is accepted over one full turn either way (deg).
inline constexpr double kMaxAbsQ2_deg = 360.0;

Response handle_modal(const Request& request, Context& context, const RequestTarget& target) {
  if (request.method() != http::verb::get && request.method() != http::verb::head) throw method_not_allowed("GET, HEAD");
  const auto q2_deg = query_number(target, "q2", -kMaxAbsQ2_deg, kMaxAbsQ2_deg);
  if (!q2_deg) {
    throw HttpError(http::status::bad_request, "query parameter q2 is required",
                    {{"q2", "(absent)", "must be a number in [-360, 360] (deg)"}});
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
  const ModalResult modal =
      natural_frequencies(inertial_constants(robot.parameters()), robot.stiffness(), *q2_deg * kDegToRad);
  return json_response(request, api::modal_result_to_json(robot_id, *q2_deg, modal));
}

}  // namespace flextune::server
