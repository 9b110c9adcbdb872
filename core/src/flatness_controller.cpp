#include "flextune/flatness_controller.hpp"

#include <utility>


namespace flextune {

FlatnessController::FlatnessController(ControllerModel model, TorqueGains gains, PointToPointMove move,
                                       double motor_inertia_kg_m2)
    : model_(std::move(model)),
      gains_(std::move(gains)),
      move_(std::move(move)),
      motor_inertia_kg_m2_(motor_inertia_kg_m2) {
  check_law_inputs(model_, gains_.kp_N_m_per_rad, gains_.kd_N_m_s_per_rad, move_);
}

FlatnessReference FlatnessController::reference_at(double t_s) const {
  const JointReference r = move_.at(t_s);
  const RigidTorqueDerivatives g = model_.arm->inverse_dynamics_rates(r);
  const JointVector inv_k = model_.stiffness.cwiseInverse();
  const JointVector tau = model_.damping.cwiseProduct(inv_k);  // the spring-damper's time constant (s)
  const JointVector& g1 = g.rate_N_m_per_s;
  const JointVector& g2 = g.second_rate_N_m_per_s2;
  const JointVector deflection =
      (g.torque_N_m - tau.cwiseProduct(g1) + tau.cwiseProduct(tau).cwiseProduct(g2)).cwiseProduct(inv_k);
  const JointVector deflection_rate = (g1 - tau.cwiseProduct(g2)).cwiseProduct(inv_k);
  FlatnessReference out;
  out.deflection_rad = deflection;
  out.motor_rad = r.q_rad + deflection;
  out.motor_rad_per_s = r.dq_rad_per_s + deflection_rate;
  out.motor_rad_per_s2 = r.ddq_rad_per_s2 + g2.cwiseProduct(inv_k);
  out.torque_N_m = g.torque_N_m + motor_inertia_kg_m2_ * out.motor_rad_per_s2 +
                   friction_torque(model_.dry_friction, model_.viscous_friction, out.motor_rad_per_s,
                                   model_.sign_velocity_scale);
  return out;
}

ControlOutput FlatnessController::compute(const Measurement& m, std::span<const double> /*state*/) const {
  const FlatnessReference ref = reference_at(m.t_s);
  ControlOutput out(joint_count());
  out.torque_N_m = ref.torque_N_m + gains_.kp_N_m_per_rad.cwiseProduct(ref.motor_rad - m.q_rad) +
                   gains_.kd_N_m_s_per_rad.cwiseProduct(ref.motor_rad_per_s - m.dq_rad_per_s);
  out.torque_speed_jacobian = -JointMatrix(gains_.kd_N_m_s_per_rad.asDiagonal());
  // The link angle as the law believes it: the motor angle less the planned deflection.
  out.link_estimate_rad = m.q_rad - ref.deflection_rad;
  out.ok = out.torque_N_m.allFinite();
  return out;
}

std::unique_ptr<Controller> make_flatness_law(const LawInputs& in) {
  return std::make_unique<FlatnessController>(in.model, torque_gains(in.gains), in.move, in.parameters[0]);
}

}  // namespace flextune
