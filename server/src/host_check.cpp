#include "flextune/server/host_check.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

#include "flextune/server/request_target.hpp"

namespace flextune::server {

std::string host_name_of(std::string_view host) {
  std::string_view name = host;
  if (!name.empty() && name.front() == '[') {
    name = name.substr(0, name.find(']') == std::string_view::npos ? name.size() : name.find(']') + 1);
  } else {
    name = name.substr(0, name.find(':'));
  }
  std::string out(name);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

namespace {

/// "http://host:port" -> "host" (lower case); empty when it has no scheme.
std::string origin_host(std::string_view origin) {
  const auto scheme_end = origin.find("://");
  if (scheme_end == std::string_view::npos) return {};
  const std::string_view authority = origin.substr(scheme_end + 3);
  return host_name_of(authority.substr(0, authority.find('/')));
}

bool is_wildcard(std::string_view bound_host) { return bound_host == "0.0.0.0" || bound_host == "::" || bound_host.empty(); }

}  // namespace

std::optional<HttpError> host_refusal(const Request& request, const RequestTarget& target,
                                      const ServerSettings& settings) {
  const auto [first, last] = request.equal_range(http::field::host);
  const auto count = std::distance(first, last);
  if (count > 1 || (count == 0 && request.version() >= 11)) {
    return HttpError(http::status::bad_request, count == 0 ? "the request has no Host" : "the request has more than one Host",
                     {{"Host", std::to_string(count) + " fields", "must be exactly one (RFC 9112 section 3.2)"}});
  }
  // An absolute-form target names the host itself, and its authority
  // replaces Host (RFC 9112 section 3.2.2): that is the name to check.
  const bool absolute_form = !target.authority.empty();
  if (count == 0 && !absolute_form) return std::nullopt;  // HTTP/1.0 without Host
  const std::string_view value = absolute_form ? std::string_view(target.authority) : to_std(first->value());
  const std::string name = host_name_of(value);
  static constexpr std::array<std::string_view, 3> kLoopback{"127.0.0.1", "localhost", "[::1]"};
  if (std::find(kLoopback.begin(), kLoopback.end(), name) != kLoopback.end()) return std::nullopt;
  for (const std::string& origin : settings.allowed_origins) {
    if (origin_host(origin) == name) return std::nullopt;
  }
  if (settings.expose) {
    const std::string bound = host_name_of(settings.host.find(':') != std::string::npos && settings.host.front() != '['
                                               ? "[" + settings.host + "]" : settings.host);
    if (is_wildcard(settings.host) || bound == name) return std::nullopt;
  }
  return HttpError(http::status::misdirected_request, "this server does not serve the host the request names",
                   {{absolute_form ? "target" : "Host", std::string(value),
                     "must be 127.0.0.1, localhost or [::1] (any port), the host of an --allow-origin origin, or with "
                     "--expose the --host it is bound to"}});
}

std::optional<HttpError> host_refusal(const Request& request, const ServerSettings& settings) {
  const auto target = parse_request_target(to_std(request.target()));
  if (!target) return malformed_target_error(to_std(request.target()));
  return host_refusal(request, *target, settings);
}

}  // namespace flextune::server
