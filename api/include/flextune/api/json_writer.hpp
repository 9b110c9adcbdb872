// Writing numbers to JSON. JSON has no NaN or infinity and nlohmann would
// silently write null for them; every number the API emits goes through
// these helpers, which make that mapping explicit and checked (the server's
// live frames use them too).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "flextune/types.hpp"

namespace flextune::api {

/// `value` when finite, otherwise null.
nlohmann::json number_or_null(double value);
/// `value` when present and finite, otherwise null ("never" in metrics).
nlohmann::json number_or_null(const std::optional<double>& value);
/// [v0, v1, ...], each finite or null.
nlohmann::json numbers(const std::vector<double>& values);
/// [v0, v1], each finite or null: a point in the arm's plane, or what is
/// two by nature.
nlohmann::json pair_json(const Vec2& value);
/// A point in the base frame: [x, y], and z for a `spatial` arm's (ArmModel::spatial).
nlohmann::json point_json(const Point3& value, bool spatial);
nlohmann::json pair_json(const std::array<double, 2>& value);
/// A per-joint quantity has one entry per joint: joint_json, not pair_json.
nlohmann::json pair_json(const JointVector& value) = delete;
/// [v_1, .., v_n], one per joint, each finite or null.
nlohmann::json joint_json(const JointVector& value);

}  // namespace flextune::api
