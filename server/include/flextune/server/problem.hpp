// Errors as application/problem+json (RFC 9457): type, title, status,
// detail, instance, plus "errors", an array of {field, value, limit} taken
// from flextune::ValidationError so a client can point at the bad input.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flextune/errors.hpp"
#include "flextune/server/http.hpp"

namespace flextune::server {

/// Thrown by handlers for any answer other than success; the router turns it
/// into a problem response.
class HttpError : public std::runtime_error {
 public:
  HttpError(http::status status, std::string detail, std::vector<ValidationIssue> issues = {});

  [[nodiscard]] http::status status() const { return status_; }
  [[nodiscard]] const std::vector<ValidationIssue>& issues() const { return issues_; }
  /// Extra header fields for the response (Allow for 405, Retry-After for 429).
  std::vector<std::pair<http::field, std::string>> headers;

 private:
  http::status status_;
  std::vector<ValidationIssue> issues_;
};

/// A 405 naming the allowed methods in its Allow header ("GET, HEAD").
HttpError method_not_allowed(const std::string& allow);

/// The problem response for `status`; `instance` is the request target.
Response problem_response(http::status status, const std::string& detail, const std::vector<ValidationIssue>& issues,
                          const std::string& instance, unsigned http_version = 11);

/// The problem response for an HttpError answering `request` (its extra
/// header fields included).
Response problem_for(const Request& request, const HttpError& error);

/// The 400 for a request target that does not parse (parse_request_target).
HttpError malformed_target_error(std::string_view target);

/// The "type" URI of a status's problem ("urn:flextune:problem:validation-failed").
std::string problem_type(http::status status);

inline constexpr const char* kProblemContentType = "application/problem+json";

}  // namespace flextune::server
