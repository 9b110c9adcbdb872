#include "flextune/api/analysis_json.hpp"

#include "flextune/api/json_writer.hpp"

namespace flextune::api {
namespace {

nlohmann::json complex_json(std::complex<double> value) {
  return nlohmann::json::array({number_or_null(value.real()), number_or_null(value.imag())});
}

nlohmann::json axis_json(const MapAxis& axis, const std::vector<double>& values) {
  return {{"parameter", axis.parameter}, {"from", number_or_null(axis.from)}, {"to", number_or_null(axis.to)},
          {"points", axis.points},       {"log", axis.log},                   {"values", numbers(values)}};
}

}  // namespace

nlohmann::json loop_response_to_json(const LoopResponse& r) {
  const Margins& m = r.margins;
  return {{"joint", r.joint + 1},
          {"timing", r.sampled ? "sampled" : "continuous"},
          {"frequencies_Hz", numbers(r.frequencies_Hz)},
          {"magnitude_dB", numbers(r.magnitude_dB)},
          {"phase_deg", numbers(r.phase_deg)},
          {"margins",
           {{"closed_loop_stable", m.closed_loop_stable},
            {"gain_margin_dB", number_or_null(m.gain_margin_dB)},
            {"phase_crossover_Hz", number_or_null(m.phase_crossover_Hz)},
            {"phase_margin_deg", number_or_null(m.phase_margin_deg)},
            {"gain_crossover_Hz", number_or_null(m.gain_crossover_Hz)},
            {"phase_crossovers_Hz", numbers(m.phase_crossovers_Hz)},
            {"gain_crossovers_Hz", numbers(m.gain_crossovers_Hz)},
            {"disk_margin", number_or_null(m.disk_margin)},
            {"disk_margin_Hz", number_or_null(m.disk_margin_Hz)},
            {"disk_gain_margin_dB", number_or_null(m.disk_gain_margin_dB)},
            {"disk_phase_margin_deg", number_or_null(m.disk_phase_margin_deg)}}}};
}

nlohmann::json stability_map_to_json(const StabilityMap& map) {
  nlohmann::json rows = nlohmann::json::array();
  const size_t nx = map.x_values.size();
  for (size_t iy = 0; iy < map.y_values.size(); ++iy) {
    nlohmann::json row = nlohmann::json::array();
    for (size_t ix = 0; ix < nx; ++ix) row.push_back(number_or_null(map.measure[iy * nx + ix]));
    rows.push_back(std::move(row));
  }
  return {{"law", map.law},
          {"x", axis_json(map.x, map.x_values)},
          {"y", axis_json(map.y, map.y_values)},
          {"timing", map.sampled ? "sampled" : "continuous"},
          {"boundary", map.boundary},
          {"measure", std::move(rows)}};
}

nlohmann::json root_locus_to_json(const MapAxis& axis, const std::vector<LocusPoint>& locus) {
  nlohmann::json points = nlohmann::json::array();
  std::vector<double> values;
  for (const LocusPoint& p : locus) {
    values.push_back(p.value);
    if (!p.model) {
      points.push_back({{"value", number_or_null(p.value)}, {"solution", false}});
      continue;
    }
    nlohmann::json poles = nlohmann::json::array();
    for (const Pole& pole : p.model->poles) {
      poles.push_back({{"s", complex_json(pole.s)},
                       {"z", p.model->sampled ? complex_json(pole.z) : nlohmann::json(nullptr)}});
    }
    points.push_back({{"value", number_or_null(p.value)},
                      {"solution", true},
                      {"stable", p.model->stable},
                      {"stability_measure", number_or_null(p.model->stability_measure)},
                      {"poles", std::move(poles)}});
  }
  return {{"parameter", axis.parameter}, {"values", numbers(values)}, {"points", std::move(points)}};
}

}  // namespace flextune::api
