// The surface a simulation drives an ODE integrator through: the system as
// callbacks, the counters, and the few calls the sampled run makes (advance
// to an instant, one step, restart, state). Two implementations:
// CvodeIntegrator (BDF, adaptive, cvode_integrator.hpp) and
// FixedStepIntegrator (classical RK4 aligned with the control tick,
// fixed_step_integrator.hpp).
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace flextune {

/// An ODE dy/dt = f(t, y). `rhs` returns 0 on success, > 0 for a recoverable
/// failure (CVODE retries with a smaller step; the fixed-step integrator
/// cannot and stops), < 0 to abort.
struct OdeSystem {
  int size = 0;
  std::function<int(double t, std::span<const double> y, std::span<double> dydt)> rhs;
  /// Optional analytic Jacobian, row-major n x n (CVODE only).
  std::function<int(double t, std::span<const double> y, std::span<double> jacobian)> jacobian;
  /// Optional switching functions g(t, y) whose zero crossings are kinks of
  /// the right-hand side; the integrator ends a step there instead of
  /// stepping across the kink (CVODE also restarts its BDF history).
  int switching_functions = 0;
  std::function<int(double t, std::span<const double> y, std::span<double> g)> switching;
  /// Optional decay rates lambda_i >= 0 (1/s), one per state: on the smooth
  /// piece that starts at (t, y), dy_i/dt = -lambda_i y_i + N_i(t, y) with
  /// N_i slow (the Jm = 0 plant's motor angle, plant.hpp). The rates must be
  /// constant while every switching function keeps its sign: they are asked
  /// for again only when one has changed. The fixed step then integrates the
  /// decay exactly (fixed_step_integrator.hpp); CVODE ignores it.
  std::function<void(double t, std::span<const double> y, std::span<double> rates)> decay_rates;
  /// With decay_rates, optional, one index per state or none: what decays is
  /// y_i - y_anchor(i) (-1: y_i itself). An anchor has rate 0 and no anchor
  /// of its own and comes before the states anchored on it. (The motor angle
  /// decays towards the link angle.)
  std::vector<int> decay_anchors;
};

/// Work counters of one run. Fields an integrator does not have stay 0.
struct IntegratorStats {
  long steps = 0;            ///< accepted steps (CVODE) or RK4 sub-steps taken, kink splits included
  long rhs_evaluations = 0;  ///< right-hand-side evaluations, kink location included
  long jacobian_evaluations = 0;            ///< CVODE only
  long error_test_failures = 0;             ///< CVODE only
  long nonlinear_convergence_failures = 0;  ///< CVODE only
  long restarts = 0;  ///< CVODE: BDF restarts (at ticks when asked, and at kinks)
  long kinks = 0;     ///< fixed step: sub-steps ended at a located kink
};

class Integrator {
 public:
  virtual ~Integrator() = default;

  /// Integrates to `t_out` without stepping past `t_stop` (>= t_out).
  /// Returns false and sets `error()` on failure.
  virtual bool advance(double t_out, double t_stop) = 0;

  /// Takes one step without passing `t_stop`; returns false on failure.
  /// `time()` and `state()` are then at the step's end.
  virtual bool step(double t_stop) = 0;

  /// Called after a jump in the right-hand side (a new held torque): an
  /// integrator with a history restarts it there.
  virtual void reinitialise() = 0;

  [[nodiscard]] virtual double time() const = 0;
  [[nodiscard]] virtual std::span<const double> state() const = 0;
  [[nodiscard]] virtual const std::string& error() const = 0;
  [[nodiscard]] virtual IntegratorStats stats() const = 0;
};

}  // namespace flextune
