// Parameter sweeps over a scenario, run in parallel on a thread pool. Each
// grid point is an independent simulation whose result is stored at its own
// index, so the results do not depend on the number of threads.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flextune/run_control.hpp"
#include "flextune/scenario.hpp"
#include "flextune/simulation.hpp"

namespace flextune {

/// The settings a sweep can vary, by the name used on the command line and
/// in the API (the scenario's JSON path):
///   model_error_percent.inertia | .stiffness | .damping | .friction  (%)
///   tr5_s (s), gains.kp, gains.kd (every joint),
///   plant.motor_inertia_kg_m2 (every joint, kg m^2),
///   timing.rate_Hz (switches to sampled timing), timing.delay_samples (whole samples).
/// Beside these, "parameters.<name>" sets a law's own parameter (law_registry.hpp,
/// in its unit) on the swept laws that have it; with_parameter accepts it.
const std::vector<std::string>& sweep_parameter_names();

/// A copy of `scenario` with `parameter` set to `value` on the laws selected
/// by `law` (a label or law name; empty: every law), which are the only laws
/// kept, validated once. Throws ValidationError for an unknown parameter or
/// law, or a value the scenario's validation refuses.
ValidatedScenario with_parameter(const Scenario& scenario, const std::string& parameter, double value,
                                 const std::string& law = "");

/// One setting of a sweep parameter.
struct ParameterValue {
  std::string parameter;  ///< one of sweep_parameter_names(), or "parameters.<name>"
  double value = 0;       ///< in the parameter's unit
};

/// with_parameter for several settings applied in order (a map cell's two
/// axes), validated once at the end.
ValidatedScenario with_parameters(const Scenario& scenario, const std::vector<ParameterValue>& settings,
                                  const std::string& law = "");

/// from, from + step, ... up to `to` (inclusive within 1e-9 of a step).
/// Throws ValidationError (fields "from", "to", "step") for a bad grid or
/// more than 10000 points.
std::vector<double> sweep_grid(double from, double to, double step);

struct SweepOptions {
  std::string law;      ///< empty: every law
  unsigned threads = 0; ///< 0: one per hardware thread
  /// The request's deadline and cancel flag (null: none): once it stops the
  /// runs, the sweep throws RunsStopped instead of answering in part.
  const RunControl* control = nullptr;
  TaskPoster post = {}; ///< the pool to run on (empty: threads of its own)
};

struct SweepPoint {
  double value = 0;
  SimulationResult result;  ///< metrics only, no series
};

/// Runs `scenario` at every value of `parameter` in `values`. Every point is
/// validated before any runs. Throws RunsStopped when options.control
/// stopped it.
std::vector<SweepPoint> run_sweep(const Scenario& scenario, const std::string& parameter,
                                  const std::vector<double>& values, const SweepOptions& options = {});

/// Runs `job(i)` for i in [0, count) on `threads` threads (0: hardware);
/// exceptions are rethrown after all jobs ended. With `post`, the calling
/// thread is one of them and the others are tasks handed to `post`'s pool:
/// the caller takes jobs too and waits only for jobs already started, so a
/// pool whose every thread is such a caller still finishes (no deadlock),
/// and no thread is created.
void parallel_for(size_t count, unsigned threads, const std::function<void(size_t)>& job, const TaskPoster& post = {});

/// Throws RunsStopped when `control` (may be null) has stopped its runs;
/// `what` names the work ("the sweep stopped after 3 of 40 values").
void throw_if_stopped(const RunControl* control, const std::string& what);

}  // namespace flextune
