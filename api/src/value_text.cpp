#include "flextune/api/value_text.hpp"

#include <cmath>

#include "flextune/errors.hpp"

namespace flextune::api {

std::string truncate_text(std::string text) {
  if (text.size() > kMaxValueText) {
    text.resize(kMaxValueText - 3);
    // Do not leave half a UTF-8 sequence before the ellipsis.
    while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80) text.pop_back();
    if (!text.empty() && (static_cast<unsigned char>(text.back()) & 0x80) != 0) text.pop_back();
    text += "...";
  }
  return text;
}

std::string json_text(const nlohmann::json& value) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) return format_number(value.get<double>());
  return truncate_text(value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

}  // namespace flextune::api
