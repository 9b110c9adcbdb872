#include "flextune/api/result_json.hpp"

#include "flextune/api/enum_names.hpp"
#include "flextune/api/robot_json.hpp"
#include "flextune/api/scenario_json.hpp"
#include "flextune/api/series_columns.hpp"
#include "flextune/api/json_writer.hpp"

namespace flextune::api {

using nlohmann::json;

json metrics_to_json(const LawMetrics& m, bool spatial) {
  json j = {
      {"max_abs_ex_m", number_or_null(m.max_abs_ex_m)},
      {"max_abs_ey_m", number_or_null(m.max_abs_ey_m)},
      {"mean_tip_error_m", number_or_null(m.mean_tip_error_m)},
      {"std_tip_error_m", number_or_null(m.std_tip_error_m)},
      {"mean_abs_joint_error_rad", joint_json(m.mean_abs_joint_error_rad)},
      {"std_joint_error_rad", joint_json(m.std_joint_error_rad)},
      {"time_to_precision_s", number_or_null(m.time_to_precision_s)},
      {"time_to_goal_precision_s", number_or_null(m.time_to_goal_precision_s)},
      {"final_tip_error_m", number_or_null(m.final_tip_error_m)},
      {"peak_deflection_rad", joint_json(m.peak_deflection_rad)},
      {"settling_time_5pct_s", number_or_null(m.settling_time_5pct_s)},
      {"samples", m.samples},
  };
  if (spatial) j["max_abs_ez_m"] = number_or_null(m.max_abs_ez_m);
  return j;
}

json convergence_to_json(const LawConvergence& c) {
  json metrics = json::array();
  for (const auto& m : c.metrics) {
    metrics.push_back({{"name", m.name},
                       {"verdict", convergence_name(m.verdict)},
                       {"value", number_or_null(m.value)},
                       {"tightened", number_or_null(m.tightened)},
                       // Infinite when only one run reached the time: null, as every non-finite number.
                       {"change", number_or_null(m.change)},
                       {"bound", number_or_null(m.bound)}});
  }
  const IntegratorSettings& t = c.tightened;
  return {
      {"converged", c.converged()},
      {"status_agrees", c.status_agrees},
      {"tightened_divergence", c.tightened_divergence},
      {"tightened_integrator",
       {{"method", enum_to_name(kIntegrationMethodNames, t.method)},
        {"substeps_per_tick", t.substeps_per_tick},
        {"relative_tolerance", number_or_null(t.relative_tolerance)},
        {"absolute_tolerance", number_or_null(t.absolute_tolerance)}}},
      {"metrics", std::move(metrics)},
  };
}

json law_result_to_json(const LawResult& r, bool include_series, std::span<const SeriesColumn> columns) {
  const auto& e = r.model_error;
  const auto& st = r.integrator_stats;
  json j = {
      {"label", r.label},
      {"law", enum_to_name(kLawKindNames, r.settings.kind)},
      {"status", run_status_name(r.status)},
      {"end_time_s", number_or_null(r.end_time_s)},
      {"diverged_reason", r.diverged_reason},
      {"divergence", {{"kind", divergence_kind_name(r.divergence_kind)}, {"summary", r.divergence_summary}}},
      {"gains", {{"kp", joint_json(r.gains.kp)}, {"kd", joint_json(r.gains.kd)}}},
      {"model_error_percent",
       {{"inertia", number_or_null(e.inertia)},
        {"stiffness", number_or_null(e.stiffness)},
        {"damping", number_or_null(e.damping)},
        {"friction", number_or_null(e.friction)}}},
      {"metrics", metrics_to_json(r.metrics, r.spatial)},
      {"integrator",
       {{"method", enum_to_name(kIntegrationMethodNames, r.integrator_method)},
        {"substeps_per_tick", r.substeps_per_tick},
        {"steps", st.steps},
        {"rhs_evaluations", st.rhs_evaluations},
        {"jacobian_evaluations", st.jacobian_evaluations},
        {"error_test_failures", st.error_test_failures},
        {"nonlinear_convergence_failures", st.nonlinear_convergence_failures}}},
      {"wall_time_s", number_or_null(r.wall_time_s)},
      {"settings", law_settings_to_json(r.settings)},
  };
  if (r.convergence) j["convergence"] = convergence_to_json(*r.convergence);
  if (include_series) {
    json series = json::object();
    for (const auto& column : columns.empty() ? series_columns(recorded_joint_count(r), r.spatial) : columns) {
      json values = json::array();
      for (const auto& sample : r.series) values.push_back(number_or_null(column.value(sample)));
      series[std::string(column.name)] = std::move(values);
    }
    j["series"] = std::move(series);
  }
  return j;
}

json simulation_result_to_json(const SimulationResult& r, bool include_series, std::span<const SeriesColumn> columns) {
  json laws = json::array();
  for (const auto& law : r.laws) laws.push_back(law_result_to_json(law, include_series, columns));
  return {
      {"scenario", r.scenario_name},
      {"move_duration_s", number_or_null(r.move_duration_s)},
      {"start_tip_m", point_json(r.start_tip_m, r.spatial)},
      {"goal_tip_m", point_json(r.goal_tip_m, r.spatial)},
      {"robot", robot_summary_json(r.robot_id, r.link_lengths_m, r.spatial)},
      {"laws", std::move(laws)},
  };
}

}  // namespace flextune::api
