// Entity tags: a quoted hash of the exact bytes of a representation.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace flextune::server {

/// 64-bit FNV-1a of `bytes`. Not cryptographic: it detects changes, which is
/// all an ETag needs.
std::uint64_t fnv1a_64(std::string_view bytes);

/// The version of `bytes` in a URL ("?v=<version>"): 16 lower-case hex digits
/// of fnv1a_64, the same digits as content_etag without its quotes.
std::string content_version(std::string_view bytes);

/// A strong entity tag, quotes included: "\"<16 hex digits>\"".
std::string content_etag(std::string_view bytes);

}  // namespace flextune::server
