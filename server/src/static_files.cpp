#include "flextune/server/static_files.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "flextune/server/content_hash.hpp"
#include "flextune/server/mime_types.hpp"
#include "flextune/server/preconditions.hpp"
#include "flextune/server/problem.hpp"

namespace flextune::server {
namespace {

/// Static files are small; refuse to load anything bigger into memory (bytes).
constexpr std::uintmax_t kMaxStaticFileBytes = 16u << 20;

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
                           const std::filesystem::path& web_root) {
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

  Response response(http::status::ok, request.version());
  const std::string etag = content_etag(content.view());
  response.set(http::field::etag, etag);
  // Revalidate on every use: the files change while developing, and a 304 is cheap.
  response.set(http::field::cache_control, "no-cache");
  response.set("X-Content-Type-Options", "nosniff");
  if (const auto it = request.find(http::field::if_none_match);
      it != request.end() && etag_list_matches(to_std(it->value()), etag)) {
    response.result(http::status::not_modified);
    return response;
  }
  response.set(http::field::content_type, std::string(mime_type_for(file.filename().string())));
  response.body() = std::move(content).str();
  response.prepare_payload();
  return response;
}

}  // namespace flextune::server
