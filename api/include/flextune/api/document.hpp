// JSON documents as they arrive from files or the network: parsing with
// syntax errors reported as ValidationError, and the size limits every
// document must meet before it is interpreted (a defence for the server:
// nothing downstream walks an unbounded tree).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace flextune::api {

/// Containers may be nested this deep; the document itself is level 1.
inline constexpr int kMaxDocumentDepth = 32;
/// Longest array anywhere in a document (elements).
inline constexpr std::size_t kMaxArrayLength = 10000;
/// Largest file `read_json_file` accepts (bytes).
inline constexpr std::uintmax_t kMaxDocumentBytes = 4u << 20;

/// Field name used for issues about the document as a whole.
inline constexpr std::string_view kDocumentField = "(document)";

/// The limits of the two issues that make a text not a JSON document this
/// project reads (the server answers them 400, other issues 422).
inline constexpr std::string_view kInvalidJson = "must be valid JSON";
inline constexpr std::string_view kRepeatedKey = "must not repeat a key (RFC 8259 section 4: the second would silently replace the first)";

/// Parses JSON text and checks the document limits. A syntax error throws
/// ValidationError(field, "byte N (line L, column C): <parser message>",
/// kInvalidJson); an object with a repeated key throws
/// ValidationError(<path of the key>, key, kRepeatedKey); a number beyond
/// a double throws ValidationError(<its path>, text, "must be a finite
/// number"). A path is inside `field` unless `field` is a placeholder such
/// as "(body)".
nlohmann::json parse_json_document(std::string_view text, const std::string& field = std::string(kDocumentField));

/// Reads and parses a file (at most kMaxDocumentBytes); a file that cannot be
/// read throws ValidationError(field, path, "cannot be read: <reason>").
nlohmann::json read_json_file(const std::filesystem::path& path,
                              const std::string& field = std::string(kDocumentField));

/// Throws ValidationError naming the first container nested deeper than
/// kMaxDocumentDepth or the first array longer than kMaxArrayLength.
void check_document_limits(const nlohmann::json& document);

}  // namespace flextune::api
