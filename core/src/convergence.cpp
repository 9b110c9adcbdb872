#include "flextune/convergence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "flextune/errors.hpp"

namespace flextune {

const char* convergence_name(Convergence verdict) {
  switch (verdict) {
    case Convergence::converged:
      return "converged";
    case Convergence::below_resolution:
      return "below_resolution";
    case Convergence::not_converged:
      return "not_converged";
  }
  return "converged";
}

namespace {

// The schema's smallest tolerances (api/schemas/scenario.schema.json).
constexpr double kSmallestRelativeTolerance = 1e-14;
constexpr double kSmallestAbsoluteTolerance = 1e-16;
constexpr long kLargestStepBudget = 100'000'000;
// CVODE at a tenth of the tolerance takes about 10^(1/order) more steps (order
// 2 to 5); RK4 with four times the sub-steps takes four times as many.
constexpr long kStepBudgetGrowth = 4;
constexpr int kSubstepGrowth = 4;

/// x rounded up to one significant digit: 1.33e-9 becomes 2e-9.
double round_up_one_digit(double x) {
  if (!(x > 0) || !std::isfinite(x)) return x;
  const double unit = std::pow(10.0, std::floor(std::log10(x)));
  // Through text, so that the bound is the double nearest "7e-10", not 7.000000000000001e-10.
  char text[32];
  std::snprintf(text, sizeof text, "%.0e", std::ceil(x / unit * (1 - 1e-12)) * unit);
  return std::strtod(text, nullptr);
}

MetricConvergence compare(std::string name, std::optional<double> value, std::optional<double> tightened,
                          double floor, bool is_time) {
  MetricConvergence m;
  m.name = std::move(name);
  m.value = value;
  m.tightened = tightened;
  if (!value && !tightened) return m;  // "never" both times
  if (!value || !tightened) {
    m.change = std::numeric_limits<double>::infinity();
    m.verdict = Convergence::not_converged;
    return m;
  }
  m.change = std::abs(*value - *tightened);
  const double scale = std::max(std::abs(*value), std::abs(*tightened));
  if (!std::isfinite(m.change)) {
    m.verdict = Convergence::not_converged;
  } else if (m.change <= 0.01 * scale) {
    m.verdict = Convergence::converged;
  } else if (m.change > floor) {
    m.verdict = Convergence::not_converged;
  } else if (is_time || scale > 10 * m.change) {
    // Within the floor, and either a time (sample-quantised, never noise
    // around zero) or known to better than 10 %: digits are honest.
    m.verdict = Convergence::converged;
  } else {
    m.verdict = Convergence::below_resolution;
    m.bound = round_up_one_digit(scale + m.change);
  }
  return m;
}

}  // namespace

MetricConvergence compare_metric(std::string name, std::optional<double> value, std::optional<double> tightened,
                                 double floor) {
  return compare(std::move(name), value, tightened, floor, false);
}

ConvergenceFloors convergence_floors(const Scenario& scenario) {
  ConvergenceFloors f;
  double reach_m = 0;
  for (const auto& joint : scenario.robot.joints) reach_m += joint.length_m;
  f.angle_rad = reach_m > 0 ? f.length_m / reach_m : f.length_m;
  f.time_s = scenario.output_period_s;
  return f;
}

IntegratorSettings tightened_integrator(const IntegratorSettings& as_run, IntegrationMethod method_used,
                                        int substeps_used) {
  IntegratorSettings t = as_run;
  t.max_steps = std::min(as_run.max_steps * kStepBudgetGrowth, kLargestStepBudget);
  if (method_used == IntegrationMethod::fixed_step) {
    t.method = IntegrationMethod::fixed_step;
    t.substeps_per_tick = std::min(std::max(substeps_used, 1) * kSubstepGrowth, ScenarioLimits::kMaxSubstepsPerTick);
  } else {
    t.method = IntegrationMethod::cvode;
    t.relative_tolerance = std::max(as_run.relative_tolerance / 10, kSmallestRelativeTolerance);
    t.absolute_tolerance = std::max(as_run.absolute_tolerance / 10, kSmallestAbsoluteTolerance);
  }
  return t;
}

bool LawConvergence::converged() const {
  return status_agrees && std::none_of(metrics.begin(), metrics.end(), [](const MetricConvergence& m) {
           return m.verdict == Convergence::not_converged;
         });
}

const MetricConvergence* LawConvergence::find(std::string_view name) const {
  for (const auto& m : metrics) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

LawConvergence compare_metrics(const LawMetrics& a, const LawMetrics& b, bool status_agrees,
                               const ConvergenceFloors& floors) {
  LawConvergence c;
  c.status_agrees = status_agrees;
  auto length = [&](const char* name, double x, double y) { c.metrics.push_back(compare(name, x, y, floors.length_m, false)); };
  auto time = [&](const char* name, std::optional<double> x, std::optional<double> y) {
    c.metrics.push_back(compare(name, x, y, floors.time_s, true));
  };
  // One entry per joint; a run that never filled its metrics (none) has none.
  auto angles = [&](const std::string& name, const JointVector& x, const JointVector& y) {
    for (int j = 0; j < std::min(x.size(), y.size()); ++j) {
      c.metrics.push_back(compare(index_field(name, j), x(j), y(j), floors.angle_rad, false));
    }
  };
  length("max_abs_ex_m", a.max_abs_ex_m, b.max_abs_ex_m);
  length("max_abs_ey_m", a.max_abs_ey_m, b.max_abs_ey_m);
  // A planar arm's z error is exactly 0 in both runs (turns about z leave z alone): no entry for it.
  if (a.max_abs_ez_m != 0 || b.max_abs_ez_m != 0) length("max_abs_ez_m", a.max_abs_ez_m, b.max_abs_ez_m);
  length("mean_tip_error_m", a.mean_tip_error_m, b.mean_tip_error_m);
  length("std_tip_error_m", a.std_tip_error_m, b.std_tip_error_m);
  angles("mean_abs_joint_error_rad", a.mean_abs_joint_error_rad, b.mean_abs_joint_error_rad);
  angles("std_joint_error_rad", a.std_joint_error_rad, b.std_joint_error_rad);
  time("time_to_precision_s", a.time_to_precision_s, b.time_to_precision_s);
  time("time_to_goal_precision_s", a.time_to_goal_precision_s, b.time_to_goal_precision_s);
  length("final_tip_error_m", a.final_tip_error_m, b.final_tip_error_m);
  angles("peak_deflection_rad", a.peak_deflection_rad, b.peak_deflection_rad);
  time("settling_time_5pct_s", a.settling_time_5pct_s, b.settling_time_5pct_s);
  if (!status_agrees) {
    for (auto& m : c.metrics) {
      m.verdict = Convergence::not_converged;
      m.bound = 0;
    }
  }
  return c;
}

}  // namespace flextune
