#include "flextune/plant.hpp"

#include <cmath>
#include <utility>

#include "flextune/errors.hpp"

namespace flextune {
namespace {

// State layout: [qe1 qe2 dqe1 dqe2 q1 q2 (dq1 dq2)].
constexpr int kQe = 0, kDqe = 2, kQ = 4, kDq = 6;

/// Dead zone dz(r, F) = 0 if |r| <= F, else r - F sign(r); its slope in r.
std::pair<double, double> dead_zone(double r, double f) {
  if (r > f) return {r - f, 1.0};
  if (r < -f) return {r + f, 1.0};
  return {0.0, 0.0};
}

/// The link acceleration A(q2)^-1 (tau_e - c(qe, dqe)), the hot path of
/// every right-hand side: one sine and cosine of q2 (fused into sincos) and
/// the Cholesky solve of the 2 x 2 written out. mass_matrix, coriolis_torque
/// and Eigen's LLT took two trigonometric calls and an out-of-line
/// factorisation, half the time of a fixed-step sampled run. The operations
/// are Eigen's LLT's, in its order, so the results are the same to the bit
/// (checked on 2e6 random SPD matrices when this was written): no run moves.
Vec2 link_acceleration(const InertialConstants& c, double q2, const Vec2& dqe, const Vec2& tau_e) {
  const double b = c.beta_kg_m2 * std::cos(q2);
  const Vec2 w = tau_e - coriolis_torque_from_h(c.beta_kg_m2 * std::sin(q2), dqe);
  const double a11 = c.alpha_kg_m2 + 2 * b, a21 = c.delta_kg_m2 + b, a22 = c.delta_kg_m2;
  const double l11 = std::sqrt(a11);
  const double l21 = a21 / l11;
  const double l22 = std::sqrt(a22 - l21 * l21);
  const double y1 = w(0) / l11;
  const double y2 = (w(1) - l21 * y1) / l22;
  const double x2 = y2 / l22;
  return {(y1 - l21 * x2) / l11, x2};
}

}  // namespace

FlexibleJointPlant::FlexibleJointPlant(const RobotModel& robot, PlantSettings settings)
    : robot_(robot), settings_(std::move(settings)), inertia_(inertial_constants(robot.parameters())) {
  IssueCollector issues;
  const Vec2& jm = settings_.motor_inertia_kg_m2;
  for (int i = 0; i < 2; ++i) {
    issues.check_range("plant.motor_inertia_kg_m2[" + std::to_string(i) + "]", jm(i), 0.0, 1e3);
  }
  if (std::isfinite(jm.sum()) && (jm(0) > 0) != (jm(1) > 0)) {
    issues.add("plant.motor_inertia_kg_m2", format_number(jm(0)) + ", " + format_number(jm(1)),
               "must be zero on both joints (reduced order) or positive on both (full order)");
  }
  issues.check_range("plant.dry_friction_velocity_scale_rad_per_s", settings_.dry_friction_velocity_scale_rad_per_s,
                     0.0, 1.0, false, true);
  issues.throw_if_any();
  reduced_ = jm(0) == 0;
  k_ = robot_.stiffness();
  xi_ = robot_.damping();
  fs_ = robot_.dry_friction();
  fv_ = robot_.viscous_friction();
}

void FlexibleJointPlant::pack(const PlantState& s, std::span<double> y) const {
  for (int i = 0; i < 2; ++i) {
    y[kQe + i] = s.qe(i);
    y[kDqe + i] = s.dqe(i);
    y[kQ + i] = s.q(i);
    if (!reduced_) y[kDq + i] = s.dq(i);
  }
}

PlantState FlexibleJointPlant::unpack(std::span<const double> y) const {
  PlantState s;
  s.qe = {y[kQe], y[kQe + 1]};
  s.dqe = {y[kDqe], y[kDqe + 1]};
  s.q = {y[kQ], y[kQ + 1]};
  if (!reduced_) s.dq = {y[kDq], y[kDq + 1]};
  return s;
}

PlantState FlexibleJointPlant::at_rest(const Vec2& q) const {
  PlantState s;
  s.qe = q;
  s.q = q;
  return s;
}

Vec2 FlexibleJointPlant::motor_speed(std::span<const double> y, const Vec2& gm) const {
  Vec2 dq;
  for (int i = 0; i < 2; ++i) {
    const double r = gm(i) - k_(i) * (y[kQ + i] - y[kQe + i]) + xi_(i) * y[kDqe + i];
    dq(i) = dead_zone(r, fs_(i)).first / (xi_(i) + fv_(i));
  }
  return dq;
}

void FlexibleJointPlant::dead_zone_switching(std::span<const double> y, const Vec2& gm, std::span<double> g) const {
  for (int i = 0; i < 2; ++i) {
    const double r = gm(i) - k_(i) * (y[kQ + i] - y[kQe + i]) + xi_(i) * y[kDqe + i];
    g[static_cast<size_t>(2 * i)] = r - fs_(i);
    g[static_cast<size_t>(2 * i + 1)] = r + fs_(i);
  }
}

Vec2 FlexibleJointPlant::elastic_torque(const PlantState& s) const {
  return k_.cwiseProduct(s.q - s.qe) + xi_.cwiseProduct(s.dq - s.dqe);
}

void FlexibleJointPlant::derivative(std::span<const double> y, const Vec2& gm, std::span<double> dydt) const {
  PlantState s = unpack(y);
  if (reduced_) s.dq = motor_speed(y, gm);
  const Vec2 tau_e = elastic_torque(s);
  const Vec2 ddqe = link_acceleration(inertia_, s.qe(1), s.dqe, tau_e);
  for (int i = 0; i < 2; ++i) {
    dydt[kQe + i] = s.dqe(i);
    dydt[kDqe + i] = ddqe(i);
    dydt[kQ + i] = s.dq(i);
  }
  if (!reduced_) {
    const Vec2 friction = friction_torque(fs_, fv_, s.dq, settings_.dry_friction_velocity_scale_rad_per_s);
    for (int i = 0; i < 2; ++i) {
      dydt[kDq + i] = (gm(i) - tau_e(i) - friction(i)) / settings_.motor_inertia_kg_m2(i);
    }
  }
}

void FlexibleJointPlant::jacobian(std::span<const double> y, const Vec2& gm, std::span<double> jac) const {
  const int n = state_size();
  for (int i = 0; i < n * n; ++i) jac[static_cast<size_t>(i)] = 0;
  auto at = [&](int row, int col) -> double& { return jac[static_cast<size_t>(row * n + col)]; };

  PlantState s = unpack(y);
  // d(dq)/dy: rows are dq_i, columns the states (zero when dq is a state).
  Eigen::Matrix<double, 2, Eigen::Dynamic> ddq_dy = Eigen::Matrix<double, 2, Eigen::Dynamic>::Zero(2, n);
  if (reduced_) {
    for (int i = 0; i < 2; ++i) {
      const double r = gm(i) - k_(i) * (y[kQ + i] - y[kQe + i]) + xi_(i) * y[kDqe + i];
      const auto [value, slope] = dead_zone(r, fs_(i));
      const double g = 1.0 / (xi_(i) + fv_(i));
      s.dq(i) = value * g;
      ddq_dy(i, kQe + i) = slope * g * k_(i);
      ddq_dy(i, kQ + i) = -slope * g * k_(i);
      ddq_dy(i, kDqe + i) = slope * g * xi_(i);
    }
  } else {
    ddq_dy(0, kDq) = 1;
    ddq_dy(1, kDq + 1) = 1;
  }

  // d(tau_e)/dy with tau_e = K (q - qe) + Xi (dq - dqe).
  Eigen::Matrix<double, 2, Eigen::Dynamic> dtau_dy = Eigen::Matrix<double, 2, Eigen::Dynamic>::Zero(2, n);
  for (int i = 0; i < 2; ++i) {
    dtau_dy(i, kQ + i) += k_(i);
    dtau_dy(i, kQe + i) -= k_(i);
    dtau_dy(i, kDqe + i) -= xi_(i);
  }
  dtau_dy += xi_.asDiagonal() * ddq_dy;

  // Link: ddqe = A^-1 w, w = tau_e - c(qe, dqe);
  // d ddqe = A^-1 (dw - dA/dq2 ddqe dq2).
  const Mat2 a = mass_matrix(inertia_, s.qe(1));
  const Eigen::LLT<Mat2> llt(a);
  const Vec2 tau_e = elastic_torque(s);
  const Vec2 ddqe = llt.solve(tau_e - coriolis_torque(inertia_, s.qe(1), s.dqe));
  Eigen::Matrix<double, 2, Eigen::Dynamic> dw = dtau_dy;
  dw.block<2, 2>(0, kDqe) -= coriolis_torque_velocity_jacobian(inertia_, s.qe(1), s.dqe);
  dw.col(kQe + 1) -= coriolis_torque_derivative_q2(inertia_, s.qe(1), s.dqe);
  dw.col(kQe + 1) -= mass_matrix_derivative_q2(inertia_, s.qe(1)) * ddqe;
  const Eigen::Matrix<double, 2, Eigen::Dynamic> dddqe = llt.solve(dw);

  for (int i = 0; i < 2; ++i) {
    at(kQe + i, kDqe + i) = 1;
    for (int c = 0; c < n; ++c) {
      at(kDqe + i, c) = dddqe(i, c);
      at(kQ + i, c) = ddq_dy(i, c);
    }
  }
  if (!reduced_) {
    for (int i = 0; i < 2; ++i) {
      const double vs = settings_.dry_friction_velocity_scale_rad_per_s;
      const double th = std::tanh(s.dq(i) / vs);
      const double dfriction = fs_(i) * (1 - th * th) / vs + fv_(i);
      for (int c = 0; c < n; ++c) {
        at(kDq + i, c) = -dtau_dy(i, c) / settings_.motor_inertia_kg_m2(i);
      }
      at(kDq + i, kDq + i) -= dfriction / settings_.motor_inertia_kg_m2(i);
    }
  }
}

double FlexibleJointPlant::energy(const PlantState& s) const {
  const Vec2 d = s.q - s.qe;
  return link_kinetic_energy(inertia_, s.qe(1), s.dqe) +
         0.5 * s.dq.dot(settings_.motor_inertia_kg_m2.cwiseProduct(s.dq)) + 0.5 * d.dot(k_.cwiseProduct(d));
}

Measurement FlexibleJointPlant::measurement(double t_s, const PlantState& s) const {
  Measurement m;
  m.t_s = t_s;
  m.q_rad = s.q;
  m.dq_rad_per_s = s.dq;
  m.link_q_rad = s.qe;
  m.link_dq_rad_per_s = s.dqe;
  m.joint_torque_N_m = robot_.stiffness().cwiseProduct(s.q - s.qe);
  return m;
}

}  // namespace flextune
