// Crash-safe file replacement: write a temporary file in the same folder,
// fsync it, rename it over the target, fsync the folder. A reader (or a
// restart after kill -9 or power loss) sees the old content or the new,
// never a mixture or a truncated file.
#pragma once

#include <filesystem>
#include <string_view>

namespace flextune::server {

/// Replaces `path` with `content`. Throws std::system_error on failure, after
/// removing the temporary file.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Removes `path` and fsyncs its folder so the removal survives a crash.
/// Returns false when the file did not exist.
bool remove_file_durably(const std::filesystem::path& path);

/// Temporary files write_file_atomically leaves behind when killed mid-write
/// start with this prefix (".tmp-"); they never match a preset name.
inline constexpr const char* kTemporaryFilePrefix = ".tmp-";

/// Removes leftover temporary files of `dir` (after a crash).
void remove_temporary_files(const std::filesystem::path& dir);

}  // namespace flextune::server
