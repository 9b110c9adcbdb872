#include "flextune/server/request_log.hpp"

#include <nlohmann/json.hpp>

namespace flextune::server {

void log_request(spdlog::logger& log, std::string_view method, std::string_view target, unsigned status,
                 std::size_t body_bytes, double duration_ms) {
  // The target is quoted and escaped as a JSON string: it comes from the client.
  const std::string quoted =
      nlohmann::json(std::string(target)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  log.info("method={} target={} status={} bytes={} duration_ms={:.3f}", method, quoted, status, body_bytes,
           duration_ms);
}

}  // namespace flextune::server
