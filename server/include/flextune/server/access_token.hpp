// Who may use the API when the server is reachable from other machines.
// Bound to a loopback address (the default) the server trusts its callers;
// any other --host needs an explicit --expose and then an access token, and
// with a token set every /api/... request must carry it:
//   Authorization: Bearer <token>
// A browser cannot set that header on a WebSocket, so the live endpoint
// (/api/v1/live) also takes it as the query parameter ?token=<token>.
// Static files of the page stay open: they hold no data.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "flextune/server/context.hpp"
#include "flextune/server/http.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_target.hpp"

namespace flextune::server {

/// Shortest token accepted (characters): a guessable token protects nothing.
inline constexpr std::size_t kMinTokenLength = 16;

/// True for 127.0.0.0/8 and ::1 (and "localhost"); false for anything else,
/// including 0.0.0.0, :: and text that is not an address.
bool is_loopback_host(const std::string& host);

/// Throws ValidationError unless the settings are safe to serve with: a host
/// beyond loopback needs `expose`, `expose` needs a token, and a token must
/// be at least kMinTokenLength printable ASCII characters without spaces.
void check_exposure(const ServerSettings& settings);

/// True when a token is set and `decoded_path` is under /api (the API and
/// the live endpoint); static files never need it.
bool needs_token(std::string_view decoded_path, const ServerSettings& settings);

/// True when the settings have no token, or when `request` carries it (the
/// header, or ?token= on the live endpoint). The comparison takes the same
/// time wherever the first wrong character is.
bool has_valid_token(const Request& request, const RequestTarget& target, const ServerSettings& settings);
/// The same, parsing the request's target (false when it is malformed and
/// the header does not carry the token).
bool has_valid_token(const Request& request, const ServerSettings& settings);

/// The 401 for a request without the token (WWW-Authenticate: Bearer).
HttpError token_refusal();

/// Equal strings, compared in time that depends on the length of `given` only.
bool constant_time_equal(std::string_view given, std::string_view expected);

}  // namespace flextune::server
