#include "flextune/server/request_target.hpp"

#include <atomic>

namespace flextune::server {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// True when `target` begins with "http://", the scheme in any case (RFC 3986 section 3.1).
bool starts_with_http_scheme(std::string_view target) {
  constexpr std::string_view kScheme = "http://";
  if (target.size() < kScheme.size()) return false;
  for (std::size_t i = 0; i < kScheme.size(); ++i) {
    const char c = target[i];
    const char lower = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    if (lower != kScheme[i]) return false;
  }
  return true;
}

/// "/path?query" split and decoded.
std::optional<RequestTarget> parse_origin_form(std::string_view target) {
  RequestTarget parsed;
  const auto question = target.find('?');
  auto path = percent_decode(target.substr(0, question), false);
  if (!path) return std::nullopt;
  parsed.path = std::move(*path);
  if (question == std::string_view::npos) return parsed;
  std::string_view query = target.substr(question + 1);
  while (!query.empty()) {
    const auto amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    if (!pair.empty()) {
      const auto eq = pair.find('=');
      auto key = percent_decode(pair.substr(0, eq), true);
      auto value = percent_decode(eq == std::string_view::npos ? std::string_view{} : pair.substr(eq + 1), true);
      if (!key || !value) return std::nullopt;
      parsed.query[std::move(*key)] = std::move(*value);
    }
    if (amp == std::string_view::npos) break;
    query.remove_prefix(amp + 1);
  }
  return parsed;
}

}  // namespace

std::optional<std::string> percent_decode(std::string_view text, bool plus_is_space) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '%') {
      if (i + 2 >= text.size()) return std::nullopt;  // "%" or "%4" at the end
      const int hi = hex_value(text[i + 1]);
      const int lo = hex_value(text[i + 2]);
      if (hi < 0 || lo < 0) return std::nullopt;
      c = static_cast<char>(hi * 16 + lo);
      i += 2;
    } else if (c == '+' && plus_is_space) {
      c = ' ';
    }
    if (c == '\0') return std::nullopt;
    out.push_back(c);
  }
  return out;
}

std::optional<std::string_view> absolute_form_authority(std::string_view target) {
  if (!starts_with_http_scheme(target)) return std::nullopt;
  const std::string_view rest = target.substr(std::string_view("http://").size());
  return rest.substr(0, rest.find_first_of("/?#"));
}

namespace {
std::atomic<long> parses{0};
}  // namespace

long request_target_parses() { return parses.load(std::memory_order_relaxed); }

std::optional<RequestTarget> parse_request_target(std::string_view target) {
  parses.fetch_add(1, std::memory_order_relaxed);
  const auto authority = absolute_form_authority(target);
  if (!authority) return parse_origin_form(target);
  if (authority->empty() || authority->find('@') != std::string_view::npos) return std::nullopt;
  // What follows the authority is the origin-form; an empty path is "/".
  const std::string_view rest = target.substr(static_cast<std::size_t>(authority->data() + authority->size() - target.data()));
  auto parsed = rest.starts_with('/') ? parse_origin_form(rest) : parse_origin_form("/" + std::string(rest));
  if (parsed) parsed->authority = std::string(*authority);
  return parsed;
}

}  // namespace flextune::server
