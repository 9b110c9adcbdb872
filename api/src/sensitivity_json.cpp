#include "flextune/api/sensitivity_json.hpp"

#include "flextune/api/json_writer.hpp"
#include "flextune/api/result_json.hpp"

namespace flextune::api {

nlohmann::json sweep_result_to_json(const std::string& parameter, const std::vector<SweepPoint>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : points) {
    nlohmann::json laws = nlohmann::json::array();
    for (const auto& law : p.result.laws) laws.push_back(law_result_to_json(law, false));
    out.push_back({{"value", p.value}, {"laws", std::move(laws)}});
  }
  return {{"mode", "sweep"}, {"parameter", parameter}, {"points", std::move(out)}};
}

nlohmann::json minimum_tr5_result_to_json(const std::optional<std::string>& parameter, const std::vector<double>& values,
                                          const std::vector<StabilitySearchResult>& rows) {
  const bool swept = !values.empty();
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& res = rows[i];
    out.push_back({{"value", swept ? number_or_null(values[i]) : nlohmann::json(nullptr)},
                   {"found", res.found},
                   {"tr5_s", res.found ? number_or_null(res.tr5_s) : nlohmann::json(nullptr)},
                   {"largest_unsettled_tr5_s", res.largest_unsettled_tr5_s},
                   {"simulations", res.simulations},
                   {"non_monotone", res.non_monotone},
                   {"poles_checked", res.poles_checked},
                   {"at_minimum", law_result_to_json(res.at_minimum, false)}});
  }
  return {{"mode", "minimum_tr5"},
          {"parameter", parameter ? nlohmann::json(*parameter) : nlohmann::json(nullptr)},
          {"rows", std::move(out)}};
}

nlohmann::json modal_result_to_json(const std::string& robot_id, const JointVector& pose_deg, const ArmModes& modes) {
  nlohmann::json shapes = nlohmann::json::array();
  for (Eigen::Index i = 0; i < modes.mode_shapes.cols(); ++i) shapes.push_back(joint_json(modes.mode_shapes.col(i)));
  nlohmann::json out = {{"robot", robot_id}};
  if (pose_deg.size() >= 2) out["q2_deg"] = pose_deg(1);
  out["pose_deg"] = joint_json(pose_deg);
  out["frequencies_Hz"] = joint_json(modes.frequencies_Hz);
  out["mode_shapes"] = std::move(shapes);
  return out;
}

}  // namespace flextune::api
