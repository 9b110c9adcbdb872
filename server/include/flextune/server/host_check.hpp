// The Host a request names must be this server's (RFC 9112 section 3.2):
// a page whose domain an attacker re-points at 127.0.0.1 (DNS rebinding) is
// same-origin for the browser and would otherwise drive the whole API and
// pass the live endpoint's Origin check, which compares Origin with Host.
#pragma once

#include <optional>
#include <string_view>

#include "flextune/server/context.hpp"
#include "flextune/server/http.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/request_target.hpp"

namespace flextune::server {

/// The host name of a Host value, lower case, without the port:
/// "LocalHost:8080" -> "localhost", "[::1]:80" -> "[::1]".
std::string host_name_of(std::string_view host);

/// Why `request` must be refused for its Host, or nullopt. HTTP/1.1 needs
/// exactly one Host (400 otherwise; HTTP/1.0 may have none). Its name must
/// be 127.0.0.1, localhost or [::1] (any port), the host of an
/// --allow-origin origin, or, with --expose, the --host the server is
/// bound to (any name when bound to every address: the token guards it
/// then); 421 Misdirected Request otherwise. For an absolute-form target
/// ("http://host:port/path") the target's host is checked instead of Host's
/// (RFC 9112 section 3.2.2), Host itself still counted.
std::optional<HttpError> host_refusal(const Request& request, const RequestTarget& target,
                                      const ServerSettings& settings);
/// The same, parsing the request's target (400 when it is malformed).
std::optional<HttpError> host_refusal(const Request& request, const ServerSettings& settings);

}  // namespace flextune::server
