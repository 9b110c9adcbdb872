#include "flextune/mbc_controller.hpp"

#include <cmath>
#include <utility>

#include "flextune/joint_inverse.hpp"

namespace flextune {

MbcController::MbcController(ControllerModel model, AccelerationGains gains, PointToPointMove move, DeflectionRate rate)
    : model_(std::move(model)), gains_(std::move(gains)), move_(std::move(move)), rate_(rate) {
  check_law_inputs(model_, gains_.kp_per_s2, gains_.kd_per_s, move_);
}

void MbcController::initial_state(std::span<double> state) const {
  // At rest at the move's start the model's springs hold the model's
  // gravity: d^ = g^(q_start) / k^ (rad), and the torque last issued is
  // g^(q_start) (N m). Both zero for an arm whose axes are vertical.
  const int n = joint_count();
  const JointVector hold = model_.arm->gravity_torque(move_.start());
  for (int i = 0; i < n; ++i) {
    state[static_cast<size_t>(i)] = hold(i) / model_.stiffness(i);
    if (rate_ == DeflectionRate::previous_torque) state[static_cast<size_t>(n + i)] = hold(i);
  }
}

JointVector MbcController::elastic_torque_estimate(const Measurement& m, const JointVector& torque) const {
  return torque - friction_torque(model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s,
                                  model_.sign_velocity_scale);
}

JointVector MbcController::state_entries(std::span<const double> state, int first) const {
  return Eigen::Map<const Eigen::VectorXd>(state.data() + first, joint_count());
}

ControlOutput MbcController::compute(const Measurement& m, std::span<const double> state) const {
  const int n = joint_count();
  const ArmModel& arm = *model_.arm;
  const JointReference r = move_.at(m.t_s);
  const JointVector d_hat = state_entries(state, 0);  // deflection estimate d^ (rad)
  const JointVector qe_hat = m.q_rad - d_hat;         // link angle estimate (rad)
  const JointVector inv_xi = model_.damping.cwiseInverse();
  const JointMatrix a_hat = arm.mass_matrix(qe_hat);
  const JointMatrix friction_jacobian = friction_torque_velocity_jacobian(
      model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s, model_.sign_velocity_scale);
  const JointMatrix identity = JointMatrix::Identity(n, n);
  ControlOutput out(n);
  out.link_estimate_rad = qe_hat;

  if (rate_ == DeflectionRate::previous_torque) {
    const JointVector previous_torque = state_entries(state, n);
    const JointVector dd_hat =
        (elastic_torque_estimate(m, previous_torque) - model_.stiffness.cwiseProduct(d_hat)).cwiseProduct(inv_xi);
    const JointVector dqe_hat = m.dq_rad_per_s - dd_hat;
    const JointVector u = r.ddq_rad_per_s2 + gains_.kp_per_s2.cwiseProduct(r.q_rad - qe_hat) +
                          gains_.kd_per_s.cwiseProduct(r.dq_rad_per_s - dqe_hat);
    out.torque_N_m = a_hat * u + arm.bias_torque(qe_hat, dqe_hat) +
                     friction_torque(model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s,
                                     model_.sign_velocity_scale);
    // dqe^ depends on dq directly and through Fv^ dq in Ge^.
    const JointMatrix ddqe_ddq = identity + inv_xi.asDiagonal() * friction_jacobian;
    // lazyProduct: a coefficient-wise product, not the general matrix
    // product's run-time blocking, which costs more than the sum for 2 x 2.
    const JointMatrix speed_gain =
        -a_hat * gains_.kd_per_s.asDiagonal() + arm.newton_bias_torque_velocity_jacobian(qe_hat, dqe_hat);
    out.torque_speed_jacobian = speed_gain.lazyProduct(ddqe_ddq) + friction_jacobian;
    out.ok = out.torque_N_m.allFinite();
    return out;
  }

  // dqe^ = dq - (Ge^ - k^ d^) / xi^ = v0 - Ge^ / xi^.
  const JointVector v0 = m.dq_rad_per_s + model_.stiffness.cwiseProduct(d_hat).cwiseProduct(inv_xi);
  const JointVector u_static = r.ddq_rad_per_s2 + gains_.kp_per_s2.cwiseProduct(r.q_rad - qe_hat) +
                               gains_.kd_per_s.cwiseProduct(r.dq_rad_per_s - v0);
  const JointMatrix a_kd_xi = a_hat * gains_.kd_per_s.cwiseProduct(inv_xi).asDiagonal();

  // Newton on F(G) = G - A^ (u_static + kd G / xi^) - c^(qe^, v0 - G / xi^) = 0.
  // Affine but for the Coriolis term: two or three iterations reach round-off.
  JointVector ge = a_hat * u_static + arm.bias_torque(qe_hat, m.dq_rad_per_s);
  JointMatrix jac_inverse = identity;
  JointMatrix cv = JointMatrix::Zero(n, n);
  out.ok = false;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const JointVector dqe_hat = v0 - ge.cwiseProduct(inv_xi);
    cv = arm.newton_bias_torque_velocity_jacobian(qe_hat, dqe_hat);
    const JointVector residual = ge - a_hat * u_static - a_kd_xi * ge - arm.bias_torque(qe_hat, dqe_hat);
    const JointMatrix jac = identity - a_kd_xi + cv * inv_xi.asDiagonal();
    if (!invert_joint_matrix(jac, jac_inverse)) break;
    const JointVector step = jac_inverse * residual;
    ge -= step;
    if (!ge.allFinite()) break;
    if (step.norm() <= 1e-14 * (1 + ge.norm())) {
      out.ok = true;
      break;
    }
  }
  out.torque_N_m = ge + friction_torque(model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s,
                                        model_.sign_velocity_scale);
  // Implicit function theorem: dF/dG dG + dF/ddq ddq = 0 with
  // dF/ddq = A^ kd - dc^/ddqe (since du_static/ddq = -kd and dv0/ddq = I).
  if (out.ok) {
    out.torque_speed_jacobian =
        -jac_inverse * (JointMatrix(a_hat * gains_.kd_per_s.asDiagonal()) - cv) + friction_jacobian;
  }
  return out;
}

bool MbcController::implicit_form(const Measurement& m, std::span<const double> state, const JointVector& ge,
                                  ImplicitLawEvaluation& out) const {
  if (rate_ != DeflectionRate::implicit) return false;
  const int n = joint_count();
  const ArmModel& arm = *model_.arm;
  const JointReference r = move_.at(m.t_s);
  const JointVector d_hat = state_entries(state, 0);
  const JointVector qe_hat = m.q_rad - d_hat;
  const JointVector inv_xi = model_.damping.cwiseInverse();
  const JointMatrix a_hat = arm.mass_matrix(qe_hat);
  // dqe^ = dq - (Ge^ - k^ d^) / xi^.
  const JointVector dqe_hat = m.dq_rad_per_s - (ge - model_.stiffness.cwiseProduct(d_hat)).cwiseProduct(inv_xi);
  const JointVector u = r.ddq_rad_per_s2 + gains_.kp_per_s2.cwiseProduct(r.q_rad - qe_hat) +
                        gains_.kd_per_s.cwiseProduct(r.dq_rad_per_s - dqe_hat);
  const JointMatrix cv = arm.newton_bias_torque_velocity_jacobian(qe_hat, dqe_hat);
  // residual = Ge^ - A^ u - c^(qe^, dqe^); d dqe^/d dq = I, d dqe^/d Ge^ = -1/xi^.
  const JointMatrix du_ddqe = -JointMatrix(gains_.kd_per_s.asDiagonal());
  out.residual = ge - a_hat * u - arm.bias_torque(qe_hat, dqe_hat);
  out.residual_speed_jacobian = -(a_hat * du_ddqe + cv);
  out.residual_unknown_jacobian = JointMatrix::Identity(n, n) + (a_hat * du_ddqe + cv) * inv_xi.asDiagonal();
  // torque = Ge^ + Fs^ sign(dq) + Fv^ dq.
  out.torque_N_m = ge + friction_torque(model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s,
                                        model_.sign_velocity_scale);
  out.torque_speed_jacobian = friction_torque_velocity_jacobian(model_.dry_friction, model_.viscous_friction,
                                                                m.dq_rad_per_s, model_.sign_velocity_scale);
  out.torque_unknown_jacobian = JointMatrix::Identity(n, n);
  out.link_estimate_rad = qe_hat;
  return true;
}

void MbcController::state_derivative(const Measurement& m, std::span<const double> state, const JointVector& torque,
                                     std::span<double> dstate) const {
  const JointVector ge = elastic_torque_estimate(m, torque);
  for (int i = 0; i < joint_count(); ++i) {
    const auto at = static_cast<std::size_t>(i);
    dstate[at] = (ge(i) - model_.stiffness(i) * state[at]) / model_.damping(i);
  }
}

void MbcController::advance_state(const Measurement& m, std::span<double> state, const JointVector& torque,
                                  double h) const {
  const int n = joint_count();
  // Exact solution of xi^ dd^/dt + k^ d^ = Ge^ with Ge^ held over the sample:
  // the time constant xi^/k^ (0.46 ms on joint 1) is shorter than most
  // control periods, so a forward-Euler update would be unstable.
  Measurement after = m;
  if (rate_ == DeflectionRate::previous_torque) {
    // With Jm = 0 the motor speed jumps with the torque: the model's speed
    // just after the tick is dq + (G - G_prev) / (xi^ + Fv^).
    const JointVector previous_torque = state_entries(state, n);
    after.dq_rad_per_s += (torque - previous_torque).cwiseQuotient(model_.damping + model_.viscous_friction);
  }
  const JointVector ge = elastic_torque_estimate(after, torque);
  for (int i = 0; i < n; ++i) {
    const double d_inf = ge(i) / model_.stiffness(i);
    const double decay = std::exp(-model_.stiffness(i) * h / model_.damping(i));
    auto& d = state[static_cast<std::size_t>(i)];
    d = d_inf + (d - d_inf) * decay;
  }
  if (rate_ == DeflectionRate::previous_torque) {
    for (int i = 0; i < n; ++i) state[static_cast<std::size_t>(n + i)] = torque(i);
  }
}

std::unique_ptr<Controller> make_mbc_law(const LawInputs& in) {
  return std::make_unique<MbcController>(
      in.model, acceleration_gains(in.gains), in.move, in.deflection_rate);
}

}  // namespace flextune
