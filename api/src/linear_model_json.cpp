#include "flextune/api/linear_model_json.hpp"

#include "flextune/api/json_writer.hpp"

namespace flextune::api {
namespace {

nlohmann::json complex_json(std::complex<double> value) {
  return nlohmann::json::array({number_or_null(value.real()), number_or_null(value.imag())});
}

}  // namespace

nlohmann::json linear_model_to_json(const LinearModel& model, bool with_matrix) {
  nlohmann::json poles = nlohmann::json::array();
  for (const Pole& p : model.poles) {
    nlohmann::json shares = nlohmann::json::array();
    for (const StateShare& d : p.dominant_states) {
      shares.push_back({{"state", model.state_names[static_cast<size_t>(d.state)]}, {"share", number_or_null(d.share)}});
    }
    poles.push_back({{"s", complex_json(p.s)},
                     {"z", model.sampled ? complex_json(p.z) : nlohmann::json(nullptr)},
                     {"at_origin", p.at_origin},
                     {"frequency_Hz", number_or_null(p.frequency_Hz)},
                     {"damping_ratio", number_or_null(p.damping_ratio)},
                     {"stable", p.stable},
                     {"dominant_states", std::move(shares)}});
  }
  nlohmann::json out = {{"law", model.law_label},
                        {"timing", model.sampled ? "sampled" : "continuous"},
                        {"tick_s", model.sampled ? number_or_null(model.tick_s) : nlohmann::json(nullptr)},
                        {"pose_rad", joint_json(model.pose_rad)},
                        {"stable", model.stable},
                        {"stability_measure", number_or_null(model.stability_measure)},
                        {"equilibrium_residual", number_or_null(model.equilibrium_residual)},
                        {"modelling", model.modelling},
                        {"states", model.state_names},
                        {"poles", std::move(poles)}};
  if (with_matrix) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index r = 0; r < model.matrix.rows(); ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (Eigen::Index c = 0; c < model.matrix.cols(); ++c) row.push_back(number_or_null(model.matrix(r, c)));
      rows.push_back(std::move(row));
    }
    out["matrix"] = std::move(rows);
  }
  return out;
}

}  // namespace flextune::api
