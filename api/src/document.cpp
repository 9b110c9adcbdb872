#include "flextune/api/document.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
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

/// Follows a document with nlohmann's SAX interface, knowing the path of
/// the value being read. It finds two things json::parse does not say:
/// where a number overflows (nlohmann 3.11 rejects 1e400 with
/// out_of_range.406 instead of storing inf, and says neither where nor in
/// which field), and the first repeated key of an object (nlohmann keeps
/// the last silently).
class DocumentWalker final : public nlohmann::json_sax<json> {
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
    frames_.push_back({false, 0, {}, {}});
    return true;
  }
  bool key(string_t& k) override {
    Frame& object = frames_.back();
    if (!object.keys.insert(k).second) {
      repeated_key_ = true;
      token_ = k;
      path_ = detail::child_path(path_through(frames_.size() - 1), k);
      return false;
    }
    object.key = k;
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    value();
    frames_.push_back({true, 0, {}, {}});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return true;
  }
  bool parse_error(std::size_t, const std::string& last_token, const nlohmann::detail::exception&) override {
    token_ = last_token;
    path_ = path_through(frames_.size());
    return false;
  }

  /// The path of the failing value (a parse error) or of the repeated key.
  [[nodiscard]] const std::string& path() const { return path_; }
  /// The failing token, or the repeated key.
  [[nodiscard]] const std::string& token() const { return token_; }
  [[nodiscard]] bool repeated_key() const { return repeated_key_; }

 private:
  struct Frame {
    bool array;
    std::size_t elements;        // values seen so far (arrays)
    std::string key;             // the current key (objects)
    std::set<std::string> keys;  // the keys seen so far (objects)
  };
  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().elements;
    return true;
  }
  /// The path through the first `n` containers. The value that failed to
  /// parse was not announced: in the innermost array it is the next element.
  [[nodiscard]] std::string path_through(std::size_t n) const {
    std::string path;
    for (std::size_t i = 0; i < n; ++i) {
      const Frame& f = frames_[i];
      const bool innermost = i + 1 == frames_.size();
      path = f.array ? detail::index_path(path, innermost ? f.elements : f.elements - 1) : detail::child_path(path, f.key);
    }
    return path;
  }
  std::vector<Frame> frames_;
  std::string path_, token_;
  bool repeated_key_ = false;
};

/// `path` inside the document read as `field`: a placeholder such as
/// "(body)" adds nothing (an issue names "duration_s", not "(body).duration_s").
std::string field_path(const std::string& field, const std::string& path) {
  if (path.empty()) return field;
  if (field == kDocumentField || field.starts_with("(")) return path;
  return field + "." + path;
}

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
    throw ValidationError(field, parse_error_text(e), std::string(kInvalidJson));
  } catch (const json::out_of_range&) {
    DocumentWalker walker;
    (void)json::sax_parse(text.begin(), text.end(), &walker);
    throw ValidationError(field_path(field, walker.path()), detail::truncate_text(walker.token()), "must be a finite number");
  }
  // A second, cheap pass for what json::parse accepts silently: a repeated key.
  DocumentWalker walker;
  (void)json::sax_parse(text.begin(), text.end(), &walker);
  if (walker.repeated_key()) {
    throw ValidationError(field_path(field, walker.path()), detail::truncate_text(walker.token()), std::string(kRepeatedKey));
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
