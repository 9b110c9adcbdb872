// SUNDIALS CVODE (BDF, Newton, dense direct linear solver) behind RAII
// handles. The system is given as callbacks; the Jacobian is analytic when
// the system provides one, CVODE's difference quotients otherwise.
#pragma once

#include <memory>
#include <span>
#include <string>

#include "flextune/integrator.hpp"

namespace flextune {

struct CvodeSettings {
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-10;
  double max_step_s = 0;      ///< 0: none
  long max_steps_per_call = 100000;
};

class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(OdeSystem system, std::span<const double> y0, double t0, const CvodeSettings& settings);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Integrates to `t_out` without stepping past `t_stop` (>= t_out).
  /// Returns false and sets `error()` when CVODE fails.
  bool advance(double t_out, double t_stop) override;

  /// Takes one internal step without passing `t_stop`; returns false on
  /// failure. `time()` and `state()` are then at the step's end.
  bool step(double t_stop) override;

  /// The interpolated state at `t`, within the last step (dense output).
  bool interpolate(double t, std::span<double> y) const;

  /// Restarts the BDF history from the current state (after a jump in the
  /// right-hand side) or from a new state.
  void reinitialise() override;
  void reinitialise(std::span<const double> y);

  [[nodiscard]] double time() const override { return t_; }
  [[nodiscard]] std::span<const double> state() const override;
  [[nodiscard]] const std::string& error() const override { return error_; }
  [[nodiscard]] IntegratorStats stats() const override;

 private:
  struct Handles;
  [[nodiscard]] IntegratorStats current_stats() const;
  bool set_stop_time(double t_stop);
  /// CVode towards t_out with `task` (CV_NORMAL, CV_ONE_STEP); sets error() on failure.
  int call_cvode(double t_out, int task);
  std::unique_ptr<Handles> handles_;
  OdeSystem system_;
  double t_;
  long max_steps_per_call_;  ///< CVODE's cap per call, and advance()'s across kinks
  std::string error_;
  IntegratorStats before_restarts_;  // counters accumulated before the last CVodeReInit
};

}  // namespace flextune
