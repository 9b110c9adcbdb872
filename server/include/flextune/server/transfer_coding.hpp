// The framing of a request body by Transfer-Encoding (RFC 9112 section 6).
// This server decodes one transfer coding, chunked, applied once and last.
// Beast reads "chunked, identity" as a body of length 0 (or of its
// Content-Length), leaving the chunks to be read as the next request: a
// request a proxy in front frames differently could be smuggled in.
#pragma once

#include <optional>

#include "flextune/server/http.hpp"
#include "flextune/server/problem.hpp"

namespace flextune::server {

/// Why `request`'s Transfer-Encoding must be refused (the connection is then
/// closed, its framing unknown), or nullopt (no Transfer-Encoding, or exactly
/// "chunked"). 400 when chunked is not the final coding or comes twice
/// (RFC 9112 section 6.3), and for any Transfer-Encoding in HTTP/1.0 (section
/// 6.1); 501 for another coding before a final chunked (section 6.1: not
/// implemented here).
std::optional<HttpError> transfer_coding_refusal(const Request& request);

}  // namespace flextune::server
