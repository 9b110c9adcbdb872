#include "flextune/torque_feedback_controller.hpp"

#include <bit>
#include <cmath>
#include <utility>

namespace flextune {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Uniform in (0, 1): the top 53 bits, offset by half a step so 0 never occurs.
double unit_interval(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

}  // namespace

double sensor_noise(std::uint64_t seed, double t_s, int joint) {
  const std::uint64_t key = splitmix64(seed ^ splitmix64(std::bit_cast<std::uint64_t>(t_s) + std::uint64_t(joint)));
  // Box-Muller on two independent uniforms.
  const double u1 = unit_interval(splitmix64(key));
  const double u2 = unit_interval(splitmix64(key + 1));
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
}

TorqueFeedbackController::TorqueFeedbackController(ControllerModel model, TorqueGains gains, PointToPointMove move,
                                                   double torque_gain, double noise_N_m, std::uint64_t seed)
    : model_(std::move(model)),
      gains_(std::move(gains)),
      move_(std::move(move)),
      torque_gain_(torque_gain),
      noise_N_m_(noise_N_m),
      seed_(seed) {
  check_law_inputs(model_, gains_.kp_N_m_per_rad, gains_.kd_N_m_s_per_rad, move_);
}

JointVector TorqueFeedbackController::measured_joint_torque(const Measurement& m) const {
  JointVector tau = m.joint_torque_N_m;
  if (noise_N_m_ > 0) {
    for (int j = 0; j < joint_count(); ++j) tau(j) += noise_N_m_ * sensor_noise(seed_, m.t_s, j);
  }
  return tau;
}

ControlOutput TorqueFeedbackController::compute(const Measurement& m, std::span<const double> /*state*/) const {
  const JointReference r = move_.at(m.t_s);
  const ArmModel& arm = *model_.arm;
  const JointVector tau_ff = arm.mass_matrix(r.q_rad) * r.ddq_rad_per_s2 + arm.bias_torque(r.q_rad, r.dq_rad_per_s);
  const JointVector theta_d = r.q_rad + tau_ff.cwiseQuotient(model_.stiffness);
  const JointVector u = tau_ff + gains_.kp_N_m_per_rad.cwiseProduct(theta_d - m.q_rad) + gains_.kd_N_m_s_per_rad.cwiseProduct(r.dq_rad_per_s - m.dq_rad_per_s);
  ControlOutput out(joint_count());
  out.torque_N_m = (1 + torque_gain_) * u - torque_gain_ * measured_joint_torque(m) +
                   friction_torque(model_.dry_friction, model_.viscous_friction, r.dq_rad_per_s,
                                   model_.sign_velocity_scale);
  out.torque_speed_jacobian = -(1 + torque_gain_) * JointMatrix(gains_.kd_N_m_s_per_rad.asDiagonal());
  out.link_estimate_rad = m.q_rad - measured_joint_torque(m).cwiseQuotient(model_.stiffness);
  out.ok = out.torque_N_m.allFinite();
  return out;
}

std::unique_ptr<Controller> make_torque_feedback_law(const LawInputs& in) {
  return std::make_unique<TorqueFeedbackController>(in.model, torque_gains(in.gains), in.move, in.parameters[0],
                                                    in.parameters[1], static_cast<std::uint64_t>(in.parameters[2]));
}

}  // namespace flextune
