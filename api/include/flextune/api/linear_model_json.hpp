// A linearised closed loop (core linearization.hpp) as JSON, for
// `flextune analyze --json` and, next, POST /api/v1/analysis. Angles stay in
// rad, frequencies in Hz, poles in 1/s (s) or as the dimensionless z.
#pragma once

#include <nlohmann/json.hpp>

#include "flextune/linearization.hpp"

namespace flextune::api {

/// {law, timing, tick_s, pose_rad, stable, stability_measure, equilibrium_residual,
///  modelling[], states[], poles[{s: [re, im], z: [re, im] | null, frequency_Hz,
///  damping_ratio, stable, at_origin, dominant_states[{state, share}]}]}.
/// `with_matrix` adds the state or transition matrix, row by row.
nlohmann::json linear_model_to_json(const LinearModel& model, bool with_matrix = false);

}  // namespace flextune::api
