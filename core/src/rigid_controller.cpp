#include "flextune/rigid_controller.hpp"

#include <cmath>
#include <utility>

namespace flextune {

RigidController::RigidController(ControllerModel model, AccelerationGains gains, PointToPointMove move)
    : model_(std::move(model)), gains_(std::move(gains)), move_(std::move(move)) {}

ControlOutput RigidController::compute(const Measurement& m, std::span<const double> /*state*/) const {
  const JointReference r = move_.at(m.t_s);
  const Vec2 u = r.ddq_rad_per_s2 + gains_.kp_per_s2.cwiseProduct(r.q_rad - m.q_rad) +
                 gains_.kd_per_s.cwiseProduct(r.dq_rad_per_s - m.dq_rad_per_s);
  const Mat2 a_hat = mass_matrix(model_.inertia, m.q_rad(1));
  const double h = model_.inertia.beta_kg_m2 * std::sin(m.q_rad(1));
  ControlOutput out;
  out.torque_N_m = a_hat * u + coriolis_torque_from_h(h, m.dq_rad_per_s) +
                   friction_torque(model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s,
                                   model_.sign_velocity_scale);
  out.torque_speed_jacobian =
      -a_hat * gains_.kd_per_s.asDiagonal() + coriolis_torque_velocity_jacobian_from_h(h, m.dq_rad_per_s) +
      friction_torque_velocity_jacobian(model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s,
                                        model_.sign_velocity_scale);
  out.link_estimate_rad = m.q_rad;
  return out;
}

std::unique_ptr<Controller> make_rigid_law(const LawInputs& in) {
  return std::make_unique<RigidController>(in.model, acceleration_gains(in.gains), in.move);
}

}  // namespace flextune
