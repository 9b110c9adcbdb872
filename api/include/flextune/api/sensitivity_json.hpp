// Sweeps, minimum-tr5 searches and modal results as JSON (POST
// /api/v1/sensitivity, GET /api/v1/modal), written here and not in the
// server's handlers (issue 14 point 4: all response JSON in api/).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flextune/modal.hpp"
#include "flextune/stability_search.hpp"
#include "flextune/sweep.hpp"

namespace flextune::api {

/// {mode: "sweep", parameter, points: [{value, laws: [LawResult]}]}.
nlohmann::json sweep_result_to_json(const std::string& parameter, const std::vector<SweepPoint>& points);

/// {mode: "minimum_tr5", parameter | null, rows: [{value | null, found, tr5_s | null,
///  largest_unsettled_tr5_s, simulations, non_monotone, poles_checked, at_minimum}]}.
/// `values` is empty when nothing was swept (one row for the scenario as is).
nlohmann::json minimum_tr5_result_to_json(const std::optional<std::string>& parameter, const std::vector<double>& values,
                                          const std::vector<StabilitySearchResult>& rows);

/// {robot, q2_deg (two or more joints: joint 2's angle), pose_deg: [n],
/// frequencies_Hz: [n], mode_shapes: n arrays of n}, each number finite or null.
nlohmann::json modal_result_to_json(const std::string& robot_id, const JointVector& pose_deg, const ArmModes& modes);

}  // namespace flextune::api
