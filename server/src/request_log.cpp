#include "flextune/server/request_log.hpp"

#include <nlohmann/json.hpp>

namespace flextune::server {

std::string redact_token(std::string_view target) {
  // The live endpoint takes the access token as ?token= (browsers cannot
  // set headers on a WebSocket); a log must not keep it.
  std::string text(target);
  const auto query = text.find('?');
  if (query == std::string::npos) return text;
  for (std::size_t at = text.find("token=", query); at != std::string::npos; at = text.find("token=", at + 1)) {
    const char before = text[at - 1];
    if (before != '?' && before != '&') continue;
    const std::size_t value = at + 6;
    const std::size_t end = text.find('&', value);
    text.replace(value, (end == std::string::npos ? text.size() : end) - value, "REDACTED");
  }
  return text;
}

void log_request(spdlog::logger& log, std::string_view method, std::string_view target, unsigned status,
                 std::size_t body_bytes, double duration_ms) {
  // The target is quoted and escaped as a JSON string: it comes from the client.
  const std::string quoted =
      nlohmann::json(redact_token(target)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  log.info("method={} target={} status={} bytes={} duration_ms={:.3f}", method, quoted, status, body_bytes,
           duration_ms);
}

}  // namespace flextune::server
