// GET /api/v1/robots and /api/v1/robots/{id}; POST
// /api/v1/robots/{id}/joint_positions, the forward kinematics of a robot
// file: where its joints and its tip are at given joint angles, as the
// page's top and side views draw them (issue 17 point 3).
#include <algorithm>
#include <cmath>

#include "flextune/api/json_writer.hpp"
#include "flextune/api/robot_directory.hpp"
#include "flextune/api/robot_json.hpp"
#include "flextune/arm_model.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_checks.hpp"

namespace flextune::server {
namespace {

/// Poses per request: the page asks for three (desired, true, estimated) per law, 16 laws at most.
constexpr std::size_t kMaxPoses = 64;
/// |q| per joint (rad): a hundred turns is far beyond any joint's range.
constexpr double kMaxAngle_rad = 200 * kPi;

/// The robot file `id` names, or 404.
RobotParameters known_robot(Context& context, const std::string& id) {
  if (!api::is_valid_robot_id(id)) {
    throw HttpError(http::status::not_found, "no robot \"" + id + "\"", {{"id", id, api::kRobotIdRule}});
  }
  const auto known = api::robot_ids_in_directory(context.settings.presets_dir / "robots");
  if (std::find(known.begin(), known.end(), id) == known.end()) {
    throw HttpError(http::status::not_found, "no robot \"" + id + "\"", {{"id", id, "must name a robot of GET /robots"}});
  }
  return context.robots(id);
}

/// The body's q_rad: 1 to kMaxPoses poses of one finite angle per joint.
std::vector<JointVector> poses_of(const nlohmann::json& body, int joints) {
  IssueCollector issues;
  const nlohmann::json* poses = body.is_object() && body.contains("q_rad") ? &body["q_rad"] : nullptr;
  if (poses == nullptr || !poses->is_array() || poses->empty() || poses->size() > kMaxPoses) {
    const std::string given = poses == nullptr ? "(missing)" : poses->is_array() ? std::to_string(poses->size()) + " poses" : poses->dump();
    throw ValidationError("q_rad", given, "must be 1 to " + std::to_string(kMaxPoses) + " poses of " + std::to_string(joints) + " joint angles (rad)");
  }
  std::vector<JointVector> out;
  for (std::size_t p = 0; p < poses->size(); ++p) {
    const nlohmann::json& pose = (*poses)[p];
    const std::string field = "q_rad[" + std::to_string(p) + "]";
    if (!pose.is_array() || pose.size() != static_cast<std::size_t>(joints)) {
      issues.add(field, pose.dump(), "must have one angle per joint (" + std::to_string(joints) + ")");
      continue;
    }
    JointVector q(joints);
    for (int j = 0; j < joints; ++j) {
      const nlohmann::json& v = pose[static_cast<std::size_t>(j)];
      q(j) = v.is_number() ? v.get<double>() : std::nan("");
      if (!v.is_number()) {
        issues.add(field + "[" + std::to_string(j) + "]", v.dump(), "must be a number (rad)");
      } else {
        issues.check_range(field + "[" + std::to_string(j) + "]", q(j), -kMaxAngle_rad, kMaxAngle_rad);
      }
    }
    out.push_back(q);
  }
  issues.throw_if_any();
  return out;
}

}  // namespace

Response handle_robot_list(const Request& request, Context& context) {
  if (request.method() != http::verb::get && request.method() != http::verb::head) throw method_not_allowed("GET, HEAD");
  nlohmann::json robots = nlohmann::json::array();
  for (const auto& id : api::robot_ids_in_directory(context.settings.presets_dir / "robots")) {
    try {
      const RobotParameters robot = context.robots(id);
      robots.push_back({{"id", id}, {"name", robot.name}});
    } catch (const ValidationError&) {
      continue;  // an invalid file is not offered; GET /robots/{id} says why
    }
  }
  return json_response(request, {{"robots", std::move(robots)}});
}

Response handle_robot(const Request& request, Context& context, const std::string& id) {
  if (request.method() != http::verb::get && request.method() != http::verb::head) throw method_not_allowed("GET, HEAD");
  return json_response(request, api::robot_to_json(known_robot(context, id)));
}

Response handle_robot_joint_positions(const Request& request, Context& context, const std::string& id,
                                      const std::string& leaf) {
  if (leaf != "joint_positions") {
    throw HttpError(http::status::not_found, "no resource \"" + leaf + "\" of a robot",
                    {{"path", leaf, "must be joint_positions"}});
  }
  if (request.method() != http::verb::post) throw method_not_allowed("POST");
  const RobotParameters robot = known_robot(context, id);
  const auto arm = make_arm(robot);
  const std::vector<JointVector> poses = poses_of(parse_json_body(request), arm->joint_count());
  nlohmann::json points = nlohmann::json::array();
  for (const JointVector& q : poses) {
    nlohmann::json pose = nlohmann::json::array();
    for (const Point3& p : arm->joint_positions(q)) pose.push_back(api::point_json(p, arm->spatial()));
    points.push_back(std::move(pose));
  }
  return json_response(request, {{"robot", id}, {"spatial", arm->spatial()}, {"points_m", std::move(points)}});
}

}  // namespace flextune::server
