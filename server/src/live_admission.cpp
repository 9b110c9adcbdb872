#include "flextune/server/live_admission.hpp"

#include <algorithm>

#include <boost/beast/websocket/rfc6455.hpp>

#include "flextune/server/request_target.hpp"

namespace flextune::server {

namespace {

/// "http://127.0.0.1:8080" -> "127.0.0.1:8080"; empty when it has no scheme.
std::string_view origin_authority(std::string_view origin) {
  const auto scheme_end = origin.find("://");
  if (scheme_end == std::string_view::npos) return {};
  std::string_view authority = origin.substr(scheme_end + 3);
  return authority.substr(0, authority.find('/'));
}

}  // namespace

bool targets_live_endpoint(const RequestTarget& target) { return target.path == kLivePath; }

std::optional<HttpError> live_upgrade_refusal(const Request& request, const RequestTarget& target,
                                              const ServerSettings& settings) {
  if (!boost::beast::websocket::is_upgrade(request)) {
    HttpError error(http::status::upgrade_required, "the live endpoint speaks WebSocket only (see api/live-protocol.md)",
                    {{"Upgrade", std::string(to_std(request[http::field::upgrade])), "must be websocket"}});
    error.headers.emplace_back(http::field::upgrade, "websocket");
    return error;
  }
  const auto origin_field = request.find(http::field::origin);
  if (origin_field == request.end()) return std::nullopt;
  const std::string_view origin = to_std(origin_field->value());
  // An absolute-form target's authority replaces Host (RFC 9112 section 3.2.2).
  const std::string_view host = target.authority.empty() ? to_std(request[http::field::host]) : target.authority;
  const bool same_origin = !host.empty() && origin_authority(origin) == host;
  const bool listed = std::find(settings.allowed_origins.begin(), settings.allowed_origins.end(), origin) !=
                      settings.allowed_origins.end();
  if (same_origin || listed) return std::nullopt;
  return HttpError(http::status::forbidden, "a page from another origin may not open a live session",
                   {{"Origin", std::string(origin),
                     "must be this server's own origin (Host " + std::string(host) +
                         ") or one given with flextune serve --allow-origin"}});
}

}  // namespace flextune::server
