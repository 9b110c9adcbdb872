// GET and HEAD of the files below the web root. The decoded path must not
// contain "..", NUL or a backslash, and the canonical file must lie inside
// the canonical root (a symlink cannot lead out). Responses carry the MIME
// type, an ETag and Cache-Control: no-cache (revalidate each time, cheap
// with If-None-Match -> 304), except a request whose "?v=" is the file's
// current content_version: "public, max-age=31536000, immutable". HTML
// pages are served versioned (versioned_page.hpp), so the browser keeps
// their scripts and styles without asking again until one changes.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "flextune/server/http.hpp"

namespace flextune::server {

/// `asked_version`: the request's "v" query parameter, empty when absent.
Response serve_static_file(const Request& request, const std::string& decoded_path,
                           const std::filesystem::path& web_root, std::string_view asked_version = {});

/// The file below `web_root` that `decoded_path` names, or empty when the path
/// is unsafe or leaves the root. "/" and "/dir/" name index.html.
std::filesystem::path resolve_static_path(const std::string& decoded_path, const std::filesystem::path& web_root);

}  // namespace flextune::server
