#include "flextune/api/robot_directory.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "flextune/api/document.hpp"
#include "flextune/api/robot_json.hpp"
#include "flextune/errors.hpp"
#include "json_reader.hpp"

namespace flextune::api {
namespace {

/// The largest URDF a robot file may name (bytes): a six-axis arm with meshes
/// referenced by name is tens of kB.
constexpr std::uintmax_t kMaxUrdfBytes = 4 << 20;

/// A URDF below `dir` (the name is checked by robot_from_json: no "..", no absolute path).
std::string read_urdf_below(const std::filesystem::path& dir, const std::string& file) {
  const std::filesystem::path path = dir / file;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error("no such file in the robots folder");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxUrdfBytes) {
    throw std::runtime_error("larger than " + std::to_string(kMaxUrdfBytes) + " bytes");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error("a read error");
  return text.str();
}

}  // namespace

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
    RobotParameters robot = robot_from_json(read_json_file(file, "robot"), "robot",
                                            [&dir](const std::string& urdf) { return read_urdf_below(dir, urdf); });
    if (robot.id != id) {
      throw ValidationError("robot.id", detail::json_text(robot.id),
                            "must equal the file name's id \"" + id + "\" (" + file.string() + ")");
    }
    return robot;
  };
}

}  // namespace flextune::api
