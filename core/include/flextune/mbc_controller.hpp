// Model-based control (MBC) of the paper, eqs. 7, 8, 11, 12 and Fig. 10:
//
//   Gm  = A^(qe^) U + c^(qe^, dqe^) + Fs^ sign(dq) + Fv^ dq
//   U   = ddqd + kp (qd - qe^) + kd (dqd - dqe^)
//   qe^ = q - d^,   dqe^ = dq - dd^/dt
//   xi^ dd^/dt + k^ d^ = Ge^ = Gm - Fs^ sign(dq) - Fv^ dq   (spring model)
//
// Two ways to obtain dd^/dt (a scenario setting, see docs/model.md):
//  - implicit: from the torque being computed. The law then contains an
//    algebraic loop, solved by Newton's method on Ge^ (2 unknowns). This is
//    the exact continuous-time law.
//  - previous_torque: from the torque the law issued at the previous tick,
//    i.e. the left limit at the sampling instant, consistent with the
//    measured speed (taken before the new torque acts). No loop; sampled only.
#pragma once

#include "flextune/controller.hpp"

namespace flextune {

class MbcController final : public Controller {
 public:
  MbcController(ControllerModel model, AccelerationGains gains, PointToPointMove move, DeflectionRate rate);
  [[nodiscard]] LawKind kind() const override { return LawKind::mbc; }
  /// [d^1, d^2] (rad), plus the last issued torque [G1, G2] (N m) for previous_torque.
  [[nodiscard]] int state_size() const override { return rate_ == DeflectionRate::implicit ? 2 : 4; }
  void initial_state(std::span<double> state) const override;
  [[nodiscard]] Vec2 dry_friction_feedback() const override {
    return model_.sign_velocity_scale > 0 ? Vec2::Zero() : model_.dry_friction;
  }
  [[nodiscard]] ControlOutput compute(const Measurement& m, std::span<const double> state) const override;
  bool implicit_form(const Measurement& m, std::span<const double> state, const Vec2& w,
                     ImplicitLawEvaluation& out) const override;
  void state_derivative(const Measurement& m, std::span<const double> state, const Vec2& torque,
                        std::span<double> dstate) const override;
  void advance_state(const Measurement& m, std::span<double> state, const Vec2& torque,
                     double h_s) const override;

 private:
  [[nodiscard]] Vec2 elastic_torque_estimate(const Measurement& m, const Vec2& torque) const;
  ControllerModel model_;
  AccelerationGains gains_;
  PointToPointMove move_;
  DeflectionRate rate_;
};

std::unique_ptr<Controller> make_mbc_law(const LawInputs& in);

}  // namespace flextune
