// Scenario presets: the built-in ones (presets/*.json, read-only) and the
// user's (<data-dir>/presets/<name>.json), stored as validated JSON written
// atomically. A mutex makes the check of a precondition and the write one
// step, so of two PUTs with the same If-Match exactly one wins.
//
// The list (name, ETag, description cut to kMaxListedDescriptionBytes) is
// read from disk once, when the store is built, and kept up to date by put
// and remove: listing reads no file, so GET /presets costs the same with
// 50 large presets as with none. A file added to the folder by hand is
// served by name at once and listed after a restart.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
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

/// What the list shows of a preset.
struct PresetSummary {
  std::string name;
  bool builtin = false;
  std::string etag;         ///< content_etag of the stored content
  std::string description;  ///< at most kMaxListedDescriptionBytes, cut at a character
};

enum class PutOutcome { created, replaced };

/// Largest preset stored (bytes, as stored: indented JSON): 256 KiB. The
/// largest built-in is under 2 KiB; a request body of up to the 1 MiB limit
/// would otherwise be kept, and listed, whole.
inline constexpr std::size_t kMaxPresetBytes = 256u << 10;

/// Longest description in the list (bytes of UTF-8); a longer one is cut at a
/// character boundary and ends with "..." (the whole is in GET
/// /presets/{name}). The built-ins' are up to 529 bytes: shown whole.
inline constexpr std::size_t kMaxListedDescriptionBytes = 1024;

class PresetStore {
 public:
  /// `user_dir` may be empty: then user presets cannot be saved (PUT gives 503).
  PresetStore(std::filesystem::path builtin_dir, std::filesystem::path user_dir);

  /// Every preset, built-ins first, each group sorted by name; from memory.
  [[nodiscard]] std::vector<PresetSummary> list() const;
  [[nodiscard]] std::optional<Preset> find(const std::string& name) const;

  /// Saves a user preset. Throws HttpError: 409 for a built-in name, 412 when
  /// the preconditions fail, 413 over kMaxPresetBytes. `content` must
  /// already be validated.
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
  mutable std::mutex list_mutex_;   ///< guards the summaries (read by I/O threads, written by put and remove)
  std::vector<PresetSummary> builtin_summaries_;           ///< sorted by name; fixed
  std::map<std::string, PresetSummary> user_summaries_;    ///< by name; none shadowed by a built-in
};

/// The description of a preset's JSON text for the list: cut to
/// kMaxListedDescriptionBytes; empty when it has none or does not parse.
std::string listed_description(const std::string& content);

/// Preset names name files and URLs: [a-z0-9-]{1,64}.
bool is_valid_preset_name(const std::string& name);
inline constexpr const char* kPresetNameRule = "must match [a-z0-9-]{1,64}";

}  // namespace flextune::server
