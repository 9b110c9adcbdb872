#include "flextune/rigid_controller.hpp"

#include <cmath>
#include <utility>

namespace flextune {

RigidController::RigidController(ControllerModel model, AccelerationGains gains, PointToPointMove move)
    : model_(std::move(model)), gains_(std::move(gains)), move_(std::move(move)) {
  check_law_inputs(model_, gains_.kp_per_s2, gains_.kd_per_s, move_);
}

ControlOutput RigidController::compute(const Measurement& m, std::span<const double> /*state*/) const {
  const JointReference r = move_.at(m.t_s);
  const ArmModel& arm = *model_.arm;
  const JointVector u = r.ddq_rad_per_s2 + gains_.kp_per_s2.cwiseProduct(r.q_rad - m.q_rad) +
                        gains_.kd_per_s.cwiseProduct(r.dq_rad_per_s - m.dq_rad_per_s);
  const JointMatrix a_hat = arm.mass_matrix(m.q_rad);
  ControlOutput out(joint_count());
  out.torque_N_m = a_hat * u + arm.bias_torque(m.q_rad, m.dq_rad_per_s) +
                   friction_torque(model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s,
                                   model_.sign_velocity_scale);
  out.torque_speed_jacobian =
      -a_hat * gains_.kd_per_s.asDiagonal() + arm.newton_bias_torque_velocity_jacobian(m.q_rad, m.dq_rad_per_s) +
      friction_torque_velocity_jacobian(model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s,
                                        model_.sign_velocity_scale);
  out.link_estimate_rad = m.q_rad;
  return out;
}

std::unique_ptr<Controller> make_rigid_law(const LawInputs& in) {
  return std::make_unique<RigidController>(in.model, acceleration_gains(in.gains), in.move);
}

}  // namespace flextune
