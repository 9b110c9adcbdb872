// Input shapers' delays and robustness (core shaper_robustness.hpp) as JSON,
// for POST /api/v1/shapers: every number finite or null.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flextune/shaper_robustness.hpp"

namespace flextune::api {

/// {scenario, frequency_ratios[] (actual / design), laws: [{index (0-based), label, law, type, modes,
///  vibration_tolerance, pose, tuning_pose_rad[2], delay_s, impulses[{amplitude, delay_s}],
///  mode_reports[{mode (1-based), design{frequency_Hz, damping_ratio}, plant{...}, plant_frequency_ratio,
///  plant_vibration, vibration[] (over frequency_ratios)}]}]}. Vibration V is a ratio (1 = unshaped).
nlohmann::json shaper_reports_to_json(const std::string& scenario_name, const std::vector<LawShaperReport>& reports);

}  // namespace flextune::api
