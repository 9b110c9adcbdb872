// Results as JSON (api/schemas/result.schema.json). Metric names carry their
// unit; a metric that never happened (time to precision, 5 % settling) is
// null. No NaN or infinity is ever written: a non-finite number becomes null
// explicitly rather than by nlohmann's silent conversion.
#pragma once

#include <span>

#include <nlohmann/json.hpp>

#include "flextune/api/series_columns.hpp"
#include "flextune/simulation.hpp"

namespace flextune::api {

/// One law's run; `include_series` adds "series", an object of `columns`
/// (arrays named like series_columns(), one element per sample; by default,
/// none given, all of them for the run's joint count, recorded_joint_count).
nlohmann::json law_result_to_json(const LawResult& result, bool include_series,
                                  std::span<const SeriesColumn> columns = {});

/// Every law of a run, with the scenario name and the move.
nlohmann::json simulation_result_to_json(const SimulationResult& result, bool include_series,
                                         std::span<const SeriesColumn> columns = {});

/// A law's convergence check (convergence.hpp): its verdict, the tighter
/// integrator and one entry per metric, named like the metrics' keys.
nlohmann::json convergence_to_json(const LawConvergence& convergence);

/// The metrics object of a law result; a spatial arm's (ArmModel::spatial) adds max_abs_ez_m.
nlohmann::json metrics_to_json(const LawMetrics& metrics, bool spatial = false);

}  // namespace flextune::api
