// Converged numbers only (issue 14 point 8): a law's metrics compared with the
// same run at ten times tighter integration, and a verdict per metric.
//
// - converged: the metric changes by at most 1 % of its value, or by at most
//   its floor (0.1 um for a length) while the value itself is well above the
//   change; its digits can be printed.
// - below_resolution: the value is no larger than a few times its own change
//   and within the floor: it is integration noise around a true value that is
//   smaller still (MBC's max |ex| of 7.3e-10 m with an exact model, where the
//   exact answer is 0). It is shown as "< bound", never as digits.
// - not_converged: it changes by more than 1 % and more than its floor (a run
//   that chatters, as sampled MBC with dry friction does at rest): its digits
//   depend on the tolerance, and the output says so.
//
// "Ten times tighter" is, for CVODE, both tolerances divided by 10; for fixed-
// step RK4, four times the sub-steps: the error falls as h^4 where the
// right-hand side is smooth (256 times) and as h^2 at a dead zone's kink
// (16 times), at least ten times either way.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flextune/metrics.hpp"
#include "flextune/scenario.hpp"

namespace flextune {

enum class Convergence { converged, below_resolution, not_converged };
const char* convergence_name(Convergence verdict);

/// How tightening the integration changed one metric.
struct MetricConvergence {
  std::string name;                  ///< the result JSON's key, "[j]" for joint j of a per-joint metric
  std::optional<double> value;       ///< as run; empty: "never" (a time that never came)
  std::optional<double> tightened;   ///< at the tighter integration
  double change = 0;                 ///< |value - tightened|; infinite when only one is "never"
  Convergence verdict = Convergence::converged;
  /// below_resolution: an upper bound on |metric|, max(|value|, |tightened|) + change,
  /// rounded up to one significant digit (the metric's unit).
  double bound = 0;
};

/// Below these changes a metric counts as converged (or as noise below resolution).
struct ConvergenceFloors {
  double length_m = 1e-7;   ///< 0.1 um, the issue's floor for a Cartesian error
  double angle_rad = 0;     ///< the same 0.1 um at the arm's reach: length_m / (L1 + L2)
  double time_s = 0;        ///< one output period: no time metric is finer than a sample
};

/// The floors of a scenario: its robot's reach and its output period.
ConvergenceFloors convergence_floors(const Scenario& scenario);

/// The integrator settings of the tighter run, given how the first run integrated
/// (`method_used` and `substeps_used` from LawResult). Tolerances stay within the
/// scenario limits; the step budget grows with the expected step count.
IntegratorSettings tightened_integrator(const IntegratorSettings& as_run, IntegrationMethod method_used,
                                        int substeps_used);

/// One law's check.
struct LawConvergence {
  IntegratorSettings tightened;   ///< what the tighter run used
  bool status_agrees = true;      ///< both runs ok, or both diverged
  /// The tighter run's divergence summary when it diverged (a spent step or
  /// time budget there makes the check inconclusive, and says so); empty when ok.
  std::string tightened_divergence;
  std::vector<MetricConvergence> metrics;

  /// No metric is not_converged and the status agrees.
  [[nodiscard]] bool converged() const;
  /// The check of metric `name` (for example "max_abs_ex_m" or "peak_deflection_rad[1]"); null when absent.
  [[nodiscard]] const MetricConvergence* find(std::string_view name) const;
};

/// Compares every metric of two runs of one law. A status that differs makes
/// every metric not_converged.
LawConvergence compare_metrics(const LawMetrics& as_run, const LawMetrics& tightened, bool status_agrees,
                               const ConvergenceFloors& floors);

/// The verdict on one number (exposed for tests): `floor` in the metric's unit.
MetricConvergence compare_metric(std::string name, std::optional<double> value, std::optional<double> tightened,
                                 double floor);

}  // namespace flextune
