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

Response route_api(const Request& request, Context& context, const RequestTarget& target,
                   const std::vector<std::string>& s, const RunControl& control) {
  if (s.size() == 1 && s[0] == "health") return handle_health(request, context);
  if (s.size() == 1 && s[0] == "robots") return handle_robot_list(request, context);
  if (s.size() == 2 && s[0] == "robots") return handle_robot(request, context, s[1]);
  if (s.size() == 1 && s[0] == "simulations") return handle_simulation(request, context, target, control);
  if (s.size() == 1 && s[0] == "comparisons") return handle_comparison(request, context, target, control);
  if (s.size() == 1 && s[0] == "sensitivity") return handle_sensitivity(request, context, control);
  if (s.size() == 1 && s[0] == "analysis") return handle_analysis(request, context, control);
  if (s.size() == 1 && s[0] == "modal") return handle_modal(request, context, target);
  if (s.size() == 1 && s[0] == "presets") return handle_preset_list(request, context);
  if (s.size() == 2 && s[0] == "identification") return handle_identification(request, context, target, s[1]);
  if (s.size() == 2 && s[0] == "presets") {
    if (is_read(request)) return handle_preset_get(request, context, s[1]);
    if (request.method() == http::verb::put) return handle_preset_put(request, context, s[1]);
    if (request.method() == http::verb::delete_) return handle_preset_delete(request, context, s[1]);
    throw method_not_allowed("GET, HEAD, PUT, DELETE");
  }
  throw HttpError(http::status::not_found, "no API resource at " + target.path);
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

Work work_kind(const Request& request) {
  const auto target = parse_request_target(to_std(request.target()));
  if (!target) return Work::io_thread;
  const auto segments = api_segments(target->path);
  if (!segments || segments->empty()) return Work::io_thread;
  const std::string& first = (*segments)[0];
  const bool post = request.method() == http::verb::post;
  if (post && segments->size() == 1 && (first == "simulations" || first == "comparisons" || first == "sensitivity" ||
                                        first == "analysis")) {
    return Work::simulation;
  }
  // Identification fits (a dynamic log is ~10^4 rows) run off the I/O threads, with a slot.
  if (post && segments->size() == 2 && first == "identification") return Work::simulation;
  const bool changes = request.method() == http::verb::put || request.method() == http::verb::delete_;
  if (changes && first == "presets") return Work::preset_write;
  return Work::io_thread;
}

const RunControl& unlimited_run() {
  static const RunControl never_stops;
  return never_stops;
}

Response handle_request(const Request& request, Context& context, const RunControl& control) {
  const std::string instance(request.target());
  try {
    const auto target = parse_request_target(to_std(request.target()));
    if (!target) {
      throw HttpError(http::status::bad_request, "malformed request target",
                      {{"target", instance, "must be percent-encoded without %00"}});
    }
    if (needs_token(target->path, context.settings) && !has_valid_token(request, context.settings)) {
      throw token_refusal();
    }
    if (const auto segments = api_segments(target->path)) return route_api(request, context, *target, *segments, control);
    if (constexpr std::string_view kDocs = "/docs/"; target->path.starts_with(kDocs) && !context.settings.docs_dir.empty()) {
      Response response = serve_static_file(request, target->path.substr(kDocs.size() - 1), context.settings.docs_dir);
      // Shown by the browser as text, not offered as a download.
      if (response[http::field::content_type].starts_with("text/markdown")) {
        response.set(http::field::content_type, "text/plain; charset=utf-8");
      }
      return response;
    }
    return serve_static_file(request, target->path, context.settings.web_dir);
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
