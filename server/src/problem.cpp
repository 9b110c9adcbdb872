#include "flextune/server/problem.hpp"

#include <nlohmann/json.hpp>

namespace flextune::server {

HttpError::HttpError(http::status status, std::string detail, std::vector<ValidationIssue> issues)
    : std::runtime_error(std::move(detail)), status_(status), issues_(std::move(issues)) {}

HttpError method_not_allowed(const std::string& allow) {
  HttpError error(http::status::method_not_allowed, "this resource allows only " + allow);
  error.headers.emplace_back(http::field::allow, allow);
  return error;
}

std::string problem_type(http::status status) {
  switch (status) {
    case http::status::bad_request: return "urn:flextune:problem:bad-request";
    case http::status::forbidden: return "urn:flextune:problem:forbidden";
    case http::status::not_found: return "urn:flextune:problem:not-found";
    case http::status::method_not_allowed: return "urn:flextune:problem:method-not-allowed";
    case http::status::misdirected_request: return "urn:flextune:problem:misdirected-request";
    case http::status::conflict: return "urn:flextune:problem:conflict";
    case http::status::precondition_failed: return "urn:flextune:problem:precondition-failed";
    case http::status::payload_too_large: return "urn:flextune:problem:body-too-large";
    case http::status::unsupported_media_type: return "urn:flextune:problem:unsupported-media-type";
    case http::status::unprocessable_entity: return "urn:flextune:problem:validation-failed";
    case http::status::upgrade_required: return "urn:flextune:problem:upgrade-required";
    case http::status::too_many_requests: return "urn:flextune:problem:too-many-simulations";
    case http::status::service_unavailable: return "urn:flextune:problem:unavailable";
    case http::status::not_implemented: return "urn:flextune:problem:not-implemented";
    default: return "urn:flextune:problem:internal-error";
  }
}

Response problem_response(http::status status, const std::string& detail, const std::vector<ValidationIssue>& issues,
                          const std::string& instance, unsigned http_version) {
  nlohmann::json errors = nlohmann::json::array();
  for (const auto& issue : issues) {
    errors.push_back({{"field", issue.field}, {"value", issue.value}, {"limit", issue.limit}});
  }
  const nlohmann::json body = {
      {"type", problem_type(status)},
      {"title", std::string(http::obsolete_reason(status))},
      {"status", static_cast<unsigned>(status)},
      {"detail", detail},
      {"instance", instance},
      {"errors", std::move(errors)},
  };
  Response response(status, http_version);
  response.set(http::field::content_type, kProblemContentType);
  response.set(http::field::cache_control, "no-store");
  // Replacement of invalid UTF-8 keeps a hostile value from throwing here.
  response.body() = body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  response.prepare_payload();
  return response;
}

Response problem_for(const Request& request, const HttpError& error) {
  Response response = problem_response(error.status(), error.what(), error.issues(), std::string(request.target()),
                                       request.version());
  for (const auto& [field, value] : error.headers) response.set(field, value);
  return response;
}

HttpError malformed_target_error(std::string_view target) {
  return HttpError(http::status::bad_request, "malformed request target",
                   {{"target", std::string(target), "must be percent-encoded without %00"}});
}

}  // namespace flextune::server
