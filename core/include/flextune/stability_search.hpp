// The smallest response time t_r5% at which a law still settles without
// vibration (the paper's Table 5), by a coarse geometric scan and bisection.
//
// Criterion: a run is "settled" when its status is ok and the tip stays
// within the precision band of the goal for at least the last `tail_s`
// seconds of the run (time_to_goal_precision_s <= duration_s - tail_s).
// Staying within 1 um over the tail excludes a growing or sustained
// oscillation of any amplitude that matters for the band, but not one that
// grows slowly from far below it: -10 % stiffness at tr5 = 0.02734 s has a
// 254 Hz mode growing at +2.2 1/s, and +10 % damping at 0.006996 s one at
// 101 Hz growing at +1.5 1/s; both stay inside 1 um for 2 s and would
// leave it in a longer run (issue 15 point 5). So where the plant has no
// Coulomb friction the search also requires the loop linearised at the
// goal to be stable (linearization.hpp): the entries then no longer depend
// on the simulated duration. With Coulomb friction the linearisation (which
// leaves it out) is not the small-signal model of motors that stick at
// rest, and the check is not made (StabilitySearchResult::poles_checked).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flextune/run_control.hpp"
#include "flextune/scenario.hpp"
#include "flextune/simulation.hpp"

namespace flextune {

struct StabilitySearchSettings {
  double tr5_min_s = 0.005;   ///< lower end of the bracket (s)
  double tr5_max_s = 1.0;     ///< upper end of the bracket (s)
  double relative_tolerance = 1e-3;  ///< stop when hi / lo < 1 + tolerance
  int scan_points = 12;       ///< geometric scan before the bisection
  double tail_s = 0.2;        ///< the tip must stay in the band this long at the end (s)
  unsigned threads = 0;       ///< threads for the scan (0: hardware)
  /// The request's deadline and cancel flag (null: none); once it stops the
  /// runs, the search throws RunsStopped.
  const RunControl* control = nullptr;
  TaskPoster post = {};       ///< the pool to run on (empty: threads of its own)
  /// Also require the linearised loop at the goal to be stable (see above).
  bool check_poles = true;
};

struct StabilitySearchResult {
  bool found = false;           ///< false: no scanned tr5 settles
  double tr5_s = 0;             ///< smallest settled tr5 found (s)
  double largest_unsettled_tr5_s = 0;  ///< the bracket's other end (s); 0 if settled at tr5_min_s
  LawResult at_minimum;         ///< the run at tr5_s (metrics only)
  int simulations = 0;
  bool non_monotone = false;    ///< the scan saw an unsettled tr5 above the smallest settled one
  bool poles_checked = false;   ///< the criterion included the linearised loop's stability
};

/// The search itself, on any predicate: a geometric scan of `scan_points`
/// over [lo, hi] (in parallel), then log-scale bisection between the lowest
/// passing scan point and the failing point below it. Returns the smallest
/// passing value found, or nothing when no scan point passes. A fast law
/// fails below the boundary (it vibrates); a slow one can fail again at the
/// top (too slow to settle before the run ends): `non_monotone` reports a
/// failing scan point above the lowest passing one. `evaluations` counts the
/// predicate's calls.
struct BoundarySearchResult {
  std::optional<double> lowest_passing;
  double highest_failing = 0;  ///< 0 when lo itself passes
  int evaluations = 0;
  bool non_monotone = false;
};
BoundarySearchResult find_lowest_passing(double lo, double hi, int scan_points, double relative_tolerance,
                                         unsigned threads, const std::function<bool(double)>& passes,
                                         const TaskPoster& post = {});

/// The most simulations find_minimum_settling_tr5 runs with `settings`:
/// the scan, then the bisection of one scan interval down to the tolerance.
int max_search_simulations(const StabilitySearchSettings& settings);

/// True when the run meets the criterion above.
bool settles(const LawResult& result, double duration_s, double tail_s);

/// Searches over the tr5 of law `law_index` of `scenario` (the other laws are
/// dropped; explicit gains of that law are replaced by eq. 9 / eq. 10).
/// The scenario is validated once: the twin taking a `Scenario` validates it,
/// and every evaluated tr5 is set on the validated one (range-checked).
StabilitySearchResult find_minimum_settling_tr5(const ValidatedScenario& scenario, size_t law_index,
                                                const StabilitySearchSettings& settings = {});
StabilitySearchResult find_minimum_settling_tr5(const Scenario& scenario, size_t law_index,
                                                const StabilitySearchSettings& settings = {});

/// The smallest tr5 in the bracket at which law `law_index`'s loop,
/// linearised at the goal, is stable: the same scan and bisection, on the
/// poles alone (no simulation). Nothing when no scanned tr5 is stable.
std::optional<double> find_minimum_linearly_stable_tr5(const ValidatedScenario& scenario, size_t law_index,
                                                       const StabilitySearchSettings& settings = {});
std::optional<double> find_minimum_linearly_stable_tr5(const Scenario& scenario, size_t law_index,
                                                       const StabilitySearchSettings& settings = {});

/// One search per value of `parameter` (sweep.hpp) on the single law that
/// `law` selects, or one search on the scenario as is when `values` is empty;
/// the searches run in parallel on `threads` (0: one per core). Throws
/// ValidationError (field "law") unless exactly one law is selected. Each
/// value's scenario is validated once (with_parameter).
std::vector<StabilitySearchResult> minimum_settling_tr5_sweep(const ValidatedScenario& scenario,
                                                              const std::string& parameter,
                                                              const std::vector<double>& values,
                                                              const std::string& law,
                                                              const StabilitySearchSettings& settings,
                                                              unsigned threads);

}  // namespace flextune
