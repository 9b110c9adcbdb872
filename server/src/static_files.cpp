#include "flextune/server/static_files.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "flextune/server/content_hash.hpp"
#include "flextune/server/mime_types.hpp"
#include "flextune/server/preconditions.hpp"
#include "flextune/server/problem.hpp"
#include "flextune/server/versioned_page.hpp"

namespace flextune::server {
namespace {

/// Static files are small; refuse to load anything bigger into memory (bytes).
constexpr std::uintmax_t kMaxStaticFileBytes = 16u << 20;

/// A URL whose version is its content's never changes: a year (the most
/// RFC 9111 advises) without revalidation, not even on reload.
constexpr const char* kImmutable = "public, max-age=31536000, immutable";
/// Anything else is revalidated on every use: the files change while
/// developing, and a 304 is cheap.
constexpr const char* kRevalidate = "no-cache";

bool is_html(const std::filesystem::path& file) {
  return mime_type_for(file.filename().string()).starts_with("text/html");
}

/// The URL path of the folder of a page ("/a/b.html" -> "/a/", "/" -> "/").
std::string url_folder(const std::string& decoded_path) { return decoded_path.substr(0, decoded_path.rfind('/') + 1); }

bool has_unsafe_parts(const std::string& path) {
  if (path.empty() || path.front() != '/') return true;
  if (path.find('\0') != std::string::npos || path.find('\\') != std::string::npos) return true;
  // Any ".." segment, even one that would stay inside the root.
  std::size_t start = 0;
  while (start <= path.size()) {
    const auto slash = path.find('/', start);
    const auto segment = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (segment == "..") return true;
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return false;
}

bool is_inside(const std::filesystem::path& file, const std::filesystem::path& root) {
  auto f = file.begin();
  for (auto r = root.begin(); r != root.end(); ++r, ++f) {
    if (r->empty()) continue;  // a trailing separator of the root
    if (f == file.end() || *f != *r) return false;
  }
  return f != file.end();
}

}  // namespace

std::filesystem::path resolve_static_path(const std::string& decoded_path, const std::filesystem::path& web_root) {
  if (has_unsafe_parts(decoded_path)) return {};
  std::string relative = decoded_path.substr(1);
  if (relative.empty() || relative.back() == '/') relative += "index.html";
  std::error_code ec;
  const std::filesystem::path root = std::filesystem::canonical(web_root, ec);
  if (ec) return {};
  const std::filesystem::path file = std::filesystem::weakly_canonical(root / relative, ec);
  if (ec || !is_inside(file, root)) return {};
  return file;
}

Response serve_static_file(const Request& request, const std::string& decoded_path,
                           const std::filesystem::path& web_root, std::string_view asked_version) {
  if (request.method() != http::verb::get && request.method() != http::verb::head) throw method_not_allowed("GET, HEAD");
  const std::filesystem::path file = resolve_static_path(decoded_path, web_root);
  std::error_code ec;
  if (file.empty() || !std::filesystem::is_regular_file(file, ec) ||
      std::filesystem::file_size(file, ec) > kMaxStaticFileBytes) {
    throw HttpError(http::status::not_found, "no file at " + decoded_path);
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  if (!in) throw HttpError(http::status::not_found, "cannot read " + decoded_path);

  // A page names its scripts and styles by version, and is itself never cached unrevalidated.
  std::string body = is_html(file) ? versioned_page(content.view(), web_root, url_folder(decoded_path)) : std::move(content).str();

  Response response(http::status::ok, request.version());
  const std::string etag = content_etag(body);
  response.set(http::field::etag, etag);
  const bool current_version = !asked_version.empty() && !is_html(file) && asked_version == content_version(body);
  response.set(http::field::cache_control, current_version ? kImmutable : kRevalidate);
  response.set("X-Content-Type-Options", "nosniff");
  if (const auto it = request.find(http::field::if_none_match);
      it != request.end() && etag_list_matches(to_std(it->value()), etag)) {
    response.result(http::status::not_modified);
    return response;
  }
  response.set(http::field::content_type, std::string(mime_type_for(file.filename().string())));
  response.body() = std::move(body);
  response.prepare_payload();
  return response;
}

}  // namespace flextune::server
