// The API's endpoints as plain functions: one request and the context in,
// one response out (or an HttpError / ValidationError thrown, which the
// router turns into a problem). No sockets, so tests call them directly.
#pragma once

#include <string>

#include "flextune/server/context.hpp"
#include "flextune/server/http.hpp"
#include "flextune/server/request_target.hpp"

namespace flextune::server {

Response handle_health(const Request& request, Context& context);
Response handle_robot_list(const Request& request, Context& context);
Response handle_law_list(const Request& request, Context& context);
Response handle_robot(const Request& request, Context& context, const std::string& id);
/// POST /robots/{id}/joint_positions: {"q_rad": [[...], ...]} (1 to 64
/// poses) -> {"robot", "spatial", "points_m": per pose, each joint's point
/// then the tip's (ArmModel::joint_positions)}; 404 for another leaf.
Response handle_robot_joint_positions(const Request& request, Context& context, const std::string& id,
                                      const std::string& leaf);
Response handle_simulation(const Request& request, Context& context, const RequestTarget& target,
                           const RunControl& control);
Response handle_modal(const Request& request, Context& context, const RequestTarget& target);
Response handle_preset_list(const Request& request, Context& context);
Response handle_preset_get(const Request& request, Context& context, const std::string& name);
Response handle_preset_put(const Request& request, Context& context, const std::string& name);
Response handle_preset_delete(const Request& request, Context& context, const std::string& name);
Response handle_comparison(const Request& request, Context& context, const RequestTarget& target,
                           const RunControl& control);
Response handle_sensitivity(const Request& request, Context& context, const RunControl& control);
Response handle_analysis(const Request& request, Context& context, const RunControl& control);
Response handle_shapers(const Request& request, Context& context);

/// A 200 (or `status`) response with a JSON body.
Response json_response(const Request& request, const nlohmann::json& body, http::status status = http::status::ok);

/// A response with `body` of `content_type`.
Response text_response(const Request& request, std::string body, const std::string& content_type,
                       http::status status = http::status::ok);

}  // namespace flextune::server
