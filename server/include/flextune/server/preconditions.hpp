// Conditional requests (RFC 9110 section 13): If-Match and If-None-Match
// against the current entity tag of a resource, with strong comparison.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "flextune/server/http.hpp"

namespace flextune::server {

struct Preconditions {
  std::optional<std::string> if_match;       ///< raw header value
  std::optional<std::string> if_none_match;  ///< raw header value

  static Preconditions from_request(const Request& request);

  /// True when a request with these headers may change a resource whose
  /// current tag is `current_etag` (nullopt: the resource does not exist).
  [[nodiscard]] bool allow_change(const std::optional<std::string>& current_etag) const;
};

/// True when `current_etag` is in the comma-separated list `header` or the
/// header is "*" (any current representation).
bool etag_list_matches(std::string_view header, const std::string& current_etag);

}  // namespace flextune::server
