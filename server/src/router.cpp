#include "flextune/server/router.hpp"

#include <exception>
#include <string_view>
#include <vector>

#include "flextune/errors.hpp"
#include "flextune/server/access_token.hpp"
#include "flextune/server/handlers.hpp"
#include "flextune/server/identification_handler.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_target.hpp"
#include "flextune/server/static_files.hpp"

namespace flextune::server {
namespace {

/// The path below /api/v1 split at "/" ("/presets/a" -> {"presets", "a"});
/// nullopt when the path is not under the API.
std::optional<std::vector<std::string>> api_segments(const std::string& path) {
  const std::string prefix = kApiPrefix;
  if (path.rfind(prefix, 0) != 0) return std::nullopt;
  if (path.size() > prefix.size() && path[prefix.size()] != '/') return std::nullopt;
  std::vector<std::string> segments;
  std::size_t start = prefix.size() + 1;
  while (start < path.size()) {
    const auto slash = path.find('/', start);
    segments.push_back(path.substr(start, slash == std::string::npos ? std::string::npos : slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return segments;
}

bool is_read(const Request& request) {
  return request.method() == http::verb::get || request.method() == http::verb::head;
}

/// What a handler is given: the request, its parsed target and the path's segments below /api/v1.
struct RouteCall {
  const Request& request;
  Context& context;
  const RequestTarget& target;
  const std::vector<std::string>& segments;
  const RunControl& control;
};

/// One API resource: its first path segment and segment count, where a
/// POST and a PUT or DELETE on it must run (work_kind), and its handler.
/// The one table both the router and work_kind read.
struct Route {
  std::string_view first;
  std::size_t segments;
  Work post;
  Work write;
  Response (*handle)(const RouteCall& call);
};

Response presets_item(const RouteCall& c) {
  const std::string& name = c.segments[1];
  if (is_read(c.request)) return handle_preset_get(c.request, c.context, name);
  if (c.request.method() == http::verb::put) return handle_preset_put(c.request, c.context, name);
  if (c.request.method() == http::verb::delete_) return handle_preset_delete(c.request, c.context, name);
  throw method_not_allowed("GET, HEAD, PUT, DELETE");
}

constexpr Work kIo = Work::io_thread;
constexpr Work kRun = Work::simulation;  // on the worker pool, with a slot

const Route kRoutes[] = {
    {"health", 1, kIo, kIo, [](const RouteCall& c) { return handle_health(c.request, c.context); }},
    {"robots", 1, kIo, kIo, [](const RouteCall& c) { return handle_robot_list(c.request, c.context); }},
    {"laws", 1, kIo, kIo, [](const RouteCall& c) { return handle_law_list(c.request, c.context); }},
    {"robots", 2, kIo, kIo, [](const RouteCall& c) { return handle_robot(c.request, c.context, c.segments[1]); }},
    // Forward kinematics of a few poses: microseconds each, a robot's URDF parsed once per request.
    {"robots", 3, Work::analysis, kIo,
     [](const RouteCall& c) { return handle_robot_joint_positions(c.request, c.context, c.segments[1], c.segments[2]); }},
    {"simulations", 1, kRun, kIo,
     [](const RouteCall& c) { return handle_simulation(c.request, c.context, c.target, c.control); }},
    {"comparisons", 1, kRun, kIo,
     [](const RouteCall& c) { return handle_comparison(c.request, c.context, c.target, c.control); }},
    {"sensitivity", 1, kRun, kIo, [](const RouteCall& c) { return handle_sensitivity(c.request, c.context, c.control); }},
    {"analysis", 1, Work::analysis, kIo,
     [](const RouteCall& c) { return handle_analysis(c.request, c.context, c.control); }},
    // A shaper's report takes milliseconds, like an analysis, and the page asks for one with every change.
    {"shapers", 1, Work::analysis, kIo, [](const RouteCall& c) { return handle_shapers(c.request, c.context); }},
    {"modal", 1, kIo, kIo, [](const RouteCall& c) { return handle_modal(c.request, c.context, c.target); }},
    {"presets", 1, kIo, kIo, [](const RouteCall& c) { return handle_preset_list(c.request, c.context); }},
    // Identification fits (a dynamic log is ~10^4 rows) run off the I/O threads, with a slot.
    {"identification", 2, kRun, kIo,
     [](const RouteCall& c) { return handle_identification(c.request, c.context, c.target, c.segments[1]); }},
    {"presets", 2, kIo, Work::preset_write, presets_item},
};

const Route* find_route(const std::vector<std::string>& segments) {
  if (segments.empty()) return nullptr;
  for (const Route& r : kRoutes) {
    if (r.segments == segments.size() && r.first == segments[0]) return &r;
  }
  return nullptr;
}

Response route_api(const Request& request, Context& context, const RequestTarget& target,
                   const std::vector<std::string>& segments, const RunControl& control) {
  const Route* route = find_route(segments);
  if (!route) throw HttpError(http::status::not_found, "no API resource at " + target.path);
  return route->handle(RouteCall{request, context, target, segments, control});
}

}  // namespace

Response json_response(const Request& request, const nlohmann::json& body, http::status status) {
  return text_response(request, body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json",
                       status);
}

Response text_response(const Request& request, std::string body, const std::string& content_type, http::status status) {
  Response response(status, request.version());
  response.set(http::field::content_type, content_type);
  response.set(http::field::cache_control, "no-store");
  response.body() = std::move(body);
  response.prepare_payload();
  return response;
}

Work work_kind(http::verb method, const RequestTarget& target) {
  const auto segments = api_segments(target.path);
  const Route* route = segments ? find_route(*segments) : nullptr;
  if (!route) return Work::io_thread;
  if (method == http::verb::post) return route->post;
  if (method == http::verb::put || method == http::verb::delete_) return route->write;
  return Work::io_thread;
}

Work work_kind(const Request& request) {
  const auto target = parse_request_target(to_std(request.target()));
  return target ? work_kind(request.method(), *target) : Work::io_thread;
}

const RunControl& unlimited_run() {
  static const RunControl never_stops;
  return never_stops;
}

Response handle_request(const Request& request, Context& context, const RunControl& control) {
  const auto target = parse_request_target(to_std(request.target()));
  if (!target) return problem_for(request, malformed_target_error(to_std(request.target())));
  return handle_request(request, *target, context, control);
}

Response handle_request(const Request& request, const RequestTarget& target, Context& context,
                        const RunControl& control) {
  const std::string instance(request.target());
  try {
    if (needs_token(target.path, context.settings) && !has_valid_token(request, target, context.settings)) {
      throw token_refusal();
    }
    if (const auto segments = api_segments(target.path)) return route_api(request, context, target, *segments, control);
    if (constexpr std::string_view kDocs = "/docs/"; target.path.starts_with(kDocs) && !context.settings.docs_dir.empty()) {
      Response response = serve_static_file(request, target.path.substr(kDocs.size() - 1), context.settings.docs_dir);
      // Shown by the browser as text, not offered as a download.
      if (response[http::field::content_type].starts_with("text/markdown")) {
        response.set(http::field::content_type, "text/plain; charset=utf-8");
      }
      return response;
    }
    const auto version = target.query.find("v");
    return serve_static_file(request, target.path, context.settings.web_dir,
                             version == target.query.end() ? std::string_view() : version->second);
  } catch (const HttpError& e) {
    return problem_for(request, e);
  } catch (const ValidationError& e) {
    return problem_response(http::status::unprocessable_entity, "the input failed validation", e.issues(), instance,
                            request.version());
  } catch (const RunsStopped& e) {
    // A sweep cut short answers nothing rather than part of its grid.
    const std::string budget = format_number(control.budget_s());
    return problem_response(http::status::service_unavailable,
                            std::string(e.what()) + "; ask for fewer values, laws or samples",
                            {{"(request)", "more than " + budget + " s of simulation",
                              "must finish within the request budget of " + budget +
                                  " s (flextune serve --request-budget)"}},
                            instance, request.version());
  } catch (const std::exception& e) {
    context.log->error("internal error on {}: {}", instance, e.what());
    return problem_response(http::status::internal_server_error, "internal error; the server log has the details", {},
                            instance, request.version());
  }
}

}  // namespace flextune::server
