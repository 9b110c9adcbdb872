// Where the CLI finds presets: the repository's presets/ folder (compiled in),
// or FLEXTUNE_PRESETS_DIR from the environment.
#pragma once

#include <filesystem>

namespace flextune::cli {

std::filesystem::path presets_directory();
std::filesystem::path robots_directory();

}  // namespace flextune::cli
