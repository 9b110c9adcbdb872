#include "flextune/server/access_token.hpp"

#include <boost/asio/ip/address.hpp>

#include "flextune/errors.hpp"
#include "flextune/server/request_target.hpp"

namespace flextune::server {
namespace {

/// The path of the WebSocket endpoint, the one place a query token is read.
constexpr std::string_view kLiveEndpoint = "/api/v1/live";
constexpr std::string_view kBearer = "Bearer ";

bool is_api_path(std::string_view path) {
  const std::string_view prefix = kApiPrefix;
  return path.substr(0, prefix.size()) == prefix && (path.size() == prefix.size() || path[prefix.size()] == '/');
}

bool is_token_character(char c) { return c > ' ' && c < 0x7f; }

}  // namespace

bool is_loopback_host(const std::string& host) {
  if (host == "localhost") return true;
  boost::system::error_code ec;
  const auto address = boost::asio::ip::make_address(host, ec);
  return !ec && address.is_loopback();
}

void check_exposure(const ServerSettings& settings) {
  IssueCollector issues;
  if (!settings.expose && !is_loopback_host(settings.host)) {
    issues.add("--host", settings.host,
               "must be a loopback address (127.0.0.1, ::1) unless --expose is given, which then needs --token");
  }
  if (settings.expose && settings.access_token.empty()) {
    issues.add("--token", "(absent)", "is required with --expose (or set FLEXTUNE_TOKEN)");
  }
  const std::string& token = settings.access_token;
  if (!token.empty()) {
    bool printable = true;
    for (const char c : token) printable = printable && is_token_character(c);
    // Never echo the token itself into a message or a log.
    if (token.size() < kMinTokenLength || !printable) {
      issues.add("--token", "(" + std::to_string(token.size()) + " characters)",
                 "must be at least " + std::to_string(kMinTokenLength) +
                     " printable ASCII characters without spaces");
    }
  }
  issues.throw_if_any();
}

bool needs_token(std::string_view decoded_path, const ServerSettings& settings) {
  return !settings.access_token.empty() && is_api_path(decoded_path);
}

bool constant_time_equal(std::string_view given, std::string_view expected) {
  // Every character of `given` is compared (against `expected` repeated), so
  // the time says nothing about where the first difference is.
  unsigned difference = given.size() == expected.size() ? 0u : 1u;
  if (expected.empty()) return given.empty();
  for (std::size_t i = 0; i < given.size(); ++i) {
    difference |= static_cast<unsigned char>(given[i]) ^ static_cast<unsigned char>(expected[i % expected.size()]);
  }
  return difference == 0;
}

namespace {

bool header_carries_token(const Request& request, const ServerSettings& settings) {
  const auto it = request.find(http::field::authorization);
  if (it == request.end()) return false;
  const std::string_view value = to_std(it->value());
  return value.substr(0, kBearer.size()) == kBearer &&
         constant_time_equal(value.substr(kBearer.size()), settings.access_token);
}

}  // namespace

bool has_valid_token(const Request& request, const RequestTarget& target, const ServerSettings& settings) {
  if (settings.access_token.empty() || header_carries_token(request, settings)) return true;
  if (target.path != kLiveEndpoint) return false;
  const auto token = target.query.find("token");
  return token != target.query.end() && constant_time_equal(token->second, settings.access_token);
}

bool has_valid_token(const Request& request, const ServerSettings& settings) {
  if (settings.access_token.empty() || header_carries_token(request, settings)) return true;
  const auto target = parse_request_target(to_std(request.target()));
  return target && has_valid_token(request, *target, settings);
}

HttpError token_refusal() {
  HttpError error(http::status::unauthorized, "this server requires an access token",
                  {{"Authorization", "(absent or wrong)", "must be \"Bearer <token>\" with the token given to flextune serve"}});
  error.headers.emplace_back(http::field::www_authenticate, "Bearer");
  return error;
}

}  // namespace flextune::server
