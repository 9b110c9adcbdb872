#include "test_support.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace flextune::server::test {

TemporaryDirectory::TemporaryDirectory() {
  std::string pattern = (std::filesystem::temp_directory_path() / "flextune-server-test-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

ServerSettings test_settings(const std::filesystem::path& data_dir) {
  ServerSettings s;
  s.host = "127.0.0.1";
  s.port = 0;
  s.presets_dir = FLEXTUNE_PRESET_DIR;
  s.web_dir = FLEXTUNE_WEB_DIR;
  s.docs_dir = FLEXTUNE_DOCS_DIR;
  s.data_dir = data_dir;
  s.threads = 2;
  s.log_requests = false;
  s.io_timeout = std::chrono::seconds(10);
  return s;
}

Request make_request(http::verb method, const std::string& target, const std::string& body,
                     const std::string& content_type) {
  Request request(method, target, 11);
  request.set(http::field::host, "127.0.0.1");
  if (!body.empty()) {
    request.set(http::field::content_type, content_type);
    request.body() = body;
  }
  request.prepare_payload();
  return request;
}

Request with_authorization(Request request, const std::string& authorization) {
  if (!authorization.empty()) request.set(http::field::authorization, authorization);
  return request;
}

std::string preset_text(const std::string& name) {
  std::ifstream in(std::filesystem::path(FLEXTUNE_PRESET_DIR) / (name + ".json"));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json body_json(const Response& response) { return nlohmann::json::parse(response.body()); }

bool has_error_field(const nlohmann::json& problem, const std::string& field) {
  for (const auto& e : problem.at("errors")) {
    if (e.at("field") == field) return true;
  }
  return false;
}

}  // namespace flextune::server::test
