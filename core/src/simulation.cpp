#include "flextune/simulation.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "flextune/algebraic_loop.hpp"
#include "flextune/difference_jacobian.hpp"
#include "flextune/errors.hpp"
#include "flextune/fixed_step_integrator.hpp"
#include "flextune/kinematics.hpp"
#include "flextune/motor_speed_feedback.hpp"
#include "flextune/prepared_law.hpp"
#include "flextune/sampled_integration.hpp"
#include "flextune/series_decimation.hpp"

namespace flextune {

const char* run_status_name(RunStatus status) { return status == RunStatus::ok ? "ok" : "diverged"; }

const char* divergence_kind_name(DivergenceKind kind) {
  switch (kind) {
    case DivergenceKind::none:
      return "none";
    case DivergenceKind::unstable:
      return "unstable";
    case DivergenceKind::solver:
      return "solver";
    case DivergenceKind::budget:
      return "budget";
  }
  return "none";
}

namespace {

/// What ended a diverged run, before it is classified (DivergenceKind).
enum class Stop {
  tip_error,       ///< a recorded sample's tip error passed divergence_tip_error_m
  non_finite,      ///< a recorded sample's state or torque was not finite
  integrator,      ///< the integrator failed, or CVODE took too many steps between two samples, or had no dense output
  algebraic_loop,  ///< the torque/speed loop or the law's own loop had no solution
  step_budget,     ///< integrator.max_steps was spent
  wall_clock,      ///< wall_clock_budget_s was spent
};

/// `t` for a sentence: "0.927 ms" under a second, "1.23 s" above.
std::string instant_text(double t_s) {
  char buffer[48];
  if (std::abs(t_s) < 1) {
    std::snprintf(buffer, sizeof buffer, "%.3g ms", t_s * 1e3);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.3g s", t_s);
  }
  return buffer;
}

/// A magnitude for a sentence, three significant digits.
std::string short_number(double value) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

bool all_finite(std::span<const double> y) {
  return std::all_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); });
}

/// The last state a diverged run reached, as a sample plus the speeds the
/// classification looks at.
struct FinalState {
  Sample sample;
  JointVector link_speed_rad_per_s;
  JointVector motor_speed_rad_per_s;  ///< NaN where unknown (an unsolved loop)
};

using Clock = std::chrono::steady_clock;

/// Copies the integrator's counters into the result on every way out of a run.
struct StatsOnExit {
  LawResult& result;
  const Integrator& ode;
  ~StatsOnExit() { result.integrator_stats = ode.stats(); }
};

/// Everything one law's run needs, built once from the scenario.
class LawRun {
 public:
  LawRun(const Scenario& scenario, size_t law_index, const SimulationOptions& options)
      : s_(scenario),
        options_(options),
        prepared_(prepare_law(scenario, law_index)),
        goal_tip_(plant_.arm().tip_position(move_.goal())),
        metrics_(goal_tip_, (goal_tip_ - plant_.arm().tip_position(move_.start())).norm(),
                 scenario.precision_band_m, plant_.joint_count()),
        started_(Clock::now()),
        series_(static_cast<std::size_t>(output_count()), options.max_series_points) {
    result_.settings = law_;
    result_.label = prepared_.label;
    result_.spatial = plant_.arm().spatial();
    result_.gains = gains_;
    result_.model_error = prepared_.error;
  }

  [[nodiscard]] const Gains& gains() const { return gains_; }

  LawResult run() {
    if (s_.timing.mode == TimingMode::continuous) {
      run_continuous();
    } else {
      run_sampled();
    }
    result_.metrics = metrics_.finish();
    result_.series = series_.finish();
    result_.wall_time_s = std::chrono::duration<double>(Clock::now() - started_).count();
    return std::move(result_);
  }

 private:
  CvodeSettings cvode_settings() const {
    CvodeSettings c;
    c.relative_tolerance = s_.integrator.relative_tolerance;
    c.absolute_tolerance = s_.integrator.absolute_tolerance;
    c.max_step_s = s_.integrator.max_step_s;
    c.max_steps_per_call = std::min<long>(s_.integrator.max_steps, 200000);
    return c;
  }

  Sample make_sample(double t, const PlantState& ps, const JointVector& torque, const JointVector& qe_estimate) const {
    Sample sm(plant_.joint_count());
    sm.t_s = t;
    // After the move the desired pose is the goal: reuse its tip rather than
    // evaluate the move and the kinematics again (most samples of a run).
    const bool moving = t < move_.end_time_s();
    sm.qd = moving ? move_.at(t).q_rad : move_.goal();
    sm.q = ps.q;
    sm.qe = ps.qe;
    sm.qe_estimate = qe_estimate;
    sm.tip_desired = moving ? plant_.arm().tip_position(sm.qd) : goal_tip_;
    sm.tip = plant_.arm().tip_position(sm.qe);
    sm.torque = torque;
    return sm;
  }

  /// Records a sample; returns false (and marks the run diverged) on a
  /// non-finite state, a tip error above the bound, or an exhausted budget.
  bool record(double t, const PlantState& ps, const JointVector& torque, const JointVector& qe_estimate,
              const Integrator& ode) {
    const Sample sm = make_sample(t, ps, torque, qe_estimate);
    result_.end_time_s = t;
    const bool finite = ps.qe.allFinite() && ps.dqe.allFinite() && ps.q.allFinite() && ps.dq.allFinite() &&
                        torque.allFinite() && qe_estimate.allFinite();
    if (!finite) return stop_with_final_state(t, Stop::non_finite, "non-finite state or torque");
    const double tip_error = sm.tip_error().norm();
    metrics_.add(sm);
    emit(sm);
    if (tip_error > s_.divergence_tip_error_m) {
      return diverge(t, Stop::tip_error,
                     "tip error " + format_number(tip_error) + " m exceeds divergence_tip_error_m = " +
                         format_number(s_.divergence_tip_error_m) + " m");
    }
    // The step count and the clock are read every 64 samples: reading them
    // at every sample cost a fifth of a fast run.
    if (++samples_since_check_ < 64) return true;
    samples_since_check_ = 0;
    result_.integrator_stats = ode.stats();
    if (result_.integrator_stats.steps > s_.integrator.max_steps) {
      return stop_with_final_state(t, Stop::step_budget, step_budget_message());
    }
    if (over_wall_clock_budget()) return stop_with_final_state(t, Stop::wall_clock, wall_clock_message());
    return true;
  }

  /// Hands a sample to the series and the callback, when they are asked for.
  void emit(const Sample& sm) {
    last_emitted_t_ = sm.t_s;
    if (options_.record_series) series_.add(sm);
    if (options_.on_sample) options_.on_sample(sm);
  }

  [[nodiscard]] bool full_samples() const { return options_.record_series || static_cast<bool>(options_.on_sample); }

  // ---- the last state reached, for a diverged run's final sample ----

  /// Keeps the integrator's state at `t` (plant, then the controller's state
  /// in continuous timing) with the torque held and the law's link estimate,
  /// when it is finite: a later failure may leave a non-finite one.
  void keep_reached(double t, std::span<const double> y, const JointVector& torque, const JointVector& estimate) {
    if (!all_finite(y)) return;
    reached_t_ = t;
    reached_y_.assign(y.begin(), y.end());
    reached_torque_ = torque;
    reached_estimate_ = estimate;
  }

  /// The last finite state kept, as a sample with its speeds; empty when none.
  std::optional<FinalState> final_state() const {
    if (reached_t_ < 0) return std::nullopt;
    const std::span<const double> y(reached_y_);
    const int np = plant_.state_size();
    PlantState ps = plant_.unpack(y.first(static_cast<size_t>(np)));
    JointVector torque = reached_torque_;
    JointVector estimate = reached_estimate_;
    if (s_.timing.mode == TimingMode::continuous) {
      // The torque and, for Jm = 0, the motor speed are the law's answer at
      // this state; an unsolved loop leaves them unknown.
      const LoopSolution sol = evaluate_continuous(reached_t_, y);
      constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
      const int n = plant_.joint_count();
      const JointVector unknown = JointVector::Constant(n, kUnknown);
      torque = sol.converged ? sol.output.torque_N_m : unknown;
      estimate = sol.converged ? sol.output.link_estimate_rad : unknown;
      if (plant_.reduced_order()) ps.dq = sol.converged ? sol.measurement.dq_rad_per_s : unknown;
    } else if (plant_.reduced_order()) {
      ps.dq = plant_.motor_speed(y, torque);
    }
    return FinalState{make_sample(reached_t_, ps, torque, estimate), ps.dqe, ps.dq};
  }

  /// Ends the run at `t` for `stop`, classified from the last finite state
  /// reached, which also becomes the series' last sample when it is later
  /// than the last one recorded.
  bool stop_with_final_state(double t, Stop stop, std::string reason) {
    const std::optional<FinalState> f = final_state();
    diverge(t, stop, std::move(reason), f ? &*f : nullptr);
    // Between the last sample handed out and the divergence time (a
    // continuous run's step may end past a sample that was not finite).
    if (f && full_samples() && f->sample.t_s > last_emitted_t_ + 1e-12 && f->sample.t_s <= t + 1e-12) emit(f->sample);
    return false;
  }

  /// Ends the run after the integrator stopped at its current state.
  bool stop_at_integrator(const Integrator& ode, Stop stop, std::string reason, const JointVector& torque,
                          const JointVector& estimate) {
    keep_reached(ode.time(), ode.state(), torque, estimate);
    return stop_with_final_state(ode.time(), stop, std::move(reason));
  }

  /// The move's speed scale for kRunawaySpeedFactor: its peak joint speed,
  /// at least kMinimumSpeedScale_rad_per_s (rad/s).
  double speed_scale_rad_per_s() const {
    const double peak = move_.duration_s() > 0
                            ? move_.at(move_.start_time_s() + 0.5 * move_.duration_s()).dq_rad_per_s.cwiseAbs().maxCoeff()
                            : 0.0;
    return std::max(peak, kMinimumSpeedScale_rad_per_s);
  }

  /// The evidence that the motion had run away at `f`, in words; empty when
  /// it had not: its tip error past divergence_tip_error_m, or a link or
  /// motor speed past kRunawaySpeedFactor times the move's speed scale.
  std::string runaway_evidence(const FinalState& f) const {
    const double tip_error = f.sample.tip_error().norm();
    if (std::isfinite(tip_error) && tip_error > s_.divergence_tip_error_m) {
      return "tip error " + short_number(tip_error) + " m, past divergence_tip_error_m = " +
             format_number(s_.divergence_tip_error_m) + " m";
    }
    const double scale = speed_scale_rad_per_s();
    const double bound = kRunawaySpeedFactor * scale;
    std::string what;
    double fastest = 0;
    for (int i = 0; i < 2; ++i) {
      const double link = std::abs(f.link_speed_rad_per_s(i));
      const double motor = std::abs(f.motor_speed_rad_per_s(i));
      if (std::isfinite(link) && link > fastest) {
        fastest = link;
        what = "link " + std::to_string(i + 1);
      }
      if (std::isfinite(motor) && motor > fastest) {
        fastest = motor;
        what = "motor " + std::to_string(i + 1);
      }
    }
    if (fastest <= bound) return "";
    return what + " at " + short_number(fastest) + " rad/s, over " + short_number(kRunawaySpeedFactor) +
           " times the move's peak joint speed of " + short_number(scale) + " rad/s";
  }

  /// Marks the run diverged at `t` and classifies it (DivergenceKind) from
  /// `stop` and, for the stops that are not by themselves a verdict, from the
  /// last finite state reached, `final` (null: none).
  bool diverge(double t, Stop stop, std::string reason, const FinalState* final = nullptr) {
    result_.status = RunStatus::diverged;
    result_.end_time_s = t;
    result_.diverged_reason = std::move(reason);
    const std::string at = instant_text(t);
    if (stop == Stop::wall_clock) {
      result_.divergence_kind = DivergenceKind::budget;
      const std::string request_stop = options_.control ? options_.control->stop_reason() : "";
      result_.divergence_summary =
          request_stop.empty() ? "Stopped: the run's wall-clock budget of " + format_number(s_.wall_clock_budget_s) +
                                     " s was spent at " + at + " of simulated time."
                               : "Stopped at " + at + " of simulated time: " + request_stop + ".";
      return false;
    }
    if (stop == Stop::tip_error) {
      result_.divergence_kind = DivergenceKind::unstable;
      result_.divergence_summary = "Unstable: the tip error grew past " + format_number(s_.divergence_tip_error_m) +
                                   " m at " + at + ".";
      return false;
    }
    const std::string evidence = final ? runaway_evidence(*final) : "";
    if (!evidence.empty()) {
      result_.divergence_kind = DivergenceKind::unstable;
      const char* what = "The solver gave up";
      if (stop == Stop::algebraic_loop) what = "The torque equation had no solution";
      if (stop == Stop::non_finite) what = "The numbers overflowed";
      if (stop == Stop::step_budget) what = "The run used up its integrator.max_steps";
      result_.divergence_summary = std::string(what) + " at " + at + " while the motion was running away (" +
                                   evidence + "): the loop is unstable at these settings.";
      return false;
    }
    if (stop == Stop::step_budget) {
      result_.divergence_kind = DivergenceKind::budget;
      result_.divergence_summary = "Stopped: the run's step budget of integrator.max_steps = " +
                                   std::to_string(s_.integrator.max_steps) + " was spent at " + at +
                                   " of simulated time.";
      return false;
    }
    result_.divergence_kind = DivergenceKind::solver;
    const char* what = "the integrator could not go on";
    if (stop == Stop::algebraic_loop) what = "the torque equation had no solution";
    if (stop == Stop::non_finite) what = "a number became infinite or undefined";
    const MotorSpeedFeedback feedback = feedback_at_last_state();
    if (const std::string note = over_compensation_note(feedback); !note.empty()) {
      result_.divergence_summary = "The solver stopped at " + at + ": " + note;
      return false;
    }
    if (const std::string note = under_compensation_note(feedback); !note.empty()) {
      result_.divergence_summary = "The solver stopped at " + at + ": " + note;
      return false;
    }
    if (const std::string note = motor_runaway_note(feedback); !note.empty()) {
      result_.divergence_kind = DivergenceKind::unstable;
      result_.divergence_summary = "Unstable: " + note + " The solver stopped at " + at + ".";
      return false;
    }
    if (const std::string note = closed_loop_pole_note(); !note.empty()) {
      result_.divergence_kind = DivergenceKind::unstable;
      result_.divergence_summary = "Unstable: " + note + " The solver stopped at " + at + ".";
      return false;
    }
    result_.divergence_summary = std::string("Solver failure: ") + what + " at " + at +
                                 " while the motion was still within its normal range, so this is a numerical "
                                 "failure, not a sign of instability.";
    return false;
  }

  /// The law's speed feedback at the last finite state reached, in
  /// continuous timing (motor_speed_feedback.hpp); not ok otherwise.
  MotorSpeedFeedback feedback_at_last_state() const {
    if (s_.timing.mode != TimingMode::continuous || reached_t_ < 0) return {};
    const std::span<const double> y(reached_y_);
    const auto np = static_cast<size_t>(plant_.state_size());
    return motor_speed_feedback(plant_, *controller_, reached_t_, y.first(np), y.subspan(np));
  }

  /// "joint 2: d Gm/d dq = 30.1 against xi + Fv = 21.9 N m s/rad".
  static std::string slope_text(const MotorSpeedFeedback& f, int i, const char* damping_name) {
    return "joint " + std::to_string(i + 1) + ": d Gm/d dq = " + short_number(f.law_slope_N_m_s_per_rad(i, i)) +
           " against " + damping_name + " = " + short_number(f.drive_damping_N_m_s_per_rad(i)) + " N m s/rad";
  }

  /// Why a continuous run with Jm = 0 stopped where the plant has more dry
  /// friction than the law compensates on a joint whose law feeds the motor
  /// speed back more steeply than the drive damps it: the speed equation
  /// (xi + Fv - S) dq + (Fs - Fs^) sign(dq) = r then has three consistent
  /// speeds wherever |r| < Fs - Fs^ (docs/model.md). Empty otherwise.
  std::string under_compensation_note(const MotorSpeedFeedback& f) const {
    if (!f.ok || !plant_.reduced_order()) return "";
    const JointVector fs_hat = controller_->dry_friction_feedback();
    const JointVector& fs = plant_.drives().dry_friction_N_m;
    for (int i = 0; i < plant_.joint_count(); ++i) {
      if (fs(i) > fs_hat(i) && f.excess_N_m_s_per_rad(i) > 0) {
        return "with no motor inertia a motor about to stick has three consistent speeds: the plant has more dry "
               "friction than the law compensates (joint " +
               std::to_string(i + 1) + ": Fs = " + short_number(fs(i)) + " against Fs^ = " + short_number(fs_hat(i)) +
               " N m), and the law's torque rises with the motor speed faster than the drive damps it (d Gm/d dq = " +
               short_number(f.law_slope_N_m_s_per_rad(i, i)) + " against xi + Fv = " +
               short_number(f.drive_damping_N_m_s_per_rad(i)) + " N m s/rad). An exact friction model runs.";
      }
    }
    return "";
  }

  /// Why a continuous run with Jm > 0 stopped where the motor speeds' own
  /// loop, linearised at the last state, grows: the law's speed feedback
  /// outweighs the drive's damping. Empty otherwise.
  std::string motor_runaway_note(const MotorSpeedFeedback& f) const {
    if (!f.ok || plant_.reduced_order() || f.growth_rate_per_s <= 0) return "";
    const int i = f.joint_of_largest_excess();
    const bool dry = plant_.drives().dry_friction_N_m.maxCoeff() > 0;
    return "the law's torque rises with the motor speed faster than the drive damps it (" +
           slope_text(f, i, dry ? "xi + Fv + d(Fs tanh(dq / v_s))/d dq" : "xi + Fv") +
           "), so with motor inertia the motor speeds run away, e-fold every " +
           duration_text(1.0 / f.growth_rate_per_s) + " (linearised at the last state).";
  }

  /// Why a continuous run that stopped with its state in range was growing:
  /// the closed loop linearised at the last state reached (CVODE's own
  /// Jacobian) has a pole far enough right that the motion grew by e^3 or
  /// more since the start at that rate, and not a speck of round-off beside
  /// the stiff modes (above 1e-3 of the spectral radius). MBC with a -10 %
  /// damping error and no dry friction: a real pole at about +1440 1/s
  /// (DESIGN.md 6.5), CVODE stopping at 7.6 ms with every speed in range.
  /// Empty otherwise, or when the Jacobian cannot be formed there.
  std::string closed_loop_pole_note() const {
    if (!closed_loop_jacobian_) return "";
    const auto n = static_cast<Eigen::Index>(reached_y_.size());
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jac(n, n);
    const std::span<double> entries(jac.data(), static_cast<size_t>(n * n));
    // The last state reached, or where the loop has no answer there (its fold), the last sample's.
    double at_t = reached_t_;
    if (reached_t_ <= 0 || closed_loop_jacobian_(reached_t_, reached_y_, entries) != 0 || !jac.allFinite()) {
      if (sample_t_ <= 0 || sample_y_.size() != reached_y_.size() ||
          closed_loop_jacobian_(sample_t_, sample_y_, entries) != 0 || !jac.allFinite()) {
        return "";
      }
      at_t = sample_t_;
    }
    const Eigen::EigenSolver<Eigen::MatrixXd> eigen(Eigen::MatrixXd(jac), false);
    if (eigen.info() != Eigen::Success) return "";
    const Eigen::VectorXcd poles = eigen.eigenvalues();
    Eigen::Index right = 0;
    poles.real().maxCoeff(&right);
    const double rate = poles(right).real();
    const double radius = poles.cwiseAbs().maxCoeff();
    if (!(rate * at_t >= 3) || rate < 1e-3 * radius) return "";
    const double frequency_Hz = std::abs(poles(right).imag()) / (2 * kPi);
    const std::string pole = frequency_Hz > 0.01 * rate
                                 ? "poles at +" + short_number(rate) + " 1/s, " + short_number(frequency_Hz) + " Hz"
                                 : "a real pole at +" + short_number(rate) + " 1/s";
    return "the closed loop linearised at " + instant_text(at_t) + " has " + pole +
           ", so the motion was growing, e-fold every " + duration_text(1.0 / rate) + ".";
  }

  /// A short duration for a sentence: "19.7 ns", "3.2 us", "1.5 ms", "2 s".
  static std::string duration_text(double s) {
    char buffer[48];
    if (s < 1e-6) {
      std::snprintf(buffer, sizeof buffer, "%.3g ns", s * 1e9);
    } else if (s < 1e-3) {
      std::snprintf(buffer, sizeof buffer, "%.3g us", s * 1e6);
    } else {
      return instant_text(s);
    }
    return buffer;
  }

  /// Why a continuous run with Jm = 0 whose law compensates more Coulomb
  /// friction than the plant has cannot go on, in plain words; empty when
  /// that is not the case. The plant's dead zone then has a negative net
  /// level: a motor near rest could turn either way or stay, so the model's
  /// motor speed is not determined (algebraic_loop.hpp), and the loop has no
  /// answer that varies continuously with the state. With motor inertia the
  /// speed is a state again; with sampled timing the torque is held.
  /// Motor inertia is not offered as the remedy where the law's speed
  /// feedback outweighs the drive's damping (`f`, MBC): there it makes the
  /// motor run away.
  std::string over_compensation_note(const MotorSpeedFeedback& f) const {
    if (s_.timing.mode != TimingMode::continuous || !plant_.reduced_order()) return "";
    const JointVector fs_hat = controller_->dry_friction_feedback();
    const JointVector& fs = plant_.drives().dry_friction_N_m;
    for (int i = 0; i < plant_.joint_count(); ++i) {
      if (fs_hat(i) > fs(i)) {
        const bool runs_away_with_inertia = f.ok && f.excess_N_m_s_per_rad(i) > 0;
        return "the law compensates more dry friction than the plant has (joint " + std::to_string(i + 1) +
               ": Fs^ = " + short_number(fs_hat(i)) + " N m against Fs = " + short_number(fs(i)) +
               " N m), and with no motor inertia a motor near rest could then turn either way. " +
               (runs_away_with_inertia
                    ? "Sampled timing resolves it; with motor inertia this law's speed feedback is unstable (" +
                          slope_text(f, i, "xi + Fv") + ")."
                    : std::string("Motor inertia (plant.motor_inertia_kg_m2) or sampled timing resolves it."));
      }
    }
    return "";
  }

  /// The run's own budget, or its request's deadline or cancellation (RunControl).
  bool over_wall_clock_budget() const {
    if (options_.control && options_.control->stopped()) return true;
    return s_.wall_clock_budget_s > 0 &&
           std::chrono::duration<double>(Clock::now() - started_).count() > s_.wall_clock_budget_s;
  }

  std::string wall_clock_message() const {
    const std::string request_stop = options_.control ? options_.control->stop_reason() : "";
    if (!request_stop.empty()) return request_stop;
    return "wall-clock budget of " + format_number(s_.wall_clock_budget_s) + " s exceeded";
  }

  std::string step_budget_message() const {
    return "more than integrator.max_steps = " + std::to_string(s_.integrator.max_steps) + " integrator steps";
  }

  /// Asked by every right-hand-side evaluation: true once the budget is
  /// spent, and the evaluation then fails (< 0), which ends the integrator call
  /// in progress. Without it a single call could outlast the budget many
  /// times: one creeping with tiny steps, or a stiff joint (1e9 N m/rad)
  /// chattering on a dry-friction kink, restarted at each of up to 10000
  /// kinks (tests/load/test_numerical_faults.cpp). The clock is read every
  /// 256 evaluations.
  bool out_of_time() {
    if (!out_of_time_ && (++evaluations_ & 255) == 0) out_of_time_ = over_wall_clock_budget();
    return out_of_time_;
  }

  /// Ends the run where the integrator failed: on the budget, when
  /// out_of_time() stopped it.
  bool integrator_failed(const Integrator& ode, const JointVector& torque, const JointVector& estimate) {
    if (out_of_time_) return stop_at_integrator(ode, Stop::wall_clock, wall_clock_message(), torque, estimate);
    return stop_at_integrator(ode, Stop::integrator, ode.error(), torque, estimate);
  }

  long output_count() const { return static_cast<long>(std::floor(s_.duration_s / s_.output_period_s + 1e-9)) + 1; }
  double output_time(long j) const { return std::min(static_cast<double>(j) * s_.output_period_s, s_.duration_s); }

  // ---- continuous-time control: the controller's state joins the ODE ----

  /// The law's answer at the state `y` (plant, then the controller's state).
  /// The algebraic motor speed of the reduced order is solved at every
  /// evaluation, from a starting point that is a function of the state
  /// alone (the link speed, close to the motor speed when the deflection
  /// rate is small): a warm start from the previous evaluation would make
  /// the right-hand side depend on the call history at round-off level,
  /// which wrecked CVODE's difference-quotient Jacobian (20 times more
  /// steps on the paper's MBC run).
  LoopSolution evaluate_continuous(double t, std::span<const double> y) const {
    const auto np = static_cast<size_t>(plant_.state_size());
    return evaluate_continuous_law(plant_, *controller_, t, y.first(np), y.subspan(np));
  }

  /// Jm = 0 only: the same answer near a state whose motor speed `near`
  /// (rad/s) is known, the loop started there: a difference Jacobian's
  /// columns move the state by about 1e-6, so their loops start a step from
  /// their root. Still a function of the state and `near` alone; its answer
  /// differs from evaluate_continuous's by the loop's tolerance at most.
  LoopSolution evaluate_continuous_near(double t, std::span<const double> y, const JointVector& near) const {
    const auto np = static_cast<size_t>(plant_.state_size());
    return solve_motor_speed_loop(plant_, *controller_, t, y.first(np), y.subspan(np), near);
  }

  /// Steps between two samples after which a continuous run checks whether
  /// its motion has run away (a settling run takes about one step per 1 ms
  /// sample). An unstable MBC run can approach the fold of its Jm = 0
  /// torque/speed loop, where the motor speed has no continuation, with ever
  /// smaller steps: stiffness -10 % at tr5 = 0.005 s crept 72,177 steps in
  /// 5 s with its tip error past 0.5 m, where max_steps_per_call (100,000)
  /// would end it only later.
  static constexpr long kCreepingSteps = 1000;

  /// The last state kept shows the motion running away (runaway_evidence).
  bool running_away() const {
    const std::optional<FinalState> f = final_state();
    return f && !runaway_evidence(*f).empty();
  }

  void run_continuous() {
    const int np = plant_.state_size();
    const int nc = controller_->state_size();
    std::vector<double> y0(static_cast<size_t>(np + nc), 0.0);
    plant_.pack(plant_.at_rest(move_.start()), std::span<double>(y0).first(static_cast<size_t>(np)));
    // The torque that held the links before t = 0 (zero for vertical axes), on which a filtering law starts settled.
    controller_->start_state(std::span<double>(y0).subspan(static_cast<size_t>(np)),
                             plant_.arm().gravity_torque(move_.start()));
    // The closed loop's derivative from the law's answer at the state.
    const auto derivative = [&, np](std::span<const double> y, const LoopSolution& sol, std::span<double> dydt) {
      if (!sol.converged) return 1;  // CVODE retries with a smaller step
      plant_.derivative(y.first(static_cast<size_t>(np)), sol.output.torque_N_m, dydt.first(static_cast<size_t>(np)));
      controller_->state_derivative(sol.measurement, y.subspan(static_cast<size_t>(np)), sol.output.torque_N_m,
                                    dydt.subspan(static_cast<size_t>(np)));
      for (double v : dydt) {
        if (!std::isfinite(v)) return 1;
      }
      return 0;
    };
    OdeSystem system;
    system.size = np + nc;
    system.rhs = [&](double t, std::span<const double> y, std::span<double> dydt) {
      if (out_of_time()) return -1;
      return derivative(y, evaluate_continuous(t, y), dydt);
    };
    // No analytic Jacobian: the closed loop contains the law and, for Jm = 0,
    // an implicitly solved speed. See difference_jacobian.hpp for why not
    // CVODE's own difference quotients, and how the increments stay inside
    // the domain where that loop has a solution. Typical magnitudes: 1 rad and 1 rad/s
    // for the plant, 1e-6 rad for a law's deflection estimate.
    std::vector<double> magnitude(static_cast<size_t>(np + nc), 1.0);
    std::fill(magnitude.begin() + np, magnitude.end(), 1e-6);
    // No one-sided columns: a state whose loop has no solution within 2^-6
    // of the base increment on one side is at the loop's fold, an impasse
    // where the Jm = 0 model has no continuation (an unstable run reaching
    // it). One-sided columns let CVODE creep towards the fold instead of
    // failing there: MBC with -10 % damping at tr5 = 0.00809 s took 12,438
    // steps in 5 s for 8e-10 s of simulated time (then hit its wall-clock
    // budget); without them it ends after 265 steps in 6 ms, diverged.
    DifferenceJacobianSettings jacobian_settings;
    jacobian_settings.one_sided_at_boundary = false;
    system.jacobian = [&](double t, std::span<const double> y, std::span<double> jac) {
      // With Jm > 0 the motor speed is a state: no loop to start near.
      if (!plant_.reduced_order()) return difference_jacobian(system.rhs, t, y, magnitude, jac, jacobian_settings);
      if (out_of_time()) return -1;
      const LoopSolution at_y = evaluate_continuous(t, y);
      if (!at_y.converged) return 1;
      const JointVector near = at_y.measurement.dq_rad_per_s;
      const RightHandSide rhs_near = [&](double tc, std::span<const double> yc, std::span<double> dydt) {
        if (out_of_time()) return -1;
        return derivative(yc, evaluate_continuous_near(tc, yc, near), dydt);
      };
      return difference_jacobian(rhs_near, t, y, magnitude, jac, jacobian_settings);
    };
    CvodeIntegrator ode(system, y0, 0.0, cvode_settings());
    const StatsOnExit final_stats{result_, ode};
    // For a stop's classification, while `system` lives (cleared on every way out). One-sided
    // columns allowed: an unstable Jm = 0 run often stops at its loop's fold, where they are the only ones.
    closed_loop_jacobian_ = [&](double t, std::span<const double> y, std::span<double> jac) {
      jacobian_settings.one_sided_at_boundary = true;
      const int status = system.jacobian(t, y, jac);
      jacobian_settings.one_sided_at_boundary = false;
      return status;
    };
    const struct ClearOnExit {
      LawRun& run;
      ~ClearOnExit() { run.closed_loop_jacobian_ = nullptr; }
    } clear_jacobian{*this};

    // Dense output: one CVODE step at a time, every sample inside the step
    // interpolated (cheaper than one CVode call per sample).
    const bool full_samples = this->full_samples();
    const long n_out = output_count();
    std::vector<double> y(static_cast<size_t>(np + nc));
    long steps_taken = 0;
    const long max_steps_per_sample = cvode_settings().max_steps_per_call;
    // The torque and estimate are the law's answer at the state, computed
    // only if the run diverges (final_state()).
    const JointVector unused = JointVector::Zero(plant_.joint_count());
    for (long j = 0; j < n_out; ++j) {
      const double t = output_time(j);
      long steps_since_sample = 0;
      while (t > ode.time() + 1e-12) {
        if (!ode.step(s_.duration_s)) {
          integrator_failed(ode, unused, unused);
          return;
        }
        // The same budgets as record() checks, per step: a run creeping with
        // tiny steps between two samples must still end.
        // CVode(tout) stopped after max_steps_per_call steps towards one
        // sample; stepping one at a time keeps that cap.
        if (++steps_since_sample > max_steps_per_sample) {
          stop_at_integrator(ode, Stop::integrator,
                             "CVODE: CV_TOO_MUCH_WORK (more than " + std::to_string(max_steps_per_sample) +
                                 " steps between two samples)",
                             unused, unused);
          return;
        }
        if (++steps_taken > s_.integrator.max_steps) {
          stop_at_integrator(ode, Stop::step_budget, step_budget_message(), unused, unused);
          return;
        }
        if ((steps_taken & 1023) == 0 && over_wall_clock_budget()) {
          stop_at_integrator(ode, Stop::wall_clock, wall_clock_message(), unused, unused);
          return;
        }
        // A copy per step, for the classification and final sample of a
        // run that diverges later (with or without a series alike).
        keep_reached(ode.time(), ode.state(), unused, unused);
        if (steps_since_sample % kCreepingSteps == 0 && running_away()) {
          stop_at_integrator(ode, Stop::integrator,
                             "CVODE: crept " + std::to_string(steps_since_sample) +
                                 " steps without reaching the next sample while the motion ran away",
                             unused, unused);
          return;
        }
      }
      if (std::abs(t - ode.time()) <= 1e-12) {
        std::copy(ode.state().begin(), ode.state().end(), y.begin());  // no step taken yet, or a step ends here
      } else if (!ode.interpolate(t, y)) {
        stop_with_final_state(t, Stop::integrator, "CVODE: no dense output at t = " + format_number(t));
        return;
      }
      sample_t_ = t;  // where closed_loop_pole_note looks when the last state reached is past the loop's fold
      sample_y_.assign(y.begin(), y.end());
      PlantState ps = plant_.unpack(std::span<const double>(y).first(static_cast<size_t>(np)));
      if (!full_samples) {
        // Metrics need the link and motor angles only: skip the law.
        if (!record(t, ps, unused, ps.q, ode)) return;
        continue;
      }
      const LoopSolution sol = evaluate_continuous(t, y);
      if (!sol.converged) {
        keep_reached(t, y, unused, unused);
        stop_with_final_state(t, Stop::algebraic_loop, "the torque/speed loop has no solution (algebraic loop)");
        return;
      }
      ps.dq = sol.measurement.dq_rad_per_s;
      if (!record(t, ps, sol.output.torque_N_m, sol.output.link_estimate_rad, ode)) return;
    }
  }

  // ---- sampled control with zero-order hold and an optional delay ----
  Measurement measure(double t, std::span<const double> y, const JointVector& applied_torque,
                      const JointVector& previous_q, double h) const {
    PlantState ps = plant_.unpack(y);
    if (plant_.reduced_order()) ps.dq = plant_.motor_speed(y, applied_torque);
    Measurement m = plant_.measurement(t, ps);
    const double res = s_.measurement.encoder_resolution_rad;
    if (res > 0) m.q_rad = (ps.q / res).array().round().matrix() * res;
    if (s_.measurement.velocity == VelocityMeasurement::backward_difference) m.dq_rad_per_s = (m.q_rad - previous_q) / h;
    return m;
  }

  void run_sampled() {
    const int np = plant_.state_size();
    const int nc = controller_->state_size();
    const double h = 1.0 / s_.timing.rate_Hz;
    const PlantState at_rest = plant_.at_rest(move_.start());
    std::vector<double> y0(static_cast<size_t>(np), 0.0);
    plant_.pack(at_rest, y0);
    std::vector<double> xc(static_cast<size_t>(nc), 0.0);
    // Before t = 0 the motors held the links against gravity (zero for
    // vertical axes): that torque is what the first sample's measurement
    // sees applied and what a delay line holds.
    const JointVector holding = plant_.arm().gravity_torque(move_.start());
    controller_->start_state(xc, holding);

    JointVector applied = holding;  // torque held over the current sample (N m)
    OdeSystem system;
    system.size = np;
    system.rhs = [&](double, std::span<const double> y, std::span<double> dydt) {
      if (out_of_time()) return -1;
      plant_.derivative(y, applied, dydt);
      for (double v : dydt) {
        if (!std::isfinite(v)) return 1;
      }
      return 0;
    };
    system.jacobian = [&](double, std::span<const double> y, std::span<double> jac) {
      plant_.jacobian(y, applied, jac);
      return 0;
    };
    // Kinks only exist where there is dry friction to stick on.
    if (plant_.reduced_order() && robot_.dry_friction().maxCoeff() > 0) {
      system.switching_functions = 2 * plant_.joint_count();  // r_i -+ Fs_i per joint
      system.switching = [&](double, std::span<const double> y, std::span<double> g) {
        plant_.dead_zone_switching(y, applied, g);
        return 0;
      };
    }
    // The motor angles' exact decay, for the fixed step's exponential stages.
    if (plant_.reduced_order()) {
      system.decay_rates = [&](double, std::span<const double> y, std::span<double> rates) {
        plant_.motor_decay_rates(y, applied, rates);
      };
      system.decay_anchors = plant_.motor_decay_anchors();
    }
    // CVODE, or RK4 with a whole number of sub-steps per tick
    // (sampled_integration.hpp for the choice, fixed_step_integrator.hpp for
    // the kinks and the output instants inside a tick).
    const SampledIntegration integration = choose_sampled_integration(s_.integrator, h, plant_);
    result_.integrator_method = integration.method;
    result_.substeps_per_tick = integration.substeps_per_tick;
    std::unique_ptr<Integrator> integrator;
    if (integration.method == IntegrationMethod::fixed_step) {
      integrator = std::make_unique<FixedStepIntegrator>(system, y0, 0.0,
                                                         FixedStepSettings{h / integration.substeps_per_tick});
    } else {
      integrator = std::make_unique<CvodeIntegrator>(system, y0, 0.0, cvode_settings());
    }
    Integrator& ode = *integrator;
    const StatsOnExit final_stats{result_, ode};

    std::deque<JointVector> pending(static_cast<size_t>(s_.timing.delay_samples), holding);
    JointVector previous_q = at_rest.q;
    if (s_.measurement.encoder_resolution_rad > 0) {
      const double res = s_.measurement.encoder_resolution_rad;
      previous_q = (previous_q / res).array().round().matrix() * res;
    }
    JointVector estimate = move_.start();
    const long n_out = output_count();
    const long n_ticks = static_cast<long>(std::ceil(s_.duration_s * s_.timing.rate_Hz - 1e-9));
    long j = 0;
    for (long k = 0; k <= n_ticks; ++k) {
      const double t_k = std::min(static_cast<double>(k) * h, s_.duration_s);
      // Control update at the tick: the measurement is the left limit, taken
      // with the torque held over the previous sample.
      const Measurement m = measure(t_k, ode.state(), applied, previous_q, h);
      previous_q = m.q_rad;
      const ControlOutput out = controller_->compute(m, xc);
      if (!out.ok) {
        stop_with_final_state(t_k, Stop::algebraic_loop, "the law's internal algebraic loop has no solution");
        return;
      }
      controller_->advance_state(m, xc, out.torque_N_m, h);
      pending.push_back(out.torque_N_m);
      const JointVector next_applied = pending.front();
      pending.pop_front();
      if (k > 0 && s_.integrator.reinit_at_ticks && next_applied != applied) ode.reinitialise();
      applied = next_applied;
      estimate = out.link_estimate_rad;

      const double t_next = std::min(static_cast<double>(k + 1) * h, s_.duration_s);
      const bool last = k == n_ticks || t_k >= s_.duration_s;
      while (j < n_out && (output_time(j) < t_next - 1e-12 || last)) {
        const double t = output_time(j);
        if (t > ode.time() + 1e-12) {
          if (!ode.advance(t, t_next)) {
            integrator_failed(ode, applied, estimate);
            return;
          }
          keep_reached(ode.time(), ode.state(), applied, estimate);
        }
        PlantState ps = plant_.unpack(ode.state());
        if (plant_.reduced_order()) ps.dq = plant_.motor_speed(ode.state(), applied);
        if (!record(t, ps, applied, estimate, ode)) return;
        ++j;
      }
      if (last) break;
      if (t_next > ode.time() + 1e-12) {
        if (!ode.advance(t_next, t_next)) {
          integrator_failed(ode, applied, estimate);
          return;
        }
        // The left limit at the next tick, for a run that diverges later.
        keep_reached(ode.time(), ode.state(), applied, estimate);
      }
    }
  }

  const Scenario& s_;
  const SimulationOptions& options_;
  PreparedLaw prepared_;
  // Short names for the prepared law's parts.
  const RobotModel& robot_ = prepared_.robot;
  const FlexibleJointPlant& plant_ = prepared_.plant;
  const PointToPointMove& move_ = prepared_.move;
  const LawSettings& law_ = prepared_.law;
  const Gains& gains_ = prepared_.gains;
  const Controller* controller_ = prepared_.controller.get();
  Point3 goal_tip_;
  MetricsAccumulator metrics_;
  Clock::time_point started_;
  SeriesDecimator series_;  ///< the recorded series, thinned as it grows
  int samples_since_check_ = 0;
  double last_emitted_t_ = -std::numeric_limits<double>::infinity();  ///< the last sample handed out (s)
  double reached_t_ = -1;            ///< the last finite state kept (s); < 0: none yet
  std::vector<double> reached_y_;    ///< that state: plant, then the controller's in continuous timing
  JointVector reached_torque_ = JointVector::Zero(plant_.joint_count());    ///< the torque held there (sampled timing) (N m)
  JointVector reached_estimate_ = JointVector::Zero(plant_.joint_count());  ///< the law's link estimate there (sampled timing) (rad)
  /// While a continuous run integrates: the closed loop's Jacobian at (t, y)
  /// (row-major), as CVODE gets it; empty otherwise (closed_loop_pole_note).
  std::function<int(double, std::span<const double>, std::span<double>)> closed_loop_jacobian_;
  double sample_t_ = -1;          ///< continuous timing: the last output sample's time (s); < 0: none yet
  std::vector<double> sample_y_;  ///< its state, plant then controller
  long evaluations_ = 0;     ///< right-hand-side evaluations, for out_of_time()
  bool out_of_time_ = false; ///< the budget ran out inside an integrator call
  LawResult result_;
};

/// Runs law `law_index` again at ten times tighter integration and compares
/// its metrics with `result`'s (convergence.hpp).
void attach_convergence(const Scenario& scenario, size_t law_index, const SimulationOptions& options,
                        LawResult& result) {
  Scenario tight = scenario;
  tight.integrator = tightened_integrator(scenario.integrator, result.integrator_method, result.substeps_per_tick);
  SimulationOptions quiet;
  quiet.record_series = false;
  quiet.control = options.control;
  const LawResult tightened = LawRun(tight, law_index, quiet).run();
  LawConvergence c = compare_metrics(result.metrics, tightened.metrics, tightened.status == result.status,
                                     convergence_floors(scenario));
  c.tightened = tight.integrator;
  c.tightened_divergence = tightened.divergence_summary;
  result.convergence = std::move(c);
}

LawResult run_law(const Scenario& scenario, size_t law_index, const SimulationOptions& options) {
  LawResult result = LawRun(scenario, law_index, options).run();
  if (options.check_convergence) attach_convergence(scenario, law_index, options, result);
  return result;
}

}  // namespace

LawResult simulate_law(const ValidatedScenario& scenario, size_t law_index, const SimulationOptions& options) {
  check_law_index(*scenario, law_index, "laws");
  return run_law(*scenario, law_index, options);
}

LawResult simulate_law(const Scenario& scenario, size_t law_index, const SimulationOptions& options) {
  return simulate_law(ValidatedScenario(scenario), law_index, options);
}

Gains resolve_law_gains(const ValidatedScenario& scenario, size_t law_index) {
  check_law_index(*scenario, law_index, "laws");
  // Building a run resolves the move, the law's model and its gains exactly
  // as simulate_law does; nothing is integrated.
  const SimulationOptions no_output{false, {}};
  return LawRun(*scenario, law_index, no_output).gains();
}

Gains resolve_law_gains(const Scenario& scenario, size_t law_index) {
  return resolve_law_gains(ValidatedScenario(scenario), law_index);
}

SimulationResult simulate(const PreparedRun& run, const SimulationOptions& options) {
  const Scenario& scenario = *run.scenario;
  SimulationResult r;
  r.scenario_name = scenario.name;
  r.move_duration_s = run.move.duration_s();
  r.precision_band_m = scenario.precision_band_m;
  r.start_tip_m = run.start_tip_m;
  r.goal_tip_m = run.goal_tip_m;
  r.spatial = run.spatial;
  r.robot_id = scenario.robot.id;
  r.link_lengths_m = run.robot.lengths_m();
  for (size_t i = 0; i < scenario.laws.size(); ++i) r.laws.push_back(run_law(scenario, i, options));
  return r;
}

SimulationResult simulate(const ValidatedScenario& validated, const SimulationOptions& options) {
  return simulate(prepare_run(validated), options);
}

SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options) {
  return simulate(ValidatedScenario(scenario), options);
}

}  // namespace flextune
