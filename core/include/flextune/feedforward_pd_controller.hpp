// Feedforward + PD (paper Fig. 14): the rigid inverse model on the desired
// motion plus a joint PD on the motor angles,
//   Gm = A^(qd) ddqd + c^(qd, dqd) + Fs^ sign(dqd) + Fv^ dqd + Kp (qd - q) + Kd (dqd - dq).
#pragma once

#include "flextune/controller.hpp"

namespace flextune {

class FeedforwardPdController final : public Controller {
 public:
  FeedforwardPdController(ControllerModel model, TorqueGains gains, PointToPointMove move);
  [[nodiscard]] LawKind kind() const override { return LawKind::feedforward_pd; }
  [[nodiscard]] int joint_count() const override { return model_.joint_count(); }
  [[nodiscard]] ControlOutput compute(const Measurement& m, std::span<const double> state) const override;

 private:
  ControllerModel model_;
  TorqueGains gains_;
  PointToPointMove move_;
};

std::unique_ptr<Controller> make_feedforward_pd_law(const LawInputs& in);

}  // namespace flextune
