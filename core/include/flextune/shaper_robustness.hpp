// What a law's input shaper (input_shaper.hpp) costs and how much frequency
// error it forgives (issue 16 point 2): the modes it is timed on (the law's
// own model, with the scenario's model errors, at the start pose), the same
// modes of the robot as simulated, its impulses and delay, and Singer and
// Seering's residual vibration V against the ratio actual / design frequency.
// A model error is a frequency error of the shaper: a stiffness error e gives
// the ratio 1 / sqrt(1 + e/100), an inertia error sqrt(1 + e/100).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "flextune/input_shaper.hpp"
#include "flextune/scenario.hpp"

namespace flextune {

/// The robustness curve's grid of actual / design frequency ratios: fixed,
/// so a response's size does not depend on the request.
struct RobustnessGrid {
  static constexpr double kFromRatio = 0.5;
  static constexpr double kToRatio = 1.5;
  static constexpr int kPoints = 101;  ///< steps of 0.01, with the design frequency (1) on the grid
};

/// The ratios kFromRatio, ..., kToRatio (kPoints of them, evenly spaced).
std::vector<double> robustness_ratios();

/// V (a ratio, 1 = an unshaped step's vibration) of `impulses` on a mode
/// of frequency ratio x design's frequency and design's damping ratio, at
/// each of `ratios`. NaN where that mode is not underdamped (V needs a
/// damped period).
std::vector<double> vibration_curve(const std::vector<ShaperImpulse>& impulses, const ShaperMode& design,
                                    const std::vector<double>& ratios);

/// V of `impulses` on `mode`, NaN when the mode is not underdamped
/// (damping ratio outside [0, 1)), where residual_vibration has no meaning.
double residual_vibration_or_nan(const std::vector<ShaperImpulse>& impulses, const ShaperMode& mode);

/// The ratios [low, high] (actual / design frequency) around 1 within which
/// V of `impulses` on `design`'s mode stays at or below `tolerance`: walked
/// out from 1 in steps of 1e-3 and refined by bisection to 1e-9, within
/// [kFromRatio, kToRatio] (a bound is that limit when V stays below it
/// there). None when V at the design frequency is already above `tolerance`.
std::optional<std::array<double, 2>> insensitive_band(const std::vector<ShaperImpulse>& impulses,
                                                      const ShaperMode& design, double tolerance);

/// One mode as the shaper is timed on it and as the plant has it.
struct ShaperModeReport {
  ShaperMode design;            ///< the law's model at the start pose
  ShaperMode plant;             ///< the robot as simulated (no model errors) at the start pose
  double plant_frequency_ratio; ///< plant / design frequency
  double plant_vibration;       ///< V of the shaper on the plant's mode (its own damping); NaN if not underdamped
  std::vector<double> vibration;  ///< V over robustness_ratios(), with the design damping
};

/// A law's shaper as the simulation applies it.
struct LawShaperReport {
  size_t law_index = 0;
  std::string label;
  LawKind kind = LawKind::mbc;
  InputShaperSettings settings;
  JointVector tuning_pose_rad;  ///< where the shaper is tuned (input_shaper.pose), rad, one per joint
  std::vector<ShaperImpulse> impulses;
  double delay_s = 0;
  std::vector<ShaperModeReport> modes;  ///< the two lowest modes; the one mode of a one-joint arm
};

/// Law `law_index` of a validated scenario; its input_shaper must not be none.
LawShaperReport law_shaper_report(const Scenario& scenario, size_t law_index);

/// Every law of a validated scenario with an input shaper, in law order.
std::vector<LawShaperReport> scenario_shaper_reports(const Scenario& scenario);

}  // namespace flextune
