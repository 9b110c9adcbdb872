// The parts of a request target: the decoded path and the query parameters.
// Both forms a server must accept (RFC 9112 section 3.2): origin-form
// ("/path?query") and absolute-form ("http://host:port/path?query", which
// clients send to proxies and some tools send to every server).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace flextune::server {

struct RequestTarget {
  std::string path;                          ///< percent-decoded, e.g. "/api/v1/presets/a"
  std::map<std::string, std::string> query;  ///< decoded; the last of repeated keys wins
  /// "host:port" of an absolute-form target, as sent; empty for origin-form.
  /// It replaces the Host field (RFC 9112 section 3.2.2, see host_check.hpp).
  std::string authority;
};

/// The authority of an absolute-form target ("http://127.0.0.1:8080/a" ->
/// "127.0.0.1:8080"; the scheme in any case), or nullopt for any other form.
/// An empty authority or one with userinfo ("user@host") is returned as it
/// is; parse_request_target refuses both.
std::optional<std::string_view> absolute_form_authority(std::string_view target);

/// Splits and percent-decodes a target ("+" is a space in the query only);
/// an absolute-form target gives the path and query of its origin-form
/// ("http://h:1" -> "/"). Returns nullopt for a malformed escape ("%4",
/// "%zz"), a decoded NUL, or an absolute-form target whose authority is
/// empty or carries userinfo (RFC 9110 section 4.2.4).
std::optional<RequestTarget> parse_request_target(std::string_view target);

/// How many times parse_request_target has run in this process: a session
/// parses each request's target once and hands the result to every check
/// and to the router (issue 14 point 4); the tests count with this.
long request_target_parses();

/// Decodes %XX escapes; nullopt on a malformed escape or a NUL byte.
std::optional<std::string> percent_decode(std::string_view text, bool plus_is_space);

}  // namespace flextune::server
