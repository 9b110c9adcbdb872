#include "flextune/server/preset_store.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>

#include "flextune/api/document.hpp"
#include "flextune/server/atomic_file.hpp"
#include "flextune/server/content_hash.hpp"
#include "flextune/server/problem.hpp"

namespace flextune::server {
namespace {

/// Larger than any preset stored (kMaxPresetBytes) by this version or an
/// older one (bodies of up to 1 MiB); anything larger is not one of ours.
constexpr std::uintmax_t kMaxPresetFileBytes = 4u << 20;

/// `text` cut to at most `max_bytes` at a UTF-8 character boundary, with
/// "..." in place of what was cut.
std::string cut_at_character(const std::string& text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return text;
  constexpr std::string_view kMark = "...";
  std::size_t end = max_bytes - kMark.size();
  // Back over continuation bytes (10xxxxxx) to the start of a character.
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return text.substr(0, end) + std::string(kMark);
}

PresetSummary summary_of(const Preset& preset) {
  return {preset.name, preset.builtin, preset.etag, listed_description(preset.content)};
}

std::optional<std::string> read_small_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxPresetFileBytes) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> preset_names_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  if (dir.empty()) return names;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const auto& path = it->path();
    if (path.extension() == ".json" && is_valid_preset_name(path.stem().string()) && it->is_regular_file(ec)) {
      names.push_back(path.stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

std::string listed_description(const std::string& content) {
  try {
    const auto document = api::parse_json_document(content);
    if (document.is_object() && document.contains("description") && document["description"].is_string()) {
      return cut_at_character(document["description"].get<std::string>(), kMaxListedDescriptionBytes);
    }
  } catch (const ValidationError&) {
  }
  return {};
}

bool is_valid_preset_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'; });
}

PresetStore::PresetStore(std::filesystem::path builtin_dir, std::filesystem::path user_dir)
    : builtin_dir_(std::move(builtin_dir)), user_dir_(std::move(user_dir)) {
  if (!user_dir_.empty()) {
    std::filesystem::create_directories(user_dir_);
    remove_temporary_files(user_dir_);
  }
  // The one reading of every file for the list (before the server serves).
  for (const auto& name : preset_names_in(builtin_dir_)) {
    if (auto p = read_builtin(name)) builtin_summaries_.push_back(summary_of(*p));
  }
  for (const auto& name : preset_names_in(user_dir_)) {
    if (read_builtin(name)) continue;  // a built-in always shadows a user file of its name
    if (auto p = read_user(name)) user_summaries_.emplace(name, summary_of(*p));
  }
}

std::optional<Preset> PresetStore::read_builtin(const std::string& name) const {
  if (!is_valid_preset_name(name)) return std::nullopt;
  auto content = read_small_file(builtin_dir_ / (name + ".json"));
  if (!content) return std::nullopt;
  return Preset{name, true, *content, content_etag(*content)};
}

std::optional<Preset> PresetStore::read_user(const std::string& name) const {
  if (user_dir_.empty() || !is_valid_preset_name(name)) return std::nullopt;
  auto content = read_small_file(user_dir_ / (name + ".json"));
  if (!content) return std::nullopt;
  return Preset{name, false, *content, content_etag(*content)};
}

std::vector<PresetSummary> PresetStore::list() const {
  const std::lock_guard lock(list_mutex_);
  std::vector<PresetSummary> presets = builtin_summaries_;
  for (const auto& [name, summary] : user_summaries_) presets.push_back(summary);
  return presets;
}

std::optional<Preset> PresetStore::find(const std::string& name) const {
  if (auto builtin = read_builtin(name)) return builtin;
  return read_user(name);
}

PutOutcome PresetStore::put(const std::string& name, const std::string& content, const Preconditions& preconditions,
                            std::string& etag_out) {
  if (read_builtin(name)) {
    throw HttpError(http::status::conflict, "preset \"" + name + "\" is built in and read-only; save under another name",
                    {{"name", name, "must not be a built-in preset"}});
  }
  if (user_dir_.empty()) {
    throw HttpError(http::status::service_unavailable, "the server was started without --data-dir");
  }
  const std::lock_guard lock(write_mutex_);
  const auto current = read_user(name);
  if (!preconditions.allow_change(current ? std::optional(current->etag) : std::nullopt)) {
    throw HttpError(http::status::precondition_failed,
                    current ? "preset \"" + name + "\" has changed: its ETag is " + current->etag
                            : "preset \"" + name + "\" does not exist, so If-Match cannot match",
                    {{"If-Match", preconditions.if_match.value_or(preconditions.if_none_match.value_or("")),
                      current ? "must equal the current ETag " + current->etag : "must be absent to create"}});
  }
  if (content.size() > kMaxPresetBytes) {
    const std::string limit = std::to_string(kMaxPresetBytes);
    throw HttpError(http::status::payload_too_large, "the preset is larger than " + limit + " bytes as stored",
                    {{"(body)", std::to_string(content.size()) + " bytes as stored (indented JSON)",
                      "must be at most " + limit + " bytes (a preset)"}});
  }
  write_file_atomically(user_dir_ / (name + ".json"), content);
  etag_out = content_etag(content);
  PresetSummary summary{name, false, etag_out, listed_description(content)};
  {
    const std::lock_guard list_lock(list_mutex_);
    user_summaries_.insert_or_assign(name, std::move(summary));
  }
  return current ? PutOutcome::replaced : PutOutcome::created;
}

void PresetStore::remove(const std::string& name, const Preconditions& preconditions) {
  if (read_builtin(name)) {
    throw HttpError(http::status::conflict, "preset \"" + name + "\" is built in and read-only",
                    {{"name", name, "must not be a built-in preset"}});
  }
  const std::lock_guard lock(write_mutex_);
  const auto current = read_user(name);
  if (!current) throw HttpError(http::status::not_found, "no preset named \"" + name + "\"");
  if (!preconditions.allow_change(current->etag)) {
    throw HttpError(http::status::precondition_failed, "preset \"" + name + "\" has changed: its ETag is " + current->etag,
                    {{"If-Match", preconditions.if_match.value_or(""), "must equal the current ETag " + current->etag}});
  }
  remove_file_durably(user_dir_ / (name + ".json"));
  const std::lock_guard list_lock(list_mutex_);
  user_summaries_.erase(name);
}

}  // namespace flextune::server
