#include "flextune/feedforward_pd_controller.hpp"

#include <utility>

namespace flextune {

FeedforwardPdController::FeedforwardPdController(ControllerModel model, TorqueGains gains, PointToPointMove move)
    : model_(std::move(model)), gains_(std::move(gains)), move_(std::move(move)) {
  check_law_inputs(model_, gains_.kp_N_m_per_rad, gains_.kd_N_m_s_per_rad, move_);
}

ControlOutput FeedforwardPdController::compute(const Measurement& m, std::span<const double> /*state*/) const {
  const JointReference r = move_.at(m.t_s);
  const ArmModel& arm = *model_.arm;
  ControlOutput out(joint_count());
  out.torque_N_m = arm.mass_matrix(r.q_rad) * r.ddq_rad_per_s2 + arm.bias_torque(r.q_rad, r.dq_rad_per_s) +
                   friction_torque(model_.dry_friction, model_.viscous_friction, r.dq_rad_per_s,
                                   model_.sign_velocity_scale) +
                   gains_.kp_N_m_per_rad.cwiseProduct(r.q_rad - m.q_rad) + gains_.kd_N_m_s_per_rad.cwiseProduct(r.dq_rad_per_s - m.dq_rad_per_s);
  out.torque_speed_jacobian = -JointMatrix(gains_.kd_N_m_s_per_rad.asDiagonal());
  out.link_estimate_rad = m.q_rad;
  return out;
}

std::unique_ptr<Controller> make_feedforward_pd_law(const LawInputs& in) {
  return std::make_unique<FeedforwardPdController>(in.model, torque_gains(in.gains), in.move);
}

}  // namespace flextune
