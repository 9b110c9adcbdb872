// Fixtures of the server tests: a context over the repository's presets and
// web/ with a fresh temporary data folder, and requests built in one line.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "flextune/server/context.hpp"
#include "flextune/server/http.hpp"

namespace flextune::server::test {

/// A folder under the system's temporary folder, removed on destruction.
class TemporaryDirectory {
 public:
  TemporaryDirectory();
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Settings for a test server: repository presets and web/, data in `data_dir`,
/// loopback, any free port, quiet.
ServerSettings test_settings(const std::filesystem::path& data_dir);

Request make_request(http::verb method, const std::string& target, const std::string& body = "",
                     const std::string& content_type = "application/json");

/// `request` with "Authorization: <authorization>" (unchanged when empty).
Request with_authorization(Request request, const std::string& authorization);

/// The text of presets/<name>.json.
std::string preset_text(const std::string& name);

/// The body of a response parsed as JSON.
nlohmann::json body_json(const Response& response);

/// True when `problem` (a parsed problem+json body) has an error whose field is `field`.
bool has_error_field(const nlohmann::json& problem, const std::string& field);

}  // namespace flextune::server::test
