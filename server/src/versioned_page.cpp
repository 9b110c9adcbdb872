#include "flextune/server/versioned_page.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

#include "flextune/server/content_hash.hpp"
#include "flextune/server/static_files.hpp"

namespace flextune::server {
namespace {

namespace fs = std::filesystem;

/// Scripts and styles are small; a bigger file is left unversioned (bytes).
constexpr std::uintmax_t kMaxVersionedFileBytes = 16u << 20;

std::optional<std::string> file_bytes(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec) || fs::file_size(file, ec) > kMaxVersionedFileBytes || ec) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  if (!in) return std::nullopt;
  return std::move(content).str();
}

bool ends_with_any(std::string_view text, std::initializer_list<std::string_view> endings) {
  return std::any_of(endings.begin(), endings.end(), [&](std::string_view e) { return text.ends_with(e); });
}

bool is_module_name(std::string_view name) { return ends_with_any(name, {".js", ".mjs"}); }

/// Letters, digits and "._/-" only: such a path needs no escape in a URL,
/// in an HTML attribute or in a JSON string.
bool is_plain_url_path(std::string_view path) {
  return !path.empty() && std::all_of(path.begin(), path.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
           c == '/' || c == '-';
  });
}

/// The "?v=<version>" of each file one page names, by URL path: a module the
/// page preloads is also in its import map, and is read and hashed once.
class VersionQueries {
 public:
  explicit VersionQueries(const fs::path& web_root) : web_root_(web_root) {}

  /// "?v=<version>" of the file at `url_path` ("/js/a.js"), or nullopt when
  /// no file inside the root answers it.
  const std::optional<std::string>& of(const std::string& url_path) {
    const auto [it, added] = queries_.try_emplace(url_path);
    if (added) {
      const fs::path file = resolve_static_path(url_path, web_root_);
      const auto bytes = file.empty() ? std::nullopt : file_bytes(file);
      if (bytes) it->second = "?v=" + content_version(*bytes);
    }
    return it->second;
  }

 private:
  const fs::path& web_root_;
  std::map<std::string, std::optional<std::string>> queries_;
};

/// The URL path a reference of the page names, when it is a local script or
/// stylesheet ("js/a.js" in "/" -> "/js/a.js"); nullopt for anything else.
std::optional<std::string> local_asset_path(std::string_view reference, std::string_view page_url_dir) {
  // Plain paths only: no scheme ("data:", "https:"), query, fragment or escape.
  if (!is_plain_url_path(reference) || reference.starts_with("//")) return std::nullopt;
  if (!ends_with_any(reference, {".js", ".mjs", ".css"})) return std::nullopt;
  return reference.starts_with('/') ? std::string(reference) : std::string(page_url_dir) + std::string(reference);
}

/// Where the value of the next src="..." or href="..." attribute at or after
/// `from` starts, or npos.
std::size_t next_reference_value(std::string_view html, std::size_t from) {
  constexpr std::array<std::string_view, 2> kNames{"src", "href"};
  for (auto eq = html.find("=\"", from); eq != std::string_view::npos; eq = html.find("=\"", eq + 2)) {
    for (const std::string_view name : kNames) {
      if (eq < name.size() + 1 || html.substr(eq - name.size(), name.size()) != name) continue;
      const char before = html[eq - name.size() - 1];
      if (before == ' ' || before == '\n' || before == '\t' || before == '\r') return eq + 2;
    }
  }
  return std::string_view::npos;
}

std::string versioned_references(std::string_view html, VersionQueries& versions, std::string_view page_url_dir) {
  std::string out;
  out.reserve(html.size() + 4096);
  std::size_t copied = 0;
  for (auto start = next_reference_value(html, 0); start != std::string_view::npos;
       start = next_reference_value(html, start)) {
    const auto end = html.find('"', start);
    if (end == std::string_view::npos) break;
    const auto path = local_asset_path(html.substr(start, end - start), page_url_dir);
    if (const auto query = path ? versions.of(*path) : std::nullopt) {
      out.append(html.substr(copied, end - copied));
      out.append(*query);
      copied = end;
    }
    start = end;
  }
  out.append(html.substr(copied));
  return out;
}

/// Where the import map goes: before the first script or link (an import map
/// after a module has started loading is ignored), else before </head>.
std::size_t import_map_position(std::string_view html) {
  const std::size_t first = std::min(html.find("<script"), html.find("<link"));
  return first != std::string_view::npos ? first : html.find("</head>");
}

std::string import_map_of(const fs::path& web_root, VersionQueries& versions) {
  std::vector<std::string> urls;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(web_root, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (it->is_directory(ec)) {
      // The npm packages are loaded as classic scripts, never as modules.
      if (name == "node_modules" || name.starts_with('.')) it.disable_recursion_pending();
      continue;
    }
    if (!is_module_name(name)) continue;
    const std::string url = "/" + it->path().lexically_relative(web_root).generic_string();
    if (is_plain_url_path(url)) urls.push_back(url);
  }
  std::sort(urls.begin(), urls.end());
  std::string map = "{\"imports\": {";
  const char* separator = "\n";
  for (const std::string& url : urls) {
    const auto& query = versions.of(url);
    if (!query) continue;
    map += separator;
    map += "  \"" + url + "\": \"" + url + *query + "\"";
    separator = ",\n";
  }
  map += "\n}}";
  return map;
}

}  // namespace

std::string module_import_map(const fs::path& web_root) {
  VersionQueries versions(web_root);
  return import_map_of(web_root, versions);
}

std::string versioned_page(std::string_view html, const fs::path& web_root, std::string_view page_url_dir) {
  VersionQueries versions(web_root);
  std::string page = versioned_references(html, versions, page_url_dir);
  const std::size_t at = import_map_position(page);
  if (at == std::string::npos) return page;
  page.insert(at, "<script type=\"importmap\">" + import_map_of(web_root, versions) + "</script>\n  ");
  return page;
}

}  // namespace flextune::server
