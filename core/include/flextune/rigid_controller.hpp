// Rigid computed torque (paper Fig. 13): the MBC law applied to the motor
// angles as if the joints were rigid,
//   Gm = A^(q) (ddqd + kp (qd - q) + kd (dqd - dq)) + c^(q, dq) + Fs^ sign(dq) + Fv^ dq.
#pragma once

#include "flextune/controller.hpp"

namespace flextune {

class RigidController final : public Controller {
 public:
  RigidController(ControllerModel model, AccelerationGains gains, PointToPointMove move);
  [[nodiscard]] LawKind kind() const override { return LawKind::rigid; }
  [[nodiscard]] int joint_count() const override { return model_.joint_count(); }
  [[nodiscard]] JointVector dry_friction_feedback() const override {
    return model_.sign_velocity_scale > 0 ? JointVector(JointVector::Zero(joint_count())) : model_.dry_friction;
  }
  [[nodiscard]] ControlOutput compute(const Measurement& m, std::span<const double> state) const override;

 private:
  ControllerModel model_;
  AccelerationGains gains_;
  PointToPointMove move_;
};

std::unique_ptr<Controller> make_rigid_law(const LawInputs& in);

}  // namespace flextune
