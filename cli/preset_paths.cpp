#include "preset_paths.hpp"

#include <cstdlib>

namespace flextune::cli {

std::filesystem::path presets_directory() {
  if (const char* env = std::getenv("FLEXTUNE_PRESETS_DIR"); env && *env) return env;
  return FLEXTUNE_PRESETS_DIR;
}

std::filesystem::path robots_directory() { return presets_directory() / "robots"; }

}  // namespace flextune::cli
