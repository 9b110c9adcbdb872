#include "flextune/server/identification_handler.hpp"

#include <cctype>

#include "flextune/api/identification_json.hpp"
#include "flextune/api/robot_json.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_checks.hpp"

namespace flextune::server {
namespace {

/// The paper's robot gives what the data do not identify, unless told otherwise.
inline constexpr const char* kDefaultBaseRobotId = "scara-s600";

void require_csv_content_type(const Request& request) {
  const auto it = request.find(http::field::content_type);
  std::string type = it == request.end() ? std::string() : std::string(to_std(it->value()));
  type = type.substr(0, type.find(';'));
  while (!type.empty() && type.back() == ' ') type.pop_back();
  for (auto& c : type) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (type != "text/csv") {
    throw HttpError(http::status::unsupported_media_type, "the body must be CSV",
                    {{"Content-Type", type.empty() ? "(absent)" : type, "must be text/csv"}});
  }
}

std::string query_text(const RequestTarget& target, const std::string& key, const std::string& fallback) {
  const auto it = target.query.find(key);
  return it == target.query.end() ? fallback : it->second;
}

}  // namespace

Response handle_identification(const Request& request, Context& context, const RequestTarget& target,
                               const std::string& kind) {
  if (kind != "geometric" && kind != "dynamic" && kind != "modal") {
    throw HttpError(http::status::not_found, "no identification \"" + kind + "\"",
                    {{"kind", kind, "must be geometric, dynamic or modal"}});
  }
  if (request.method() != http::verb::post) throw method_not_allowed("POST");
  require_csv_content_type(request);

  const std::string base_id = query_text(target, "base", kDefaultBaseRobotId);
  if (!api::is_valid_robot_id(base_id)) {
    throw HttpError(http::status::bad_request, "bad robot id", {{"base", base_id, api::kRobotIdRule}});
  }
  RobotParameters base;
  try {
    base = context.robots(base_id);
  } catch (const ValidationError& e) {
    throw HttpError(http::status::not_found, "no robot \"" + base_id + "\"", e.issues());
  }
  const std::string robot_id = query_text(target, "id", api::identified_robot_id(base));
  if (!api::is_valid_robot_id(robot_id)) {
    throw HttpError(http::status::bad_request, "bad robot id", {{"id", robot_id, api::kRobotIdRule}});
  }
  const std::string& csv = request.body();
  api::IdentificationOutput out;
  if (kind == "geometric") {
    out = api::identify_geometric_csv(csv, base, robot_id);
  } else if (kind == "modal") {
    out = api::identify_modal_csv(csv, base, robot_id);
  } else {
    const auto k1 = query_number(target, "torque_constant_1", 1e-9, 1e6);
    const auto k2 = query_number(target, "torque_constant_2", 1e-9, 1e6);
    if (!k1 || !k2) {
      throw HttpError(http::status::bad_request, "the torque constants are required",
                      {{k1 ? "torque_constant_2" : "torque_constant_1", "(absent)",
                        "must be a number in [1e-09, 1000000] (N m/A, eq. 5)"}});
    }
    identification::DynamicSettings settings;
    settings.cutoff_Hz = query_number(target, "cutoff_Hz", 1e-6, 1e6).value_or(settings.cutoff_Hz);
    settings.filter_order = static_cast<int>(query_size(target, "order", 4, 2, 8));
    settings.min_speed_rad_per_s =
        query_number(target, "min_speed_rad_per_s", 1e-9, 100).value_or(settings.min_speed_rad_per_s);
    const std::size_t points =
        query_size(target, "points", api::kDefaultIdentificationPoints, 2, api::kMaxIdentificationPoints);
    out = api::identify_dynamic_csv(csv, Vec2(*k1, *k2), settings, base, robot_id, points);
  }
  return json_response(request, out.result);
}

}  // namespace flextune::server
