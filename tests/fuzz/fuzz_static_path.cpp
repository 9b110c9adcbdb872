// Request targets of GET and HEAD: parse_request_target, the router and the
// static files (resolve_static_path, serve_static_file). The web root is a
// temporary folder holding a page, a sub-folder, a symlink that stays inside
// and one that leads to a sibling "secret" folder. Whatever the target, the
// resolved file is inside the root and never under the secret folder, the
// secret's bytes are never served (in a 200), and the router never answers
// 500.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "flextune/server/context.hpp"
#include "flextune/server/request_target.hpp"
#include "flextune/server/router.hpp"
#include "flextune/server/static_files.hpp"
#include "fuzz_support.hpp"

namespace flextune::fuzz {
namespace {

namespace fs = std::filesystem;
using server::http::status;

constexpr const char* kSecret = "flextune-fuzz-secret-bytes";

/// The temporary tree (removed at exit): <base>/root (the web root) and <base>/secret.
struct WebTree {
  fs::path base;
  fs::path root;
  fs::path secret;

  WebTree() {
    base = fs::temp_directory_path() / ("flextune-fuzz-static-" + std::to_string(::getpid()));
    root = base / "root";
    secret = base / "secret";
    fs::create_directories(root / "sub");
    fs::create_directories(secret);
    std::ofstream(root / "index.html") << "<!doctype html><title>index</title>\n";
    std::ofstream(root / "app.js") << "export const x = 1;\n";
    std::ofstream(root / "sub" / "index.html") << "<p>sub</p>\n";
    std::ofstream(root / "sub" / "style.css") << "p { color: red }\n";
    std::ofstream(secret / "key.txt") << kSecret;
    fs::create_directory_symlink("sub", root / "inside");
    fs::create_directory_symlink(secret, root / "leak");
    fs::create_symlink(secret / "key.txt", root / "key.txt");
    root = fs::canonical(root);
    secret = fs::canonical(secret);
  }
  ~WebTree() {
    std::error_code ec;
    fs::remove_all(base, ec);
  }
};

const WebTree& tree() {
  static const WebTree web;
  return web;
}

server::Context& server_context() {
  static server::Context context = [] {
    server::ServerSettings settings;
    settings.presets_dir = FLEXTUNE_PRESET_DIR;
    settings.web_dir = tree().root;
    settings.log_requests = false;
    return server::Context(settings);
  }();
  return context;
}

/// Component-wise: `file` is `dir` or below it.
bool is_under(const fs::path& file, const fs::path& dir) {
  auto f = file.begin();
  for (auto d = dir.begin(); d != dir.end(); ++d, ++f) {
    if (d->empty()) continue;
    if (f == file.end() || *f != *d) return false;
  }
  return true;
}

void check_resolution(const std::string& decoded_path) {
  const fs::path file = server::resolve_static_path(decoded_path, tree().root);
  if (file.empty()) return;
  if (!is_under(file, tree().root) || file == tree().root) fail("resolved outside the root: " + file.string());
  if (is_under(file, tree().secret)) fail("resolved into the secret folder: " + file.string());
  std::error_code ec;
  if (fs::exists(file, ec) && is_under(fs::canonical(file, ec), tree().secret)) {
    fail("resolved to a file whose canonical path is secret: " + file.string());
  }
}

void check_request(server::http::verb method, std::string_view target) {
  server::Request request(method, std::string(target), 11);
  request.set(server::http::field::host, "127.0.0.1");
  const server::Response response = server::handle_request(request, server_context());
  if (response.result() == status::internal_server_error) fail("500 for " + std::string(target) + ": " + response.body());
  // Problems may echo the (decoded) target, which may spell the secret; a
  // file is only ever served with 200.
  if (response.result() == status::ok && response.body().find(kSecret) != std::string::npos) {
    fail("served the secret for " + std::string(target));
  }
}

}  // namespace
}  // namespace flextune::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flextune;
  const std::string_view text = fuzz::as_text(data, size);
  // A target is one line of a request: Beast's parser refuses the rest.
  if (text.find_first_of("\r\n") != std::string_view::npos) return 0;
  if (const auto target = server::parse_request_target(text)) fuzz::check_resolution(target->path);
  fuzz::check_request(server::http::verb::get, text);
  fuzz::check_request(server::http::verb::head, text);
  return 0;
}
