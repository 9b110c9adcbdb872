#include "fuzz_support.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "flextune/api/robot_directory.hpp"
#include "flextune/errors.hpp"

namespace flextune::fuzz {
namespace {

void require_finite_at(const nlohmann::json& node, const std::string& path, std::string_view where) {
  if (node.is_number_float()) {
    if (!std::isfinite(node.get<double>())) fail(std::string(where) + ": non-finite number at " + path);
  } else if (node.is_object()) {
    for (const auto& [key, value] : node.items()) require_finite_at(value, path + "." + key, where);
  } else if (node.is_array()) {
    for (std::size_t i = 0; i < node.size(); ++i) require_finite_at(node[i], path + "[" + std::to_string(i) + "]", where);
  }
}

}  // namespace

void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz check failed: %s\n", what.c_str());
  std::abort();
}

void require_finite(const nlohmann::json& document, std::string_view where) { require_finite_at(document, "$", where); }

void require_finite(double value, std::string_view where) {
  if (!std::isfinite(value)) fail(std::string(where) + " = " + format_number(value) + " is not finite");
}

const api::RobotResolver& repository_robots() {
  static const api::RobotResolver resolver = [] {
    auto from_files = api::robots_from_directory(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "robots");
    // Known robots cached; unknown ids go to the directory resolver, whose
    // error lists the known ids (and whose id check keeps reads inside it).
    auto cache = std::make_shared<std::map<std::string, RobotParameters>>();
    for (const auto& id : api::robot_ids_in_directory(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "robots")) {
      cache->emplace(id, from_files(id));
    }
    return api::RobotResolver([cache, from_files](const std::string& id) {
      const auto it = cache->find(id);
      return it != cache->end() ? it->second : from_files(id);
    });
  }();
  return resolver;
}

}  // namespace flextune::fuzz
