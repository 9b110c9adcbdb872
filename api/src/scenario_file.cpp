#include "flextune/api/scenario_file.hpp"

#include "flextune/api/document.hpp"

namespace flextune::api {

Scenario load_scenario_file(const std::filesystem::path& path, const RobotResolver& resolve) {
  return scenario_from_json(read_json_file(path), resolve);
}

}  // namespace flextune::api
