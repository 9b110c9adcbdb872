// Scenario presets: the built-in ones (presets/*.json, read-only) and the
// user's (<data-dir>/presets/<name>.json), stored as validated JSON written
// atomically. A mutex makes the check of a precondition and the write one
// step, so of two PUTs with the same If-Match exactly one wins.
#pragma once

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "flextune/server/preconditions.hpp"

namespace flextune::server {

struct Preset {
  std::string name;
  bool builtin = false;
  std::string content;  ///< the JSON document as stored (bytes)
  std::string etag;     ///< content_etag(content)
};

enum class PutOutcome { created, replaced };

class PresetStore {
 public:
  /// `user_dir` may be empty: then user presets cannot be saved (PUT gives 503).
  PresetStore(std::filesystem::path builtin_dir, std::filesystem::path user_dir);

  /// Every preset, built-ins first, each group sorted by name.
  [[nodiscard]] std::vector<Preset> list() const;
  [[nodiscard]] std::optional<Preset> find(const std::string& name) const;

  /// Saves a user preset. Throws HttpError: 409 for a built-in name, 412 when
  /// the preconditions fail. `content` must already be validated.
  PutOutcome put(const std::string& name, const std::string& content, const Preconditions& preconditions,
                 std::string& etag_out);

  /// Deletes a user preset. Throws HttpError: 404, 409 (built-in), 412.
  void remove(const std::string& name, const Preconditions& preconditions);

  [[nodiscard]] const std::filesystem::path& user_dir() const { return user_dir_; }

 private:
  [[nodiscard]] std::optional<Preset> read_builtin(const std::string& name) const;
  [[nodiscard]] std::optional<Preset> read_user(const std::string& name) const;

  std::filesystem::path builtin_dir_;
  std::filesystem::path user_dir_;
  mutable std::mutex write_mutex_;  ///< serialises check-then-write of user presets
};

/// Preset names name files and URLs: [a-z0-9-]{1,64}.
bool is_valid_preset_name(const std::string& name);
inline constexpr const char* kPresetNameRule = "must match [a-z0-9-]{1,64}";

}  // namespace flextune::server
