// What every fuzz target shares: a failure that libFuzzer records as a crash
// (with the reason on stderr), the check that no number about to be written
// as JSON is NaN or infinite, and the repository's robots loaded once.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "flextune/api/scenario_json.hpp"

namespace flextune::fuzz {

/// Prints `what` and aborts: libFuzzer saves the input as a crash.
[[noreturn]] void fail(const std::string& what);

/// Fails when a number anywhere in `document` is NaN or infinite. nlohmann
/// would silently write such a number as null, so this runs before dumping.
void require_finite(const nlohmann::json& document, std::string_view where);

/// Fails unless `value` is finite.
void require_finite(double value, std::string_view where);

/// The resolver of presets/robots, reading each robot file once (the fuzz
/// loop must not touch the disk on every input).
const api::RobotResolver& repository_robots();

/// The input as text (libFuzzer's bytes are not NUL-terminated).
inline std::string_view as_text(const unsigned char* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace flextune::fuzz
