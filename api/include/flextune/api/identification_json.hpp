// Identification from CSV text to a result document and an identified robot,
// shared by `flextune identify` and POST /api/v1/identification/{kind}.
// The result carries the estimates with their standard deviations, the
// residual statistics, the data of the fit and residual plots (each series
// thinned to `max_points`), the identified robot (robot_to_json) and notes
// saying which parameters were identified and which kept from the base robot.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "flextune/identification/dynamic_identification.hpp"
#include "flextune/robot.hpp"

namespace flextune::api {

struct IdentificationOutput {
  nlohmann::json result;   ///< the document (see api/openapi.yaml, IdentificationResult)
  RobotParameters robot;   ///< the identified robot, validated
};

/// Points per plotted series unless told otherwise.
inline constexpr std::size_t kDefaultIdentificationPoints = 400;
inline constexpr std::size_t kMaxIdentificationPoints = 20000;

/// `robot_id` names the identified robot (a valid robot id); `base` gives
/// every parameter the data do not identify.
IdentificationOutput identify_geometric_csv(std::string_view csv, const RobotParameters& base, const std::string& robot_id);

IdentificationOutput identify_dynamic_csv(std::string_view csv, const Vec2& torque_constant_N_m_per_A,
                                          const identification::DynamicSettings& settings, const RobotParameters& base,
                                          const std::string& robot_id,
                                          std::size_t max_points = kDefaultIdentificationPoints);

IdentificationOutput identify_modal_csv(std::string_view csv, const RobotParameters& base, const std::string& robot_id);

/// The id of an identified robot by default: "<base id>-identified", cut to 64 characters.
std::string identified_robot_id(const RobotParameters& base);

}  // namespace flextune::api
