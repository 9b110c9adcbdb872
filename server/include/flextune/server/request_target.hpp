// The parts of a request target: the decoded path and the query parameters.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace flextune::server {

struct RequestTarget {
  std::string path;                          ///< percent-decoded, e.g. "/api/v1/presets/a"
  std::map<std::string, std::string> query;  ///< decoded; the last of repeated keys wins
};

/// Splits and percent-decodes a target ("+" is a space in the query only).
/// Returns nullopt for a malformed escape ("%4", "%zz") or a decoded NUL.
std::optional<RequestTarget> parse_request_target(std::string_view target);

/// Decodes %XX escapes; nullopt on a malformed escape or a NUL byte.
std::optional<std::string> percent_decode(std::string_view text, bool plus_is_space);

}  // namespace flextune::server
