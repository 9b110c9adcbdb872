#include "flextune/notch_filter.hpp"

#include <cmath>
#include <complex>
#include <utility>

#include "flextune/errors.hpp"

namespace flextune {
namespace {

double zero_damping(double depth_dB, double width) { return width * std::pow(10.0, depth_dB / 20); }

/// The torque filter around a law; see notch_filter.hpp.
class NotchedController final : public Controller {
 public:
  NotchedController(std::unique_ptr<Controller> law, const NotchSettings& s, double period_s)
      : law_(std::move(law)), period_s_(period_s), inner_(law_->state_size()), n_(law_->joint_count()) {
    for (int j = 0; j < n_; ++j) {
      active_[j] = s.frequency_Hz(j) > 0;
      if (!active_[j]) continue;
      w_[j] = 2 * kPi * s.frequency_Hz(j);
      zeta_p_[j] = s.width;
      output_gain_[j] = 2 * w_[j] * (zero_damping(s.depth_dB, s.width) - s.width);
      if (period_s_ > 0) biquad_[j] = notch_biquad(s.frequency_Hz(j), s.depth_dB, s.width, period_s_);
    }
  }

  [[nodiscard]] LawKind kind() const override { return law_->kind(); }
  [[nodiscard]] int joint_count() const override { return law_->joint_count(); }
  // The filter passes its input through at once (H(inf) = 1), so the law's
  // Fs^ sign(dq) reaches the plant unchanged in the same instant.
  [[nodiscard]] JointVector dry_friction_feedback() const override { return law_->dry_friction_feedback(); }
  [[nodiscard]] int state_size() const override { return inner_ + 2 * n_; }
  void initial_state(std::span<double> state) const override {
    law_->initial_state(state.first(static_cast<size_t>(inner_)));
    for (size_t i = static_cast<size_t>(inner_); i < state.size(); ++i) state[i] = 0;  // at rest with no torque
  }
  /// Settled on the torque u that held the links before the start
  /// (gravity's), so the filter goes on passing it without a transient: x1 =
  /// u / w^2, x2 = 0 continuous; s1 = (1 - b0) u, s2 = (b2 - a2) u sampled
  /// (the biquad's DC gain is 1). All zero for vertical axes.
  void start_state(std::span<double> state, const JointVector& holding_torque) const override {
    initial_state(state);
    law_->start_state(state.first(static_cast<size_t>(inner_)), holding_torque);
    for (int j = 0; j < n_; ++j) {
      if (!active_[j]) continue;
      const double u = holding_torque(j);
      if (period_s_ > 0) {
        filter(state, j, 0) = (1 - biquad_[j].b0) * u;
        filter(state, j, 1) = (biquad_[j].b2 - biquad_[j].a2) * u;
      } else {
        filter(state, j, 0) = u / (w_[j] * w_[j]);
        filter(state, j, 1) = 0;
      }
    }
  }

  [[nodiscard]] ControlOutput compute(const Measurement& m, std::span<const double> state) const override {
    ControlOutput out = law_->compute(m, law_state(state));
    out.torque_N_m = filtered(out.torque_N_m, state);
    out.torque_speed_jacobian = feedthrough().asDiagonal() * out.torque_speed_jacobian;
    out.ok = out.ok && out.torque_N_m.allFinite();
    return out;
  }

  bool implicit_form(const Measurement& m, std::span<const double> state, const JointVector& w,
                     ImplicitLawEvaluation& out) const override {
    if (!law_->implicit_form(m, law_state(state), w, out)) return false;
    out.torque_N_m = filtered(out.torque_N_m, state);
    out.torque_speed_jacobian = feedthrough().asDiagonal() * out.torque_speed_jacobian;
    out.torque_unknown_jacobian = feedthrough().asDiagonal() * out.torque_unknown_jacobian;
    return true;
  }

  void state_derivative(const Measurement& m, std::span<const double> state, const JointVector& torque,
                        std::span<double> dstate) const override {
    // What the law computed: y = u + c x2 (state_derivative runs with continuous timing only).
    JointVector u = torque;
    for (int j = 0; j < n_; ++j) {
      if (active_[j]) u(j) -= output_gain_[j] * filter(state, j, 1);
    }
    law_->state_derivative(m, law_state(state), u, dstate.first(static_cast<size_t>(inner_)));
    for (int j = 0; j < n_; ++j) {
      const double x1 = filter(state, j, 0);
      const double x2 = filter(state, j, 1);
      filter(dstate, j, 0) = active_[j] ? x2 : 0;
      filter(dstate, j, 1) = active_[j] ? -w_[j] * w_[j] * x1 - 2 * zeta_p_[j] * w_[j] * x2 + u(j) : 0;
    }
  }

  void advance_state(const Measurement& m, std::span<double> state, const JointVector& torque,
                     double h_s) const override {
    JointVector u = torque;
    for (int j = 0; j < n_; ++j) {
      if (active_[j]) u(j) = (torque(j) - filter(state, j, 0)) / biquad_[j].b0;
    }
    law_->advance_state(m, state.first(static_cast<size_t>(inner_)), u, h_s);
    for (int j = 0; j < n_; ++j) {
      if (!active_[j]) continue;
      const BiquadCoefficients& c = biquad_[j];
      const double y = torque(j), s2 = filter(state, j, 1);
      filter(state, j, 0) = c.b1 * u(j) - c.a1 * y + s2;
      filter(state, j, 1) = c.b2 * u(j) - c.a2 * y;
    }
  }

 private:
  [[nodiscard]] std::span<const double> law_state(std::span<const double> state) const {
    return state.first(static_cast<size_t>(inner_));
  }
  /// Joint `joint`'s filter state k (x1, x2 continuous; s1, s2 sampled).
  [[nodiscard]] double filter(std::span<const double> state, int joint, int k) const {
    return state[static_cast<size_t>(inner_ + 2 * joint + k)];
  }
  double& filter(std::span<double> state, int joint, int k) const {
    return state[static_cast<size_t>(inner_ + 2 * joint + k)];
  }
  /// The filter's output y for the law's torque u (N m): continuous
  /// y = u + c x2, sampled y = b0 u + s1.
  [[nodiscard]] JointVector filtered(const JointVector& u, std::span<const double> state) const {
    JointVector y = u;
    for (int j = 0; j < n_; ++j) {
      if (!active_[j]) continue;
      y(j) = period_s_ > 0 ? biquad_[j].b0 * u(j) + filter(state, j, 0) : u(j) + output_gain_[j] * filter(state, j, 1);
    }
    return y;
  }
  /// dy / du: 1 for the continuous filter, b0 for the biquad.
  [[nodiscard]] JointVector feedthrough() const {
    JointVector d = JointVector::Ones(n_);
    for (int j = 0; j < n_; ++j) {
      if (active_[j] && period_s_ > 0) d(j) = biquad_[j].b0;
    }
    return d;
  }

  std::unique_ptr<Controller> law_;
  double period_s_;
  int inner_;
  int n_;  ///< joints
  std::array<bool, kMaxJoints> active_{};
  std::array<double, kMaxJoints> w_{}, zeta_p_{}, output_gain_{};
  std::array<BiquadCoefficients, kMaxJoints> biquad_{};
};

}  // namespace

BiquadCoefficients notch_biquad(double f_Hz, double depth_dB, double width, double h) {
  const double w = 2 * kPi * f_Hz;
  const double k = w / std::tan(w * h / 2);  // prewarped: the centre maps onto itself
  const double zz = zero_damping(depth_dB, width), zp = width;
  const double a0 = k * k + 2 * zp * w * k + w * w;
  BiquadCoefficients c;
  c.b0 = (k * k + 2 * zz * w * k + w * w) / a0;
  c.b1 = (2 * w * w - 2 * k * k) / a0;
  c.b2 = (k * k - 2 * zz * w * k + w * w) / a0;
  c.a1 = (2 * w * w - 2 * k * k) / a0;
  c.a2 = (k * k - 2 * zp * w * k + w * w) / a0;
  return c;
}

double notch_gain(double centre_Hz, double depth_dB, double width, double f_Hz) {
  const double w = 2 * kPi * centre_Hz;
  const std::complex<double> s(0, 2 * kPi * f_Hz);
  const std::complex<double> num = s * s + 2 * zero_damping(depth_dB, width) * w * s + w * w;
  const std::complex<double> den = s * s + 2 * width * w * s + w * w;
  return std::abs(num / den);
}

double biquad_gain(const BiquadCoefficients& c, double f_Hz, double h) {
  const std::complex<double> zi = std::polar(1.0, -2 * kPi * f_Hz * h);  // z^-1
  return std::abs((c.b0 + c.b1 * zi + c.b2 * zi * zi) / (1.0 + c.a1 * zi + c.a2 * zi * zi));
}

std::unique_ptr<Controller> with_notch(std::unique_ptr<Controller> law, const NotchSettings& notch,
                                       double sampled_period_s) {
  IssueCollector issues;
  issues.check_size("notch.frequency_Hz", notch.frequency_Hz.size(), law->joint_count());
  issues.throw_if_any();
  return std::make_unique<NotchedController>(std::move(law), notch, sampled_period_s);
}

}  // namespace flextune
