#include "flextune/api/robot_directory.hpp"

#include <algorithm>
#include <system_error>
#include <utility>

#include "flextune/api/document.hpp"
#include "flextune/api/robot_json.hpp"
#include "flextune/errors.hpp"
#include "json_reader.hpp"

namespace flextune::api {

std::vector<std::string> robot_ids_in_directory(const std::filesystem::path& dir) {
  std::vector<std::string> ids;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const auto& path = it->path();
    if (path.extension() == ".json" && is_valid_robot_id(path.stem().string()) && it->is_regular_file(ec)) {
      ids.push_back(path.stem().string());
    }
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

RobotResolver robots_from_directory(std::filesystem::path dir) {
  return [dir = std::move(dir)](const std::string& id) {
    if (!is_valid_robot_id(id)) throw ValidationError("robot", detail::truncate_text(id), kRobotIdRule);
    const std::filesystem::path file = dir / (id + ".json");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
      std::string known;
      for (const auto& k : robot_ids_in_directory(dir)) known += (known.empty() ? "" : ", ") + k;
      throw ValidationError("robot", id, "unknown robot; known: " + (known.empty() ? std::string("(none)") : known));
    }
    RobotParameters robot = robot_from_json(read_json_file(file, "robot"), "robot");
    if (robot.id != id) {
      throw ValidationError("robot.id", detail::json_text(robot.id),
                            "must equal the file name's id \"" + id + "\" (" + file.string() + ")");
    }
    return robot;
  };
}

}  // namespace flextune::api
