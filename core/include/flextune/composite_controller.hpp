// Singular-perturbation composite control (Spong, "Modeling and control of
// elastic joint robots", ASME J. Dyn. Syst. Meas. Control 109, 1987): the
// slow part is rigid computed torque on the link angles, the fast part damps
// the deflection rate,
//   Gm = A^(qe) v + c^(qe, dqe) + Fs^ sign(dq) + Fv^ dq - Kv (dq - dqe),
//   v  = ddqd + kp (qd - qe) + kd (dqd - dqe),   Kv = lambda xi^,
// with qe, dqe measured on the link side. With Jm = 0 the fast term adds Kv
// to the transmission's damping: (xi + Kv) dd/dt + k d = A^ v + c^.
#pragma once

#include <array>

#include "flextune/controller.hpp"

namespace flextune {

inline constexpr std::array<LawParameterSpec, 1> kCompositeParameters{{
    {"deflection_damping_ratio", "", 1.0, 0.0, 1000.0,
     "lambda: the fast term's damping Kv on the deflection rate dq - dqe, as a multiple of the model's joint damping "
     "xi^ (Kv = lambda xi^, N m s/rad); 0 leaves rigid computed torque on the link angles"},
}};

class CompositeController final : public Controller {
 public:
  CompositeController(ControllerModel model, AccelerationGains gains, PointToPointMove move, double deflection_damping_ratio);
  [[nodiscard]] LawKind kind() const override { return LawKind::composite; }
  [[nodiscard]] int joint_count() const override { return model_.joint_count(); }
  [[nodiscard]] JointVector dry_friction_feedback() const override {
    return model_.sign_velocity_scale > 0 ? JointVector(JointVector::Zero(joint_count())) : model_.dry_friction;
  }
  [[nodiscard]] ControlOutput compute(const Measurement& m, std::span<const double> state) const override;
  /// Kv (N m s/rad).
  [[nodiscard]] const JointVector& deflection_damping() const { return deflection_damping_; }

 private:
  ControllerModel model_;
  AccelerationGains gains_;
  PointToPointMove move_;
  JointVector deflection_damping_;
};

std::unique_ptr<Controller> make_composite_law(const LawInputs& in);

}  // namespace flextune
