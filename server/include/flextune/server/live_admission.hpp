// Who may open a live session: the checks made on the HTTP upgrade request
// before it becomes a WebSocket (target, upgrade, Origin). Capacity is the
// server's live_slots, taken by the HTTP session.
#pragma once

#include <optional>
#include <string_view>

#include "flextune/server/context.hpp"
#include "flextune/server/http.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_target.hpp"

namespace flextune::server {

/// The live endpoint's path (below kApiPrefix).
inline constexpr std::string_view kLivePath = "/api/v1/live";

/// True when the request's path (query ignored) is the live endpoint.
bool targets_live_endpoint(const RequestTarget& target);

/// Nothing when `request` may become a live session; otherwise the refusal:
/// 426 for a plain HTTP request, 403 for a foreign Origin. A browser's
/// Origin must be the page's own (its host:port equal to the Host header)
/// or listed in settings.allowed_origins; a client without Origin (a
/// script) is accepted.
std::optional<HttpError> live_upgrade_refusal(const Request& request, const RequestTarget& target,
                                              const ServerSettings& settings);

}  // namespace flextune::server
