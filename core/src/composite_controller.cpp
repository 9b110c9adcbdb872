#include "flextune/composite_controller.hpp"

#include <cmath>
#include <utility>

namespace flextune {

CompositeController::CompositeController(ControllerModel model, AccelerationGains gains, PointToPointMove move,
                                         double deflection_damping_ratio)
    : model_(std::move(model)),
      gains_(std::move(gains)),
      move_(std::move(move)),
      deflection_damping_(deflection_damping_ratio * model_.damping) {
  check_law_inputs(model_, gains_.kp_per_s2, gains_.kd_per_s, move_);
}

ControlOutput CompositeController::compute(const Measurement& m, std::span<const double> /*state*/) const {
  const JointReference r = move_.at(m.t_s);
  const ArmModel& arm = *model_.arm;
  const JointVector& qe = m.link_q_rad;
  const JointVector& dqe = m.link_dq_rad_per_s;
  const JointVector v = r.ddq_rad_per_s2 + gains_.kp_per_s2.cwiseProduct(r.q_rad - qe) + gains_.kd_per_s.cwiseProduct(r.dq_rad_per_s - dqe);
  ControlOutput out(joint_count());
  out.torque_N_m = arm.mass_matrix(qe) * v + arm.bias_torque(qe, dqe) +
                   friction_torque(model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s,
                                   model_.sign_velocity_scale) -
                   deflection_damping_.cwiseProduct(m.dq_rad_per_s - dqe);
  // The slow part reads the link only; the motor speed enters through the
  // friction compensation and the fast term.
  out.torque_speed_jacobian = friction_torque_velocity_jacobian(model_.dry_friction, model_.viscous_friction,
                                                                m.dq_rad_per_s, model_.sign_velocity_scale) -
                              JointMatrix(deflection_damping_.asDiagonal());
  out.link_estimate_rad = qe;
  out.ok = out.torque_N_m.allFinite();
  return out;
}

std::unique_ptr<Controller> make_composite_law(const LawInputs& in) {
  return std::make_unique<CompositeController>(in.model, acceleration_gains(in.gains), in.move, in.parameters[0]);
}

}  // namespace flextune
