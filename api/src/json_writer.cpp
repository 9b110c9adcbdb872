#include "flextune/api/json_writer.hpp"

#include <cmath>

namespace flextune::api {

nlohmann::json number_or_null(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

nlohmann::json number_or_null(const std::optional<double>& value) {
  return value ? number_or_null(*value) : nlohmann::json(nullptr);
}

nlohmann::json numbers(const std::vector<double>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (const double v : values) out.push_back(number_or_null(v));
  return out;
}

nlohmann::json pair_json(const Vec2& value) {
  return nlohmann::json::array({number_or_null(value(0)), number_or_null(value(1))});
}

nlohmann::json point_json(const Point3& value, bool spatial) {
  nlohmann::json out = pair_json(Vec2(value(0), value(1)));
  if (spatial) out.push_back(number_or_null(value(2)));
  return out;
}

nlohmann::json joint_json(const JointVector& value) {
  nlohmann::json out = nlohmann::json::array();
  for (const double v : value) out.push_back(number_or_null(v));
  return out;
}

nlohmann::json pair_json(const std::array<double, 2>& value) {
  return nlohmann::json::array({number_or_null(value[0]), number_or_null(value[1])});
}

}  // namespace flextune::api
