// Classical fourth-order Runge-Kutta with fixed sub-steps, for sampled
// control: the held torque is constant over a control tick, so within a tick
// the plant's right-hand side is smooth and an explicit one-step method needs
// no history to restart at the tick's torque jump.
//
// Sub-steps: advance(t_out, ...) splits [time(), t_out] into the fewest equal
// sub-steps no longer than `max_substep_s`. Driven tick by tick
// (advance(t_next, t_next)) with max_substep_s = tick / n that is exactly n
// sub-steps per tick; an output instant inside a tick is reached by a
// sub-step ending there (the interval before it and the one after it are
// each split the same way), never by interpolation.
//
// Kinks (the dead zone of the Jm = 0 plant, plant.hpp): where a switching
// function g_i changes sign the right-hand side is continuous but its slope
// jumps, and a step across it would lose RK4's order (local error O(h^2)
// instead of O(h^5)). After every sub-step the switching functions are
// compared at its two ends; on a change of sign the crossing is located on
// the step length s by the Illinois variant of regula falsi (as CVODE's
// rootfinding), every trial being an RK4 step of length s from the sub-step's
// start (its first stage is reused), until the bracket is narrower than
// kKinkTolerance times the sub-step. The sub-step then ends at the bracket's
// far end, just past the kink, and the rest of it is taken as a new step on
// the other side. So each smooth piece is integrated to fourth order; what
// is not seen is an even number of crossings within one sub-step (g leaving
// and re-entering within 0.1 ms at 10 kHz), as with any end-point test.
//
// Failure: a right-hand side returning non-zero (non-finite derivatives, or
// the wall-clock budget spent) ends the call; there is no smaller step to
// retry with, so error() says where and why.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "flextune/integrator.hpp"

namespace flextune {

struct FixedStepSettings {
  double max_substep_s = 1e-4;  ///< the longest RK4 sub-step (s), > 0
};

class FixedStepIntegrator final : public Integrator {
 public:
  /// Bracket width, relative to the sub-step, at which a kink is located.
  static constexpr double kKinkTolerance = 1e-10;
  /// Kinks located within one sub-step before the integrator gives up (the
  /// state chattering on a switching surface rather than crossing it).
  static constexpr int kMaxKinksPerSubstep = 16;

  FixedStepIntegrator(OdeSystem system, std::span<const double> y0, double t0, const FixedStepSettings& settings);

  /// Integrates to exactly `t_out` in equal sub-steps (see above); `t_stop`
  /// must not be before `t_out` (the integrator never passes `t_out`).
  bool advance(double t_out, double t_stop) override;

  /// One sub-step of max_substep_s, shortened to end at `t_stop`.
  bool step(double t_stop) override;

  /// Nothing to restart: RK4 keeps no history across steps.
  void reinitialise() override {}

  [[nodiscard]] double time() const override { return t_; }
  [[nodiscard]] std::span<const double> state() const override { return y_; }
  [[nodiscard]] const std::string& error() const override { return error_; }
  [[nodiscard]] IntegratorStats stats() const override { return stats_; }

 private:
  /// One sub-step from time() to `t_end`, split at the kinks it crosses.
  bool substep(double t_end);
  /// y_out = the RK4 step of length h from (t_, y_), with k1_ = f(t_, y_) given.
  bool rk4_from_start(double h, std::span<double> y_out);
  /// Locates the first kink between the sub-step's start (g_start_) and
  /// length h (state y_end_, g_end_); leaves the step length just past it
  /// in `length` and the state there in y_end_.
  bool locate_kink(double h, double& length);
  bool evaluate_rhs(double t, std::span<const double> y, std::span<double> dydt);
  bool evaluate_switching(double t, std::span<const double> y, std::span<double> g);
  bool fail(std::string message);

  OdeSystem system_;
  double t_;
  double max_substep_s_;
  std::vector<double> y_;
  // Work arrays, sized once: stages, the stage argument, the trial and end states.
  std::vector<double> k1_, k2_, k3_, k4_, stage_, y_end_, y_trial_;
  // Switching functions at the sub-step's start, its end and a trial point.
  std::vector<double> g_start_, g_end_, g_trial_;
  std::string error_;
  IntegratorStats stats_;
};

}  // namespace flextune
