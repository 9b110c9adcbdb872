// One structured line per request:
// method=GET target="/api/v1/health" status=200 bytes=57 duration_ms=0.412
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <spdlog/logger.h>

namespace flextune::server {

/// The target with the value of every `token` query parameter replaced by
/// REDACTED.
std::string redact_token(std::string_view target);

void log_request(spdlog::logger& log, std::string_view method, std::string_view target, unsigned status,
                 std::size_t body_bytes, double duration_ms);

}  // namespace flextune::server
