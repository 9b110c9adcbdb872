// Model-based control (MBC) of the paper, eqs. 7, 8, 11, 12 and Fig. 10:
//
//   Gm  = A^(qe^) U + c^(qe^, dqe^) + Fs^ sign(dq) + Fv^ dq   (c^ holds gravity g^(qe^))
//   U   = ddqd + kp (qd - qe^) + kd (dqd - dqe^)
//   qe^ = q - d^,   dqe^ = dq - dd^/dt
//   xi^ dd^/dt + k^ d^ = Ge^ = Gm - Fs^ sign(dq) - Fv^ dq   (spring model)
//
// Two ways to obtain dd^/dt (a scenario setting, see docs/model.md):
//  - implicit: from the torque being computed. The law then contains an
//    algebraic loop, solved by Newton's method on Ge^ (one unknown per joint). This is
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
  [[nodiscard]] int joint_count() const override { return model_.joint_count(); }
  /// d^ per joint (rad), then for previous_torque the last issued torque per joint (N m).
  [[nodiscard]] int state_size() const override {
    return rate_ == DeflectionRate::implicit ? joint_count() : 2 * joint_count();
  }
  void initial_state(std::span<double> state) const override;
  [[nodiscard]] JointVector dry_friction_feedback() const override {
    return model_.sign_velocity_scale > 0 ? JointVector(JointVector::Zero(joint_count())) : model_.dry_friction;
  }
  [[nodiscard]] ControlOutput compute(const Measurement& m, std::span<const double> state) const override;
  bool implicit_form(const Measurement& m, std::span<const double> state, const JointVector& w,
                     ImplicitLawEvaluation& out) const override;
  void state_derivative(const Measurement& m, std::span<const double> state, const JointVector& torque,
                        std::span<double> dstate) const override;
  void advance_state(const Measurement& m, std::span<double> state, const JointVector& torque,
                     double h_s) const override;

 private:
  [[nodiscard]] JointVector elastic_torque_estimate(const Measurement& m, const JointVector& torque) const;
  /// The joint-count entries of the internal state from `first` on.
  [[nodiscard]] JointVector state_entries(std::span<const double> state, int first) const;
  ControllerModel model_;
  AccelerationGains gains_;
  PointToPointMove move_;
  DeflectionRate rate_;
};

std::unique_ptr<Controller> make_mbc_law(const LawInputs& in);

}  // namespace flextune
