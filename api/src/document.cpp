#include "flextune/api/document.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "flextune/errors.hpp"
#include "json_reader.hpp"

namespace flextune::api {
namespace {

using detail::json;

/// nlohmann writes "[json.exception.parse_error.101] parse error at line 1,
/// column 17: <what>"; keep the position and the explanation.
std::string parse_error_text(const json::parse_error& e) {
  std::string what = e.what();
  const auto bracket = what.find("] ");
  if (bracket != std::string::npos) what.erase(0, bracket + 2);
  const std::string prefix = "parse error at ";
  std::string position, message = what;
  if (what.compare(0, prefix.size(), prefix) == 0) {
    const auto colon = what.find(": ");
    if (colon != std::string::npos) {
      position = what.substr(prefix.size(), colon - prefix.size());
      message = what.substr(colon + 2);
    }
  }
  std::string text = "byte " + std::to_string(e.byte);
  if (!position.empty()) text += " (" + position + ")";
  return text + ": " + message;
}

/// Follows a document with nlohmann's SAX interface to learn where a number
/// overflows: nlohmann 3.11 rejects 1e400 with out_of_range.406 instead of
/// storing inf, and says neither where nor in which field.
class OverflowLocator final : public nlohmann::json_sax<json> {
 public:
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    value();
    frames_.push_back({false, 0, {}});
    return true;
  }
  bool key(string_t& k) override {
    frames_.back().key = k;
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    value();
    frames_.push_back({true, 0, {}});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return true;
  }
  bool parse_error(std::size_t, const std::string& last_token, const nlohmann::detail::exception&) override {
    token_ = last_token;
    // The failing value was not announced: in an array it is the next element.
    path_.clear();
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      const bool last = i + 1 == frames_.size();
      if (f.array) {
        path_ = detail::index_path(path_, last ? f.elements : f.elements - 1);
      } else {
        path_ = detail::child_path(path_, f.key);
      }
    }
    return false;
  }

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& token() const { return token_; }

 private:
  struct Frame {
    bool array;
    std::size_t elements;  // values seen so far (arrays)
    std::string key;       // the current key (objects)
  };
  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().elements;
    return true;
  }
  std::vector<Frame> frames_;
  std::string path_, token_;
};

/// Depth-first walk that stops at the first violation; recursion depth is
/// bounded by kMaxDocumentDepth because deeper containers are not entered.
void check_limits(const json& value, int depth, const std::string& path) {
  if (!value.is_structured()) return;
  const int level = depth + 1;
  const std::string field = path.empty() ? std::string(kDocumentField) : path;
  if (level > kMaxDocumentDepth) {
    throw ValidationError(field, "nested " + std::to_string(level) + " levels deep",
                          "must be nested at most " + std::to_string(kMaxDocumentDepth) + " levels deep");
  }
  if (value.is_array()) {
    if (value.size() > kMaxArrayLength) {
      throw ValidationError(field, std::to_string(value.size()) + " elements",
                            "must have at most " + std::to_string(kMaxArrayLength) + " elements");
    }
    for (std::size_t i = 0; i < value.size(); ++i) check_limits(value[i], level, detail::index_path(path, i));
  } else {
    for (const auto& [key, member] : value.items()) check_limits(member, level, detail::child_path(path, key));
  }
}

}  // namespace

void check_document_limits(const json& document) { check_limits(document, 0, ""); }

json parse_json_document(std::string_view text, const std::string& field) {
  json document;
  try {
    document = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw ValidationError(field, parse_error_text(e), "must be valid JSON");
  } catch (const json::out_of_range&) {
    OverflowLocator locator;
    (void)json::sax_parse(text.begin(), text.end(), &locator);
    std::string where = locator.path();
    if (field != kDocumentField) where = where.empty() ? field : field + "." + where;
    if (where.empty()) where = field;
    throw ValidationError(where, detail::truncate_text(locator.token()), "must be a finite number");
  }
  check_document_limits(document);
  return document;
}

json read_json_file(const std::filesystem::path& path, const std::string& field) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw ValidationError(field, path.string(), "cannot be read: " + ec.message());
  if (size > kMaxDocumentBytes) {
    throw ValidationError(field, path.string() + " (" + std::to_string(size) + " bytes)",
                          "must be at most " + std::to_string(kMaxDocumentBytes) + " bytes");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ValidationError(field, path.string(), std::string("cannot be read: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_json_document(text.str(), field);
}

}  // namespace flextune::api
