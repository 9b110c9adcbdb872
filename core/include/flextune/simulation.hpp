// Wiring: runs one law on the plant under the scenario's timing, or all the
// laws of a scenario one after the other. The plant, the controller and the
// wiring are separate (as in Drake's diagrams).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "flextune/convergence.hpp"
#include "flextune/cvode_integrator.hpp"
#include "flextune/metrics.hpp"
#include "flextune/prepared_run.hpp"
#include "flextune/run_control.hpp"
#include "flextune/scenario.hpp"

namespace flextune {

enum class RunStatus { ok, diverged };
const char* run_status_name(RunStatus status);

/// Why a diverged run stopped, for a reader who has to act on it
/// (docs/model.md, "Unstable, solver failure or budget"):
/// - unstable: the closed loop ran away. The tip error passed
///   divergence_tip_error_m, or the integrator (or the law's algebraic loop,
///   or the step budget, or a non-finite number) stopped the run when the last
///   state it reached had run away: a tip error past that bound, or a link or
///   motor speed above kRunawaySpeedFactor times the move's speed scale.
/// - solver: the integrator or the law's algebraic loop failed while the
///   motion was still within those bounds: a numerical failure, not evidence
///   of instability.
/// - budget: the run's wall-clock budget was spent (always), or its
///   integrator.max_steps step budget was spent with the motion within bounds.
/// - none: the run is ok.
enum class DivergenceKind { none, unstable, solver, budget };
const char* divergence_kind_name(DivergenceKind kind);

/// A link or motor speed above this many times the move's speed scale
/// (its peak joint speed 15/8 |dq| / T, at least kMinimumSpeedScale) is a
/// runaway: no stable law tracking the quintic comes near it.
inline constexpr double kRunawaySpeedFactor = 10;
inline constexpr double kMinimumSpeedScale_rad_per_s = 1;

struct LawResult {
  LawSettings settings;
  std::string label;
  /// Its arm's tip can leave the base's x-y plane (ArmModel::spatial): its
  /// tips have a z worth reporting.
  bool spatial = false;
  Gains gains;                      ///< the gains used
  ModelErrorPercent model_error;    ///< the model errors used
  RunStatus status = RunStatus::ok;
  double end_time_s = 0;            ///< last simulated instant (s); the divergence time if diverged
  std::string diverged_reason;      ///< the raw technical reason; empty when ok
  DivergenceKind divergence_kind = DivergenceKind::none;  ///< none when ok
  std::string divergence_summary;   ///< one plain sentence saying what happened; empty when ok
  LawMetrics metrics;
  /// Empty unless recorded. A diverged run's series ends with one more
  /// sample at the last finite state the integrator reached (between two
  /// output samples), which the metrics leave out.
  std::vector<Sample> series;
  IntegrationMethod integrator_method = IntegrationMethod::cvode;  ///< what ran: cvode or fixed_step
  int substeps_per_tick = 0;        ///< RK4 sub-steps per control tick (fixed_step); 0 with cvode
  IntegratorStats integrator_stats;
  double wall_time_s = 0;
  /// The metrics against a run at ten times tighter integration
  /// (convergence.hpp); empty unless SimulationOptions::check_convergence.
  std::optional<LawConvergence> convergence;

  /// The convergence check of metric `name`; null when the run was not checked.
  [[nodiscard]] const MetricConvergence* check_of(std::string_view name) const {
    return convergence ? convergence->find(name) : nullptr;
  }
};

struct SimulationResult {
  std::string scenario_name;
  double move_duration_s = 0;
  double precision_band_m = 1e-6;  ///< the scenario's band (m)
  Point3 start_tip_m = Point3::Zero();
  Point3 goal_tip_m = Point3::Zero();
  bool spatial = false;              ///< the robot's tip can leave the x-y plane (ArmModel::spatial)
  std::string robot_id;              ///< the scenario's robot
  JointVector link_lengths_m;        ///< its links, from the base (m): one per joint
  std::vector<LawResult> laws;
};

struct SimulationOptions {
  bool record_series = true;
  /// Called for every recorded sample (may be empty), and for a diverged
  /// run's final sample (LawResult::series).
  std::function<void(const Sample&)> on_sample;
  /// Kept of the series while the run records (SeriesDecimator: evenly
  /// spread, the first and the last); 0: every sample.
  std::size_t max_series_points = 0;
  /// Shared by every run of one request: its deadline and its cancel flag
  /// (null: none). A run it stops ends diverged, kind budget.
  const RunControl* control = nullptr;
  /// Runs every law a second time at ten times tighter integration, without
  /// series, and fills LawResult::convergence (2.2 times the work of the
  /// paper's continuous scenario, 4.4 times its sampled one with RK4:
  /// bench/convergence_check_cost.sh).
  bool check_convergence = false;
};

/// Runs law `law_index` of the scenario, validated once where it was made.
LawResult simulate_law(const ValidatedScenario& scenario, size_t law_index, const SimulationOptions& options = {});
/// The same; validates the scenario first.
LawResult simulate_law(const Scenario& scenario, size_t law_index, const SimulationOptions& options = {});

/// The gains law `law_index` will use (explicit, or from tr5_s with its
/// model), without running it.
Gains resolve_law_gains(const ValidatedScenario& scenario, size_t law_index);
/// The same; validates the scenario first.
Gains resolve_law_gains(const Scenario& scenario, size_t law_index);

/// Runs every law of a prepared run; the result's header is the run's.
SimulationResult simulate(const PreparedRun& run, const SimulationOptions& options = {});
/// Runs every law of the scenario (prepared here).
SimulationResult simulate(const ValidatedScenario& scenario, const SimulationOptions& options = {});
/// The same; validates the scenario first.
SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options = {});

}  // namespace flextune
