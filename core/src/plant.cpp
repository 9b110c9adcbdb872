#include "flextune/plant.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "flextune/errors.hpp"

namespace flextune {
namespace {

/// Dead zone dz(r, F) = 0 if |r| <= F, else r - F sign(r); its slope in r.
std::pair<double, double> dead_zone(double r, double f) {
  if (r > f) return {r - f, 1.0};
  if (r < -f) return {r + f, 1.0};
  return {0.0, 0.0};
}

/// What the dead zone of joint i sees on the reduced plant (Jm = 0, states
/// [qe, dqe, q] of n joints each): r = Gm - k (q - qe) + xi dqe (N m); the
/// motor turns at dz(r, Fs) / (xi + Fv). `n` is a template argument's
/// constant on the two-joint hot path.
double dead_zone_input(const JointDrives& d, std::span<const double> y, const JointVector& gm, int n, int i) {
  return gm(i) - d.stiffness_N_m_per_rad(i) * (y[2 * n + i] - y[i]) + d.damping_N_m_s_per_rad(i) * y[n + i];
}

/// n rows, one column per state: the plant's partial derivatives of a joint quantity.
using JointByState = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, 4 * kMaxJoints>;

void check_drives(const JointDrives& d, int n, IssueCollector& issues) {
  const auto check = [&](const std::string& field, const JointVector& v, bool zero_allowed) {
    if (!issues.check_size("drives." + field, v.size(), n)) return;
    for (int i = 0; i < n; ++i) {
      if (zero_allowed) {
        issues.check_non_negative(index_field("drives." + field, i), v(i));
      } else {
        issues.check_positive(index_field("drives." + field, i), v(i));
      }
    }
  };
  check("stiffness_N_m_per_rad", d.stiffness_N_m_per_rad, false);
  check("damping_N_m_s_per_rad", d.damping_N_m_s_per_rad, false);
  check("dry_friction_N_m", d.dry_friction_N_m, true);
  check("viscous_friction_N_m_s_per_rad", d.viscous_friction_N_m_s_per_rad, true);
}

}  // namespace

JointDrives joint_drives(const RobotModel& robot) {
  return {robot.stiffness(), robot.damping(), robot.dry_friction(), robot.viscous_friction()};
}

FlexibleJointPlant::FlexibleJointPlant(const RobotModel& robot, PlantSettings settings)
    : FlexibleJointPlant(make_arm(robot.parameters()), joint_drives(robot), std::move(settings)) {}

void check_plant_settings(IssueCollector& issues, const PlantSettings& settings, int joints) {
  const JointVector& jm = settings.motor_inertia_kg_m2;
  if (issues.check_size("plant.motor_inertia_kg_m2", jm.size(), joints)) {
    for (int i = 0; i < joints; ++i) issues.check_range(index_field("plant.motor_inertia_kg_m2", i), jm(i), 0.0, 1e3);
    const Eigen::Index positive = (jm.array() > 0).count();
    if (std::isfinite(jm.sum()) && positive != 0 && positive != joints) {
      std::string values;
      for (int i = 0; i < joints; ++i) values += (i ? ", " : "") + format_number(jm(i));
      const std::string all = joints == 2 ? "both" : "every joint";
      issues.add("plant.motor_inertia_kg_m2", values,
                 "must be zero on " + (joints == 2 ? "both joints" : all) + " (reduced order) or positive on " + all +
                     " (full order)");
    }
  }
  issues.check_range("plant.dry_friction_velocity_scale_rad_per_s", settings.dry_friction_velocity_scale_rad_per_s,
                     0.0, 1.0, false, true);
}

FlexibleJointPlant::FlexibleJointPlant(std::shared_ptr<const ArmModel> arm, JointDrives drives,
                                       PlantSettings settings)
    : arm_(std::move(arm)), drives_(std::move(drives)), settings_(std::move(settings)), n_(arm_ ? arm_->joint_count() : 0) {
  if (!arm_) throw ValidationError("plant.arm", "none", "must be an arm model");
  IssueCollector issues;
  check_drives(drives_, n_, issues);
  check_plant_settings(issues, settings_, n_);
  issues.throw_if_any();
  reduced_ = settings_.motor_inertia_kg_m2(0) == 0;
}

// State layout: [qe (n), dqe (n), q (n), and for Jm > 0 dq (n)].

void FlexibleJointPlant::pack(const PlantState& s, std::span<double> y) const {
  const int n = n_;
  for (int i = 0; i < n; ++i) {
    y[i] = s.qe(i);
    y[n + i] = s.dqe(i);
    y[2 * n + i] = s.q(i);
    if (!reduced_) y[3 * n + i] = s.dq(i);
  }
}

PlantState FlexibleJointPlant::unpack(std::span<const double> y) const {
  const int n = n_;
  const auto joints = [&](int first) { return Eigen::Map<const Eigen::VectorXd>(y.data() + first, n); };
  PlantState s;
  s.qe = joints(0);
  s.dqe = joints(n);
  s.q = joints(2 * n);
  s.dq = reduced_ ? JointVector(JointVector::Zero(n)) : JointVector(joints(3 * n));
  return s;
}

PlantState FlexibleJointPlant::at_rest(const JointVector& q) const {
  PlantState s;
  s.qe = q;
  // Each spring twisted by what holds its link against gravity: k (q_motor - qe) = g(qe).
  s.q = q + arm_->gravity_torque(q).cwiseQuotient(drives_.stiffness_N_m_per_rad);
  s.dqe = JointVector::Zero(n_);
  s.dq = JointVector::Zero(n_);
  return s;
}

JointVector FlexibleJointPlant::motor_speed(std::span<const double> y, const JointVector& gm) const {
  const int n = n_;
  const JointDrives& d = drives_;
  JointVector dq(n);
  for (int i = 0; i < n; ++i) {
    const double r = dead_zone_input(d, y, gm, n, i);
    dq(i) = dead_zone(r, d.dry_friction_N_m(i)).first / (d.damping_N_m_s_per_rad(i) + d.viscous_friction_N_m_s_per_rad(i));
  }
  return dq;
}

void FlexibleJointPlant::dead_zone_switching(std::span<const double> y, const JointVector& gm,
                                             std::span<double> g) const {
  const int n = n_;
  const JointDrives& d = drives_;
  for (int i = 0; i < n; ++i) {
    const double r = dead_zone_input(d, y, gm, n, i);
    g[static_cast<size_t>(2 * i)] = r - d.dry_friction_N_m(i);
    g[static_cast<size_t>(2 * i + 1)] = r + d.dry_friction_N_m(i);
  }
}

void FlexibleJointPlant::motor_decay_rates(std::span<const double> y, const JointVector& gm,
                                           std::span<double> rates) const {
  const int n = n_;
  const JointDrives& d = drives_;
  std::fill(rates.begin(), rates.end(), 0.0);
  for (int i = 0; i < n; ++i) {
    const double r = dead_zone_input(d, y, gm, n, i);
    // Sticking (dq = 0) needs dry friction: without it dz(r, 0) = r is
    // linear everywhere, r = 0 included, and the rate never changes.
    const double fs = d.dry_friction_N_m(i);
    if (fs > 0 && std::abs(r) <= fs) continue;
    rates[static_cast<size_t>(2 * n + i)] =
        d.stiffness_N_m_per_rad(i) / (d.damping_N_m_s_per_rad(i) + d.viscous_friction_N_m_s_per_rad(i));
  }
}

std::vector<int> FlexibleJointPlant::motor_decay_anchors() const {
  std::vector<int> anchors(static_cast<size_t>(state_size()), -1);
  for (int i = 0; i < n_; ++i) anchors[static_cast<size_t>(2 * n_ + i)] = i;
  return anchors;
}

JointVector FlexibleJointPlant::elastic_torque(const PlantState& s) const {
  return drives_.stiffness_N_m_per_rad.cwiseProduct(s.q - s.qe) + drives_.damping_N_m_s_per_rad.cwiseProduct(s.dq - s.dqe);
}

void FlexibleJointPlant::derivative(std::span<const double> y, const JointVector& gm, std::span<double> dydt) const {
  // Two joints get loops of a fixed length, which the compiler unrolls; with a
  // run-time length it turns the copies into memcpy calls, 15 % of a sampled run.
  if (n_ == 2) {
    derivative_of<2>(y, gm, dydt);
  } else {
    derivative_of<Eigen::Dynamic>(y, gm, dydt);
  }
}

template <int Joints>
void FlexibleJointPlant::derivative_of(std::span<const double> y, const JointVector& gm, std::span<double> dydt) const {
  // Written on the state vector directly, without a PlantState: this is the
  // hot path of every run (60 to 75 ns per evaluation, docs/benchmarks.md).
  const int n = Joints == Eigen::Dynamic ? n_ : Joints;
  const JointDrives& d = drives_;
  JointVector qe(n), dqe(n), tau_e(n), dq(n);
  for (int i = 0; i < n; ++i) {
    qe(i) = y[i];
    dqe(i) = y[n + i];
    const double deflection = y[2 * n + i] - y[i];
    if (reduced_) {
      const double r = dead_zone_input(d, y, gm, n, i);
      dq(i) = dead_zone(r, d.dry_friction_N_m(i)).first /
              (d.damping_N_m_s_per_rad(i) + d.viscous_friction_N_m_s_per_rad(i));
    } else {
      dq(i) = y[3 * n + i];
    }
    tau_e(i) = d.stiffness_N_m_per_rad(i) * deflection + d.damping_N_m_s_per_rad(i) * (dq(i) - dqe(i));
    dydt[i] = dqe(i);
    dydt[2 * n + i] = dq(i);
  }
  const JointVector ddqe = arm_->link_acceleration(qe, dqe, tau_e);
  for (int i = 0; i < n; ++i) dydt[n + i] = ddqe(i);
  if (!reduced_) {
    const double vs = settings_.dry_friction_velocity_scale_rad_per_s;
    for (int i = 0; i < n; ++i) {
      const double friction = d.dry_friction_N_m(i) * friction_sign(dq(i), vs) + d.viscous_friction_N_m_s_per_rad(i) * dq(i);
      dydt[3 * n + i] = (gm(i) - tau_e(i) - friction) / settings_.motor_inertia_kg_m2(i);
    }
  }
}

void FlexibleJointPlant::jacobian(std::span<const double> y, const JointVector& gm, std::span<double> jac) const {
  const int n = n_, ns = state_size();
  const int kQe = 0, kDqe = n, kQ = 2 * n, kDq = 3 * n;
  const JointDrives& d = drives_;
  const JointVector &k = d.stiffness_N_m_per_rad, &xi = d.damping_N_m_s_per_rad;
  for (int i = 0; i < ns * ns; ++i) jac[static_cast<size_t>(i)] = 0;
  auto at = [&](int row, int col) -> double& { return jac[static_cast<size_t>(row * ns + col)]; };

  PlantState s = unpack(y);
  // d(dq)/dy: rows are dq_i, columns the states (zero when dq is a state).
  JointByState ddq_dy = JointByState::Zero(n, ns);
  if (reduced_) {
    for (int i = 0; i < n; ++i) {
      const double r = dead_zone_input(d, y, gm, n, i);
      const auto [value, slope] = dead_zone(r, d.dry_friction_N_m(i));
      const double g = 1.0 / (xi(i) + d.viscous_friction_N_m_s_per_rad(i));
      s.dq(i) = value * g;
      ddq_dy(i, kQe + i) = slope * g * k(i);
      ddq_dy(i, kQ + i) = -slope * g * k(i);
      ddq_dy(i, kDqe + i) = slope * g * xi(i);
    }
  } else {
    for (int i = 0; i < n; ++i) ddq_dy(i, kDq + i) = 1;
  }

  // d(tau_e)/dy with tau_e = K (q - qe) + Xi (dq - dqe).
  JointByState dtau_dy = JointByState::Zero(n, ns);
  for (int i = 0; i < n; ++i) {
    dtau_dy(i, kQ + i) += k(i);
    dtau_dy(i, kQe + i) -= k(i);
    dtau_dy(i, kDqe + i) -= xi(i);
  }
  dtau_dy += xi.asDiagonal() * ddq_dy;

  // Link: ddqe = A^-1 w, w = tau_e - c(qe, dqe) (gravity included in c);
  // d ddqe = A^-1 (dw - sum_j dA/dqe_j ddqe dqe_j).
  const Eigen::LLT<JointMatrix> llt(arm_->mass_matrix(s.qe));
  const JointVector tau_e = elastic_torque(s);
  const JointVector ddqe = llt.solve(tau_e - arm_->bias_torque(s.qe, s.dqe));
  JointByState dw = dtau_dy;
  dw.middleCols(kDqe, n) -= arm_->bias_torque_velocity_jacobian(s.qe, s.dqe);
  dw.middleCols(kQe, n) -= arm_->bias_torque_position_jacobian(s.qe, s.dqe);
  for (int j = 0; j < n; ++j) dw.col(kQe + j) -= arm_->mass_matrix_derivative(s.qe, j) * ddqe;
  const JointByState dddqe = llt.solve(dw);

  for (int i = 0; i < n; ++i) {
    at(kQe + i, kDqe + i) = 1;
    for (int c = 0; c < ns; ++c) {
      at(kDqe + i, c) = dddqe(i, c);
      at(kQ + i, c) = ddq_dy(i, c);
    }
  }
  if (!reduced_) {
    const double vs = settings_.dry_friction_velocity_scale_rad_per_s;
    for (int i = 0; i < n; ++i) {
      const double th = std::tanh(s.dq(i) / vs);
      const double dfriction = d.dry_friction_N_m(i) * (1 - th * th) / vs + d.viscous_friction_N_m_s_per_rad(i);
      for (int c = 0; c < ns; ++c) {
        at(kDq + i, c) = -dtau_dy(i, c) / settings_.motor_inertia_kg_m2(i);
      }
      at(kDq + i, kDq + i) -= dfriction / settings_.motor_inertia_kg_m2(i);
    }
  }
}

double FlexibleJointPlant::energy(const PlantState& s) const {
  const JointVector deflection = s.q - s.qe;
  return 0.5 * s.dqe.dot(arm_->mass_matrix(s.qe) * s.dqe) +
         0.5 * s.dq.dot(settings_.motor_inertia_kg_m2.cwiseProduct(s.dq)) +
         0.5 * deflection.dot(drives_.stiffness_N_m_per_rad.cwiseProduct(deflection)) + arm_->potential_energy(s.qe);
}

Measurement FlexibleJointPlant::measurement(double t_s, const PlantState& s) const {
  Measurement m(n_);
  m.t_s = t_s;
  m.q_rad = s.q;
  m.dq_rad_per_s = s.dq;
  m.link_q_rad = s.qe;
  m.link_dq_rad_per_s = s.dqe;
  m.joint_torque_N_m = drives_.stiffness_N_m_per_rad.cwiseProduct(s.q - s.qe);
  return m;
}

}  // namespace flextune
