// Frequency response and stability margins of a law's loop broken at one
// joint's motor torque, the other joint's loop closed (loop at a time, as
// MATLAB's `loopmargin` and python-control's `stability_margins` do for one
// channel). From the closed loop with a torque input (linearization.hpp,
// TorqueLoop) the transfer T from the added torque d to the torque z the
// loop delivers gives the loop gain
//   L = -T / (1 + T)        (negative feedback: the loop is closed by d = 0, i.e. u = z),
// evaluated at s = j w (continuous) or z = exp(j w h) (sampled), from
// 0.1 Hz to 5 kHz (continuous) or to the Nyquist frequency rate / 2.
//
// Margins (docs/analysis.md):
//  - gain margin: at each phase crossover (L on the negative real axis),
//    -20 log10 |L| (dB); the one nearest 0 dB is reported;
//  - phase margin: at each gain crossover (|L| = 1), 180 deg + arg L,
//    wrapped to (-180, 180]; the smallest in magnitude is reported;
//  - disk margin (balanced, Seiler, Packard and Gahinet 2020):
//    alpha = 1 / max_w |(1 - L) / (2 (1 + L))|, hence the gain range
//    [(2 - alpha) / (2 + alpha), (2 + alpha) / (2 - alpha)] and the phase
//    +-2 atan(alpha / 2) that the loop tolerates at once. Its maximum is
//    taken on the grid and refined by golden-section search about the
//    largest sample, so it can miss a peak narrower than the grid.
// Margins are reported only when the closed loop is stable: they measure
// the distance to instability from a stable loop.
#pragma once

#include <complex>
#include <optional>
#include <vector>

#include "flextune/linearization.hpp"

namespace flextune {

struct FrequencyGrid {
  double from_Hz = 0.1;
  double to_Hz = 0;    ///< 0: 5 kHz (continuous) or the Nyquist frequency (sampled)
  int points = 400;    ///< log-spaced, in [10, 5000]
};

struct Margins {
  bool closed_loop_stable = false;
  std::optional<double> gain_margin_dB;       ///< nearest 0 dB over the phase crossovers; none: no crossover
  std::optional<double> phase_crossover_Hz;
  std::optional<double> phase_margin_deg;     ///< smallest |PM| over the gain crossovers; none: no crossover
  std::optional<double> gain_crossover_Hz;
  std::vector<double> phase_crossovers_Hz;    ///< every one found on the grid
  std::vector<double> gain_crossovers_Hz;
  std::optional<double> disk_margin;          ///< alpha (balanced disk)
  std::optional<double> disk_margin_Hz;       ///< where |S - 1/2| peaks
  std::optional<double> disk_gain_margin_dB;  ///< 20 log10 of (2 + alpha) / (2 - alpha); none when alpha >= 2
  std::optional<double> disk_phase_margin_deg;
};

struct LoopResponse {
  int joint = 0;                   ///< the loop broken at this joint's motor torque (0 or 1)
  bool sampled = false;
  double tick_s = 0;
  std::vector<double> frequencies_Hz;
  std::vector<std::complex<double>> loop_gain;  ///< L at each frequency
  std::vector<double> magnitude_dB;
  std::vector<double> phase_deg;   ///< unwrapped, starting in (-180, 180]
  Margins margins;
};

/// L of a torque loop at one frequency (Hz).
std::complex<double> loop_gain_at(const TorqueLoop& loop, double frequency_Hz);

/// The loop broken at `joint` (0 or 1) of law `law_index`, over `grid`.
/// Throws ValidationError for a bad grid (field "frequency_response.*").
LoopResponse loop_response(const ValidatedScenario& scenario, size_t law_index, int joint,
                           const LinearizationPoint& point = {},
                           const FrequencyGrid& grid = {});

}  // namespace flextune
