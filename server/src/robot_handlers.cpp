// GET /api/v1/robots and /api/v1/robots/{id}
#include <algorithm>

#include "flextune/api/robot_directory.hpp"
#include "flextune/api/robot_json.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"

namespace flextune::server {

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
  if (!api::is_valid_robot_id(id)) {
    throw HttpError(http::status::not_found, "no robot \"" + id + "\"", {{"id", id, api::kRobotIdRule}});
  }
  const auto known = api::robot_ids_in_directory(context.settings.presets_dir / "robots");
  if (std::find(known.begin(), known.end(), id) == known.end()) {
    throw HttpError(http::status::not_found, "no robot \"" + id + "\"", {{"id", id, "must name a robot of GET /robots"}});
  }
  return json_response(request, api::robot_to_json(context.robots(id)));
}

}  // namespace flextune::server
