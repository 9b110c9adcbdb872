// How the report prints a metric of a run checked against ten times tighter
// integration (SimulationOptions::check_convergence, convergence.hpp):
// digits when converged (or unchecked), "< bound" when the number is
// integration noise, and the digits followed by " (not converged)" when
// they depend on the integration.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "flextune/simulation.hpp"
#include "report_number.hpp"

namespace flextune::reproduction {

/// " (not converged)" when `metric` of `r` did not converge; empty otherwise.
inline std::string not_converged_note(const LawResult& r, std::string_view metric) {
  const MetricConvergence* check = r.check_of(metric);
  return check && check->verdict == Convergence::not_converged ? " (not converged)" : "";
}

/// " (not converged: ...)" when the tighter run ended with another status; empty otherwise.
inline std::string status_note(const LawResult& r) {
  if (!r.convergence || r.convergence->status_agrees) return "";
  return r.status == RunStatus::ok ? " (not converged: it diverges at ten times tighter integration)"
                                   : " (not converged: it stays ok at ten times tighter integration)";
}

/// `value` of `metric` in the report's unit (times `scale`), `digits`
/// significant digits, then `unit` (" m", or empty in a table with the unit in its header).
inline std::string checked_num(const LawResult& r, std::string_view metric, double value, double scale = 1,
                               int digits = 4, std::string_view unit = "") {
  const MetricConvergence* check = r.check_of(metric);
  if (check && check->verdict == Convergence::below_resolution) {
    return "< " + num(check->bound * scale, 1) + std::string(unit);
  }
  return num(value * scale, digits) + std::string(unit) + not_converged_note(r, metric);
}

/// A time metric (s); "never" when it never came.
inline std::string checked_seconds(const LawResult& r, std::string_view metric, const std::optional<double>& t) {
  return (t ? num(*t) : "never") + not_converged_note(r, metric);
}

}  // namespace flextune::reproduction
