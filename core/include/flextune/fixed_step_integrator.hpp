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
// Stiff decays (OdeSystem::decay_rates): where the system names a decay
// -lambda_i y_i that its right-hand side contains exactly, the step is the
// exponential Runge-Kutta method ETDRK4 of Cox and Matthews (J. Comput.
// Phys. 176, 2002) on y' = -Lambda y + N(t, y): the decay is integrated
// exactly and only N, which is slow, by the fourth-order stages. Its
// weights are the functions phi_k(z) = sum_j z^j / (j + k)! at z = -lambda h;
// at lambda = 0 they are RK4's 1/6, 1/3, 1/3, 1/6 and the step is RK4's.
// The rates are taken at the start of each smooth piece and held over it:
// between two kinks the dead zone's side, and so the rate, does not change.
// Why (docs/benchmarks.md): the Jm = 0 plant's motor angle decays at
// k / (xi + Fv) = 1547 1/s, and holding RK4's error on that mode to 1e-9 rad
// took 16 sub-steps per 1 ms tick.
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
  /// y_out = one step of length h from (t_, y_), with k1_ = f(t_, y_) given:
  /// ETDRK4 with the rates in decay_ when the system has them, else classical
  /// RK4 (which is ETDRK4 at rate 0, bit for bit).
  bool step_from_start(double h, std::span<double> y_out);
  bool etdrk4_from_start(double h, std::span<double> y_out);
  /// ETDRK4's per-state weights for step length h and the rates in decay_.
  void set_exponential_weights(double h);
  /// Whether the rates may differ from those held: first call, or a switching
  /// function's side at the piece's start (g_start_) differs from theirs.
  bool rates_may_have_changed();
  /// Takes the system's decay rates at (t_, y_) for the piece that starts there.
  bool hold_decay_rates();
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
  /// ETDRK4's weights of one state for one step length h (see above).
  struct ExponentialWeights {
    double half_decay = 1;  ///< e^(z/2), z = -lambda h
    double decay = 1;       ///< e^z
    double half_stage = 0;  ///< (h/2) phi1(z/2): the stages' weight on N
    double first = 0;       ///< h (phi1 - 3 phi2 + 4 phi3): on N at the start
    double middle = 0;      ///< h (2 phi2 - 4 phi3): on each of the two middle stages
    double last = 0;        ///< h (4 phi3 - phi2): on the last stage
  };
  // The decay rates held over the current smooth piece (1/s), whether any is
  // positive, the weights and the (h, rates) they were made for.
  std::vector<double> decay_, decay_trial_;
  bool rates_held_ = false;
  std::vector<bool> held_sides_;  // the switching functions' sides they were held on
  bool decaying_ = false;
  std::vector<ExponentialWeights> weights_;
  double weights_h_ = 0;
  bool weights_current_ = false;
  std::vector<int> anchors_;  // OdeSystem::decay_anchors, -1 where none
  // In the decaying variables: N at the start, the start, stage a, another stage.
  std::vector<double> n1_, w_start_, w_a_, w_stage_;
  std::string error_;
  IntegratorStats stats_;
};

}  // namespace flextune
