#include "flextune/mbc_controller.hpp"

#include <cmath>
#include <utility>

namespace flextune {

MbcController::MbcController(ControllerModel model, AccelerationGains gains, PointToPointMove move, DeflectionRate rate)
    : model_(std::move(model)), gains_(std::move(gains)), move_(std::move(move)), rate_(rate) {}

void MbcController::initial_state(std::span<double> state) const {
  // No deflection and no torque at rest (rad, N m).
  for (auto& v : state) v = 0;
}

Vec2 MbcController::elastic_torque_estimate(const Measurement& m, const Vec2& torque) const {
  return torque - friction_torque(model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s,
                                  model_.sign_velocity_scale);
}

ControlOutput MbcController::compute(const Measurement& m, std::span<const double> state) const {
  const JointReference r = move_.at(m.t_s);
  const Vec2 d_hat{state[0], state[1]};          // deflection estimate d^ (rad)
  const Vec2 qe_hat = m.q_rad - d_hat;           // link angle estimate (rad)
  const Vec2 inv_xi = model_.damping.cwiseInverse();
  const Mat2 a_hat = mass_matrix(model_.inertia, qe_hat(1));
  const double h = model_.inertia.beta_kg_m2 * std::sin(qe_hat(1));  // Coriolis coefficient (kg m^2)
  const Mat2 friction_jacobian = friction_torque_velocity_jacobian(
      model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s, model_.sign_velocity_scale);
  ControlOutput out;
  out.link_estimate_rad = qe_hat;

  if (rate_ == DeflectionRate::previous_torque) {
    const Vec2 previous_torque{state[2], state[3]};
    const Vec2 dd_hat = (elastic_torque_estimate(m, previous_torque) - model_.stiffness.cwiseProduct(d_hat))
                            .cwiseProduct(inv_xi);
    const Vec2 dqe_hat = m.dq_rad_per_s - dd_hat;
    const Vec2 u = r.ddq_rad_per_s2 + gains_.kp_per_s2.cwiseProduct(r.q_rad - qe_hat) +
                   gains_.kd_per_s.cwiseProduct(r.dq_rad_per_s - dqe_hat);
    out.torque_N_m = a_hat * u + coriolis_torque_from_h(h, dqe_hat) +
                     friction_torque(model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s,
                                     model_.sign_velocity_scale);
    // dqe^ depends on dq directly and through Fv^ dq in Ge^.
    const Mat2 ddqe_ddq = Mat2::Identity() + Mat2(inv_xi.asDiagonal()) * friction_jacobian;
    out.torque_speed_jacobian =
        (-a_hat * gains_.kd_per_s.asDiagonal() + coriolis_torque_velocity_jacobian_from_h(h, dqe_hat)) * ddqe_ddq +
        friction_jacobian;
    out.ok = out.torque_N_m.allFinite();
    return out;
  }

  // dqe^ = dq - (Ge^ - k^ d^) / xi^ = v0 - Ge^ / xi^.
  const Vec2 v0 = m.dq_rad_per_s + model_.stiffness.cwiseProduct(d_hat).cwiseProduct(inv_xi);
  const Vec2 u_static = r.ddq_rad_per_s2 + gains_.kp_per_s2.cwiseProduct(r.q_rad - qe_hat) +
                        gains_.kd_per_s.cwiseProduct(r.dq_rad_per_s - v0);
  const Mat2 a_kd_xi = a_hat * gains_.kd_per_s.cwiseProduct(inv_xi).asDiagonal();

  // Newton on F(G) = G - A^ (u_static + kd G / xi^) - c^(qe^, v0 - G / xi^) = 0.
  // Affine but for the Coriolis term: two or three iterations reach round-off.
  Vec2 ge = a_hat * u_static + coriolis_torque_from_h(h, m.dq_rad_per_s);
  Mat2 jac = Mat2::Identity();
  Mat2 cv = Mat2::Zero();
  out.ok = false;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Vec2 dqe_hat = v0 - ge.cwiseProduct(inv_xi);
    cv = coriolis_torque_velocity_jacobian_from_h(h, dqe_hat);
    const Vec2 residual = ge - a_hat * u_static - a_kd_xi * ge - coriolis_torque_from_h(h, dqe_hat);
    jac = Mat2::Identity() - a_kd_xi + cv * inv_xi.asDiagonal();
    const double det = jac.determinant();
    if (!std::isfinite(det) || det == 0) break;
    const Vec2 step = jac.inverse() * residual;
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
    out.torque_speed_jacobian = -jac.inverse() * (Mat2(a_hat * gains_.kd_per_s.asDiagonal()) - cv) + friction_jacobian;
  }
  return out;
}

bool MbcController::implicit_form(const Measurement& m, std::span<const double> state, const Vec2& ge,
                                  ImplicitLawEvaluation& out) const {
  if (rate_ != DeflectionRate::implicit) return false;
  const JointReference r = move_.at(m.t_s);
  const Vec2 d_hat{state[0], state[1]};
  const Vec2 qe_hat = m.q_rad - d_hat;
  const Vec2 inv_xi = model_.damping.cwiseInverse();
  const Mat2 a_hat = mass_matrix(model_.inertia, qe_hat(1));
  const double h = model_.inertia.beta_kg_m2 * std::sin(qe_hat(1));
  // dqe^ = dq - (Ge^ - k^ d^) / xi^.
  const Vec2 dqe_hat = m.dq_rad_per_s - (ge - model_.stiffness.cwiseProduct(d_hat)).cwiseProduct(inv_xi);
  const Vec2 u = r.ddq_rad_per_s2 + gains_.kp_per_s2.cwiseProduct(r.q_rad - qe_hat) +
                 gains_.kd_per_s.cwiseProduct(r.dq_rad_per_s - dqe_hat);
  const Mat2 cv = coriolis_torque_velocity_jacobian_from_h(h, dqe_hat);
  // residual = Ge^ - A^ u - c^(qe^, dqe^); d dqe^/d dq = I, d dqe^/d Ge^ = -1/xi^.
  const Mat2 du_ddqe = -Mat2(gains_.kd_per_s.asDiagonal());
  out.residual = ge - a_hat * u - coriolis_torque_from_h(h, dqe_hat);
  out.residual_speed_jacobian = -(a_hat * du_ddqe + cv);
  out.residual_unknown_jacobian = Mat2::Identity() + (a_hat * du_ddqe + cv) * inv_xi.asDiagonal();
  // torque = Ge^ + Fs^ sign(dq) + Fv^ dq.
  out.torque_N_m = ge + friction_torque(model_.dry_friction, model_.viscous_friction, m.dq_rad_per_s,
                                        model_.sign_velocity_scale);
  out.torque_speed_jacobian = friction_torque_velocity_jacobian(model_.dry_friction, model_.viscous_friction,
                                                                m.dq_rad_per_s, model_.sign_velocity_scale);
  out.torque_unknown_jacobian = Mat2::Identity();
  out.link_estimate_rad = qe_hat;
  return true;
}

void MbcController::state_derivative(const Measurement& m, std::span<const double> state, const Vec2& torque,
                                     std::span<double> dstate) const {
  const Vec2 ge = elastic_torque_estimate(m, torque);
  for (size_t i = 0; i < 2; ++i) dstate[i] = (ge(static_cast<int>(i)) - model_.stiffness(static_cast<int>(i)) * state[i]) / model_.damping(static_cast<int>(i));
}

void MbcController::advance_state(const Measurement& m, std::span<double> state, const Vec2& torque,
                                  double h) const {
  // Exact solution of xi^ dd^/dt + k^ d^ = Ge^ with Ge^ held over the sample:
  // the time constant xi^/k^ (0.46 ms on joint 1) is shorter than most
  // control periods, so a forward-Euler update would be unstable.
  Measurement after = m;
  if (rate_ == DeflectionRate::previous_torque) {
    // With Jm = 0 the motor speed jumps with the torque: the model's speed
    // just after the tick is dq + (G - G_prev) / (xi^ + Fv^).
    const Vec2 previous_torque{state[2], state[3]};
    after.dq_rad_per_s += (torque - previous_torque).cwiseQuotient(model_.damping + model_.viscous_friction);
  }
  const Vec2 ge = elastic_torque_estimate(after, torque);
  for (int i = 0; i < 2; ++i) {
    const double d_inf = ge(i) / model_.stiffness(i);
    const double decay = std::exp(-model_.stiffness(i) * h / model_.damping(i));
    auto& d = state[static_cast<size_t>(i)];
    d = d_inf + (d - d_inf) * decay;
  }
  if (rate_ == DeflectionRate::previous_torque) {
    state[2] = torque(0);
    state[3] = torque(1);
  }
}

std::unique_ptr<Controller> make_mbc_law(const LawInputs& in) {
  return std::make_unique<MbcController>(
      in.model, acceleration_gains(in.gains), in.move, in.deflection_rate);
}

}  // namespace flextune
