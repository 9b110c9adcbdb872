#include "flextune/stability_search.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <vector>

#include "flextune/errors.hpp"
#include "flextune/linearization.hpp"
#include "flextune/sweep.hpp"

namespace flextune {

bool settles(const LawResult& r, double duration_s, double tail_s) {
  return r.status == RunStatus::ok && r.metrics.time_to_goal_precision_s &&
         *r.metrics.time_to_goal_precision_s <= duration_s - tail_s;
}

namespace {

/// The one law of `s` at `tr5`, linearised at the goal: stable?
bool linearly_stable_at(const ValidatedScenario& s, double tr5) {
  try {
    return linearly_stable(s.with_law_tr5(0, tr5), 0);
  } catch (const ValidationError&) {
    return false;  // a tr5 outside the scenario's limits: as linearly_stable treats a bad scenario
  }
}

}  // namespace

std::optional<double> find_minimum_linearly_stable_tr5(const ValidatedScenario& base, size_t law_index,
                                                       const StabilitySearchSettings& settings) {
  const ValidatedScenario s = base.with_only_law(law_index);
  return find_lowest_passing(settings.tr5_min_s, settings.tr5_max_s, settings.scan_points, settings.relative_tolerance,
                             1, [&](double tr5) { return linearly_stable_at(s, tr5); })
      .lowest_passing;
}

std::optional<double> find_minimum_linearly_stable_tr5(const Scenario& scenario, size_t law_index,
                                                       const StabilitySearchSettings& settings) {
  return find_minimum_linearly_stable_tr5(ValidatedScenario(scenario), law_index, settings);
}

StabilitySearchResult find_minimum_settling_tr5(const Scenario& scenario, size_t law_index,
                                                const StabilitySearchSettings& settings) {
  return find_minimum_settling_tr5(ValidatedScenario(scenario), law_index, settings);
}

StabilitySearchResult find_minimum_settling_tr5(const ValidatedScenario& base, size_t law_index,
                                                const StabilitySearchSettings& settings) {
  IssueCollector issues;
  issues.check_range("tr5_min_s", settings.tr5_min_s, ScenarioLimits::kMinTr5_s, ScenarioLimits::kMaxTr5_s);
  issues.check_range("tr5_max_s", settings.tr5_max_s, ScenarioLimits::kMinTr5_s, ScenarioLimits::kMaxTr5_s);
  issues.check_range("relative_tolerance", settings.relative_tolerance, 1e-6, 1.0, true, true);
  issues.check_range("tail_s", settings.tail_s, 0.0, base->duration_s, false, false);
  if (settings.scan_points < 2 || settings.scan_points > 1000) {
    issues.add("scan_points", std::to_string(settings.scan_points), "must be in [2, 1000]");
  }
  if (law_index >= base->laws.size()) {
    issues.add("law", std::to_string(law_index), "law index out of range (" + std::to_string(base->laws.size()) + " laws)");
  }
  issues.throw_if_any();
  if (settings.tr5_max_s <= settings.tr5_min_s) {
    throw ValidationError("tr5_max_s", format_number(settings.tr5_max_s),
                          "must be > tr5_min_s = " + format_number(settings.tr5_min_s));
  }

  // The tr5 range was checked against the scenario's limits above, so each
  // evaluation's scenario is the validated one with that tr5 (no validation).
  const ValidatedScenario s = base.with_only_law(law_index);
  SimulationOptions options;
  options.record_series = false;
  options.control = settings.control;
  auto run = [&](double tr5) {
    throw_if_stopped(settings.control, "the minimum-tr5 search stopped");
    return simulate_law(s.with_law_tr5(0, tr5), 0, options);
  };
  // Coulomb friction: the linearisation's motors slip, the simulated ones stick at rest.
  const bool check_poles = settings.check_poles && !simulates_coulomb_friction(s);
  const auto linear_stable = [&](double tr5) { return linearly_stable_at(s, tr5); };
  // Keep the run at every evaluated tr5 so the result can report the one at
  // the minimum without simulating it again.
  std::mutex runs_mutex;
  std::map<double, LawResult> runs;
  const BoundarySearchResult boundary = find_lowest_passing(
      settings.tr5_min_s, settings.tr5_max_s, settings.scan_points, settings.relative_tolerance, settings.threads,
      [&](double tr5) {
        LawResult r = run(tr5);
        const bool ok = settles(r, s->duration_s, settings.tail_s) && (!check_poles || linear_stable(tr5));
        const std::lock_guard lock(runs_mutex);
        runs.emplace(tr5, std::move(r));
        return ok;
      },
      settings.post);
  throw_if_stopped(settings.control, "the minimum-tr5 search stopped");
  StabilitySearchResult result;
  result.simulations = boundary.evaluations;
  result.non_monotone = boundary.non_monotone;
  result.poles_checked = check_poles;
  result.largest_unsettled_tr5_s = boundary.highest_failing;
  if (boundary.lowest_passing) {
    result.found = true;
    result.tr5_s = *boundary.lowest_passing;
    result.at_minimum = runs.at(result.tr5_s);
  } else {
    result.at_minimum = runs.at(settings.tr5_max_s);  // what the slowest response did
  }
  return result;
}

int max_search_simulations(const StabilitySearchSettings& settings) {
  const int n = std::max(settings.scan_points, 2);
  const double interval = std::log(settings.tr5_max_s / settings.tr5_min_s) / (n - 1);  // ln of adjacent scan ratio
  const double bisections = std::ceil(std::log2(std::max(1.0, interval / std::log1p(settings.relative_tolerance))));
  return n + static_cast<int>(bisections);
}

BoundarySearchResult find_lowest_passing(double lo, double hi, int scan_points, double relative_tolerance,
                                         unsigned threads, const std::function<bool(double)>& passes,
                                         const TaskPoster& post) {
  const int n = std::max(scan_points, 2);
  std::vector<double> x(static_cast<size_t>(n));
  const double ratio = std::pow(hi / lo, 1.0 / (n - 1));
  for (int i = 0; i < n; ++i) x[static_cast<size_t>(i)] = lo * std::pow(ratio, i);
  x.back() = hi;
  std::vector<char> ok(x.size(), 0);
  parallel_for(x.size(), threads, [&](size_t i) { ok[i] = passes(x[i]) ? 1 : 0; }, post);
  BoundarySearchResult r;
  r.evaluations = n;
  // The lowest passing scan point. Slow responses can fail too (a run too
  // slow to settle before its end), so passing points need not extend to hi.
  int lowest = -1;
  for (int i = 0; i < n && lowest < 0; ++i) {
    if (ok[static_cast<size_t>(i)]) lowest = i;
  }
  if (lowest < 0) return r;
  for (int i = lowest + 1; i < n; ++i) r.non_monotone = r.non_monotone || !ok[static_cast<size_t>(i)];
  double high = x[static_cast<size_t>(lowest)];
  if (lowest == 0) {
    r.lowest_passing = high;
    return r;
  }
  double low = x[static_cast<size_t>(lowest - 1)];
  while (high / low > 1 + relative_tolerance) {
    const double mid = std::sqrt(low * high);
    ++r.evaluations;
    (passes(mid) ? high : low) = mid;
  }
  r.lowest_passing = high;
  r.highest_failing = low;
  return r;
}

std::vector<StabilitySearchResult> minimum_settling_tr5_sweep(const ValidatedScenario& scenario,
                                                              const std::string& parameter,
                                                              const std::vector<double>& values,
                                                              const std::string& law,
                                                              const StabilitySearchSettings& settings,
                                                              unsigned threads) {
  const bool swept = !values.empty();
  std::vector<ValidatedScenario> rows;
  for (const double v : swept ? values : std::vector<double>{0.0}) {
    // with_parameter keeps only the named law; its tr5 is the search's anyway.
    ValidatedScenario s = swept ? with_parameter(scenario, parameter, v, law)
                                : (law.empty() ? scenario : with_parameter(scenario, "tr5_s", 0.1, law));
    if (s->laws.size() != 1) {
      throw ValidationError("law", law.empty() ? "(absent)" : law,
                            "the minimum-tr5 search needs exactly one law; the scenario has " +
                                std::to_string(s->laws.size()));
    }
    rows.push_back(std::move(s));
  }
  StabilitySearchSettings one_thread = settings;
  one_thread.threads = 1;  // the rows run in parallel instead
  std::vector<StabilitySearchResult> results(rows.size());
  parallel_for(
      rows.size(), threads, [&](size_t i) { results[i] = find_minimum_settling_tr5(rows[i], 0, one_thread); },
      settings.post);
  return results;
}

}  // namespace flextune
