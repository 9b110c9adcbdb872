// Wiring: runs one law on the plant under the scenario's timing, or all the
// laws of a scenario one after the other. The plant, the controller and the
// wiring are separate (as in Drake's diagrams).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "flextune/cvode_integrator.hpp"
#include "flextune/metrics.hpp"
#include "flextune/scenario.hpp"

namespace flextune {

enum class RunStatus { ok, diverged };
const char* run_status_name(RunStatus status);

struct LawResult {
  LawSettings settings;
  std::string label;
  Gains gains;                      ///< the gains used
  ModelErrorPercent model_error;    ///< the model errors used
  RunStatus status = RunStatus::ok;
  double end_time_s = 0;            ///< last simulated instant (s); the divergence time if diverged
  std::string diverged_reason;      ///< empty when ok
  LawMetrics metrics;
  std::vector<Sample> series;       ///< empty unless recorded
  CvodeStats integrator_stats;
  double wall_time_s = 0;
};

struct SimulationResult {
  std::string scenario_name;
  double move_duration_s = 0;
  double precision_band_m = 1e-6;  ///< the scenario's band (m)
  Vec2 start_tip_m = Vec2::Zero();
  Vec2 goal_tip_m = Vec2::Zero();
  std::vector<LawResult> laws;
};

struct SimulationOptions {
  bool record_series = true;
  /// Called for every recorded sample (may be empty).
  std::function<void(const Sample&)> on_sample;
};

/// Runs law `law_index` of the scenario. Validates the scenario first.
LawResult simulate_law(const Scenario& scenario, size_t law_index, const SimulationOptions& options = {});

/// The gains law `law_index` will use (explicit, or from tr5_s with its
/// model), without running it. Validates the scenario first.
Gains resolve_law_gains(const Scenario& scenario, size_t law_index);

/// Runs every law of the scenario.
SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options = {});

}  // namespace flextune
