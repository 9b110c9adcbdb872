#include "flextune/shaper_robustness.hpp"

#include <cmath>
#include <limits>

#include "flextune/prepared_law.hpp"

namespace flextune {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool underdamped(const ShaperMode& mode) {
  return std::isfinite(mode.frequency_rad_per_s) && mode.frequency_rad_per_s > 0 && mode.damping_ratio >= 0 &&
         mode.damping_ratio < 1;
}

double vibration_at_ratio(const std::vector<ShaperImpulse>& impulses, const ShaperMode& design, double ratio) {
  return residual_vibration_or_nan(impulses, {design.frequency_rad_per_s * ratio, design.damping_ratio});
}

/// The ratio between `inside` (V <= tolerance) and `outside` (V above it)
/// where V crosses `tolerance`, by bisection to 1e-9.
double crossing(const std::vector<ShaperImpulse>& impulses, const ShaperMode& design, double tolerance, double inside,
                double outside) {
  while (std::abs(outside - inside) > 1e-9) {
    const double middle = (inside + outside) / 2;
    (vibration_at_ratio(impulses, design, middle) <= tolerance ? inside : outside) = middle;
  }
  return inside;
}

/// The edge of the band walked from 1 toward `limit` by `step`.
double band_edge(const std::vector<ShaperImpulse>& impulses, const ShaperMode& design, double tolerance, double step,
                 double limit) {
  double inside = 1;
  for (double r = 1 + step; step > 0 ? r <= limit : r >= limit; r += step) {
    if (!(vibration_at_ratio(impulses, design, r) <= tolerance)) return crossing(impulses, design, tolerance, inside, r);
    inside = r;
  }
  return limit;
}

}  // namespace

std::vector<double> robustness_ratios() {
  std::vector<double> ratios(RobustnessGrid::kPoints);
  const double step = (RobustnessGrid::kToRatio - RobustnessGrid::kFromRatio) / (RobustnessGrid::kPoints - 1);
  for (int k = 0; k < RobustnessGrid::kPoints; ++k) ratios[k] = RobustnessGrid::kFromRatio + k * step;
  return ratios;
}

double residual_vibration_or_nan(const std::vector<ShaperImpulse>& impulses, const ShaperMode& mode) {
  return underdamped(mode) ? residual_vibration(impulses, mode) : kNaN;
}

std::vector<double> vibration_curve(const std::vector<ShaperImpulse>& impulses, const ShaperMode& design,
                                    const std::vector<double>& ratios) {
  std::vector<double> v;
  v.reserve(ratios.size());
  for (const double r : ratios) v.push_back(vibration_at_ratio(impulses, design, r));
  return v;
}

std::optional<std::array<double, 2>> insensitive_band(const std::vector<ShaperImpulse>& impulses,
                                                      const ShaperMode& design, double tolerance) {
  if (!(vibration_at_ratio(impulses, design, 1) <= tolerance)) return std::nullopt;
  constexpr double kStep = 1e-3;  // finer than any band of the shapers here (ZV's is +-3 % at 5 %)
  return std::array<double, 2>{band_edge(impulses, design, tolerance, -kStep, RobustnessGrid::kFromRatio),
                               band_edge(impulses, design, tolerance, kStep, RobustnessGrid::kToRatio)};
}

LawShaperReport law_shaper_report(const Scenario& scenario, size_t law_index) {
  // The law as the simulation prepares it: its model with its errors, its move, the impulses it applies.
  const PreparedLaw prepared = prepare_law(scenario, law_index);
  LawShaperReport report;
  report.law_index = law_index;
  report.label = prepared.label;
  report.kind = prepared.law.kind;
  report.settings = prepared.law.input_shaper;
  report.tuning_pose_rad = shaper_tuning_pose(prepared.law.input_shaper, prepared.move);
  report.impulses = prepared.move.shaper();
  report.delay_s = shaper_delay_s(report.impulses);
  const auto design = model_modes(prepared.model, report.tuning_pose_rad);
  // The plant as simulated is the model without errors (same coupling distance as the robot's own).
  const auto plant = model_modes(make_controller_model(prepared.robot, ModelErrorPercent{}), report.tuning_pose_rad);
  const std::vector<double> ratios = robustness_ratios();
  report.modes.resize(std::min<size_t>(2, design.size()));
  for (size_t i = 0; i < report.modes.size(); ++i) {
    ShaperModeReport& m = report.modes[i];
    m.design = design[i];
    m.plant = plant[i];
    m.plant_frequency_ratio = m.plant.frequency_rad_per_s / m.design.frequency_rad_per_s;
    m.plant_vibration = residual_vibration_or_nan(report.impulses, m.plant);
    m.vibration = vibration_curve(report.impulses, m.design, ratios);
  }
  return report;
}

std::vector<LawShaperReport> scenario_shaper_reports(const Scenario& scenario) {
  std::vector<LawShaperReport> reports;
  for (size_t i = 0; i < scenario.laws.size(); ++i) {
    if (scenario.laws[i].input_shaper.kind != ShaperKind::none) reports.push_back(law_shaper_report(scenario, i));
  }
  return reports;
}

}  // namespace flextune
