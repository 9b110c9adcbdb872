// The message types every handler works with: a whole request and a whole
// response with string bodies (bodies are capped at kMaxRequestBodyBytes, so
// holding them in memory is fine).
#pragma once

#include <cstddef>
#include <string_view>

#include <boost/beast/http.hpp>

namespace flextune::server {

namespace http = boost::beast::http;

using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

/// Largest request body accepted (bytes): 1 MiB. Larger bodies get 413.
inline constexpr std::size_t kMaxRequestBodyBytes = 1u << 20;

/// The prefix of every API route.
inline constexpr const char* kApiPrefix = "/api/v1";

inline constexpr const char* kServerName = "FlexTune/0.1.0";

/// Beast 1.74's string_view is boost::string_view; this is the std one.
inline std::string_view to_std(boost::beast::string_view text) { return {text.data(), text.size()}; }

}  // namespace flextune::server
