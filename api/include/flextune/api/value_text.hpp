// How a bad value is shown in an error: as JSON text, cut to a bounded
// length on a UTF-8 character boundary, so that a hostile value cannot blow
// up a message and the message itself stays valid UTF-8 (nlohmann refuses to
// dump a string cut inside a character). Used by the api's readers, the live
// protocol and the identification CSV reader.
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace flextune::api {

/// Longest value text in a message (bytes); longer texts end in "...".
inline constexpr std::size_t kMaxValueText = 60;

/// `text` cut to at most kMaxValueText bytes, the cut marked with "..." and
/// never inside a UTF-8 sequence.
std::string truncate_text(std::string text);

/// The value as compact JSON text, truncated. Non-finite numbers (1e400
/// parses as inf) are spelled "inf", "-inf", "NaN": JSON would print null.
/// Invalid UTF-8 in a string built in code is replaced, never thrown on.
std::string json_text(const nlohmann::json& value);

}  // namespace flextune::api
