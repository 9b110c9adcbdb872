// SUNDIALS CVODE (BDF, Newton, dense direct linear solver) behind RAII
// handles. The system is given as callbacks; the Jacobian is analytic when
// the system provides one, CVODE's difference quotients otherwise.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>

namespace flextune {

struct CvodeSettings {
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-10;
  double max_step_s = 0;      ///< 0: none
  long max_steps_per_call = 100000;
};

/// An ODE dy/dt = f(t, y). `rhs` returns 0 on success, > 0 for a recoverable
/// failure (CVODE retries with a smaller step), < 0 to abort.
struct OdeSystem {
  int size = 0;
  std::function<int(double t, std::span<const double> y, std::span<double> dydt)> rhs;
  /// Optional analytic Jacobian, row-major n x n.
  std::function<int(double t, std::span<const double> y, std::span<double> jacobian)> jacobian;
  /// Optional switching functions g(t, y) whose zero crossings are kinks of
  /// the right-hand side; the integrator stops there and restarts its BDF
  /// history instead of stepping across the kink.
  int switching_functions = 0;
  std::function<int(double t, std::span<const double> y, std::span<double> g)> switching;
};

struct CvodeStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_convergence_failures = 0;
  long restarts = 0;  ///< BDF restarts (at ticks when asked, and at kinks)
};

class CvodeIntegrator {
 public:
  CvodeIntegrator(OdeSystem system, std::span<const double> y0, double t0, const CvodeSettings& settings);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Integrates to `t_out` without stepping past `t_stop` (>= t_out).
  /// Returns false and sets `error()` when CVODE fails.
  bool advance(double t_out, double t_stop);

  /// Takes one internal step without passing `t_stop`; returns false on
  /// failure. `time()` and `state()` are then at the step's end.
  bool step(double t_stop);

  /// The interpolated state at `t`, within the last step (dense output).
  bool interpolate(double t, std::span<double> y) const;

  /// Restarts the BDF history from the current state (after a jump in the
  /// right-hand side) or from a new state.
  void reinitialise();
  void reinitialise(std::span<const double> y);

  [[nodiscard]] double time() const { return t_; }
  [[nodiscard]] std::span<const double> state() const;
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] CvodeStats stats() const;

 private:
  struct Handles;
  [[nodiscard]] CvodeStats current_stats() const;
  bool set_stop_time(double t_stop);
  /// CVode towards t_out with `task` (CV_NORMAL, CV_ONE_STEP); sets error() on failure.
  int call_cvode(double t_out, int task);
  std::unique_ptr<Handles> handles_;
  OdeSystem system_;
  double t_;
  long max_steps_per_call_;  ///< CVODE's cap per call, and advance()'s across kinks
  std::string error_;
  CvodeStats before_restarts_;  // counters accumulated before the last CVodeReInit
};

}  // namespace flextune
