#include "flextune/server/preconditions.hpp"

namespace flextune::server {
namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

}  // namespace

Preconditions Preconditions::from_request(const Request& request) {
  Preconditions p;
  if (const auto it = request.find(http::field::if_match); it != request.end()) p.if_match = std::string(it->value());
  if (const auto it = request.find(http::field::if_none_match); it != request.end()) {
    p.if_none_match = std::string(it->value());
  }
  return p;
}

bool etag_list_matches(std::string_view header, const std::string& current_etag) {
  if (trim(header) == "*") return true;
  while (!header.empty()) {
    const auto comma = header.find(',');
    const std::string_view item = trim(header.substr(0, comma));
    // Strong comparison: a weak tag (W/"...") never matches.
    if (item == current_etag) return true;
    if (comma == std::string_view::npos) break;
    header.remove_prefix(comma + 1);
  }
  return false;
}

bool Preconditions::allow_change(const std::optional<std::string>& current_etag) const {
  if (if_match) {
    if (!current_etag || !etag_list_matches(*if_match, *current_etag)) return false;
  }
  if (if_none_match && current_etag && etag_list_matches(*if_none_match, *current_etag)) return false;
  return true;
}

}  // namespace flextune::server
