// The linear analysis beyond the poles as JSON (core loop_response.hpp and
// stability_map.hpp), for POST /api/v1/analysis: every number finite or null.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "flextune/loop_response.hpp"
#include "flextune/stability_map.hpp"

namespace flextune::api {

/// {joint (1-based), timing, frequencies_Hz[], magnitude_dB[], phase_deg[],
///  margins{closed_loop_stable, gain_margin_dB, phase_crossover_Hz, phase_margin_deg,
///  gain_crossover_Hz, phase_crossovers_Hz[], gain_crossovers_Hz[], disk_margin,
///  disk_margin_Hz, disk_gain_margin_dB, disk_phase_margin_deg}}.
nlohmann::json loop_response_to_json(const LoopResponse& response);

/// {law, x{parameter, from, to, points, log, values[]}, y{...}, timing, boundary,
///  measure: rows of y, each a row over x, of the least stable pole's Re(s) (1/s) or |z|, or null}.
nlohmann::json stability_map_to_json(const StabilityMap& map);

/// {parameter, values[], points[{value, stable, stability_measure, poles[{s, z}]} | {value, solution: false}]}.
nlohmann::json root_locus_to_json(const MapAxis& axis, const std::vector<LocusPoint>& locus);

}  // namespace flextune::api
