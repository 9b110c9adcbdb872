#include "flextune/identification/dynamic_identification.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "flextune/errors.hpp"
#include "flextune/identification/butterworth.hpp"

namespace flextune::identification {
namespace {

/// Signals of one motion after filtering and differentiation.
struct Prepared {
  const MotionRecord* record = nullptr;
  std::vector<Vec2> q, dq, ddq, torque;
  std::vector<Vec2> raw_torque;  ///< K v before filtering (N m)
  /// sign(dq) (-1, 0, 1), and the same passed through the filter that the
  /// torque passed: the filtered torque holds Fs times the filtered sign,
  /// which differs from Fs sign(dq) for a few filter lengths around a
  /// reversal (fitted against the plain sign, Fs came back 0.16 % low on
  /// generate_dynamic_rigid's reversing moves, 0.4 to 0.5 % high in issue
  /// 13's data).
  std::vector<Vec2> sign, filtered_sign;
};

/// sign(v), 0 when |v| is below `min_speed` (and at v = 0 when min_speed is 0).
double sign_above(double v, double min_speed) {
  if (v == 0 || std::abs(v) < min_speed) return 0.0;
  return v > 0 ? 1.0 : -1.0;
}

/// Checks the sampling of a motion and returns its period (s).
double sample_period(const MotionRecord& r, const std::string& field, size_t min_samples) {
  const size_t n = r.t_s.size();
  if (n != r.q_rad.size() || n != r.current_A.size()) {
    throw ValidationError(field, std::to_string(n) + " times", "must have as many angles and currents as times");
  }
  if (n < min_samples) {
    throw ValidationError(field, std::to_string(n) + " samples",
                          "needs at least " + std::to_string(min_samples) + " samples for the zero-phase filter");
  }
  const double h = (r.t_s.back() - r.t_s.front()) / static_cast<double>(n - 1);
  if (!(h > 0) || !std::isfinite(h)) throw ValidationError(field + ".t_s", format_number(h), "the times must increase");
  for (size_t i = 1; i < n; ++i) {
    const double step = r.t_s[i] - r.t_s[i - 1];
    // 1 % of the period: a logger's jitter, not a missing sample.
    if (std::abs(step - h) > 0.01 * h) {
      const std::string where = i < r.line.size() ? "line " + std::to_string(r.line[i]) + ", column t_s (" + field +
                                                        ", sample " + std::to_string(i) + ")"
                                                  : field + ".t_s[" + std::to_string(i) + "]";
      throw ValidationError(where, format_number(r.t_s[i]),
                            "samples must be uniform: step " + format_number(step) + " s against the mean " +
                                format_number(h) + " s (1 % tolerance)");
    }
  }
  return h;
}

Prepared prepare(const MotionRecord& r, const Vec2& k, const DynamicSettings& s, const std::string& field) {
  const double h0 = r.t_s.size() >= 2 ? (r.t_s.back() - r.t_s.front()) / static_cast<double>(r.t_s.size() - 1) : 0.0;
  const double fs = h0 > 0 ? 1.0 / h0 : 0.0;
  const DigitalFilter filter = butterworth_low_pass(s.filter_order, s.cutoff_Hz, fs > 0 ? fs : 1.0);
  const double h = sample_period(r, field, filtfilt_padding(filter) + 1);
  Prepared p;
  p.record = &r;
  const size_t n = r.t_s.size();
  p.q.resize(n);
  p.dq.resize(n);
  p.ddq.resize(n);
  p.torque.resize(n);
  p.raw_torque.resize(n);
  p.sign.resize(n);
  p.filtered_sign.resize(n);
  for (int j = 0; j < kJoints; ++j) {
    std::vector<double> q(n), tau(n);
    for (size_t i = 0; i < n; ++i) {
      q[i] = r.q_rad[i](j);
      tau[i] = k(j) * r.current_A[i](j);  // eq. 5
    }
    const auto qf = filtfilt(filter, q);
    const auto tf = filtfilt(filter, tau);
    const auto dq = derivative(qf, h);
    const auto ddq = derivative(dq, h);
    // Never above the speed that leaves a joint's equation (a caller may lower that).
    const double rest_speed = std::min(s.rest_speed_rad_per_s, s.min_speed_rad_per_s);
    std::vector<double> sg(n);
    for (size_t i = 0; i < n; ++i) sg[i] = sign_above(dq[i], rest_speed);
    const auto sgf = filtfilt(filter, sg);
    for (size_t i = 0; i < n; ++i) {
      p.sign[i](j) = sg[i];
      p.filtered_sign[i](j) = sgf[i];
      p.q[i](j) = qf[i];
      p.dq[i](j) = dq[i];
      p.ddq[i](j) = ddq[i];
      p.torque[i](j) = tf[i];
      p.raw_torque[i](j) = tau[i];
    }
  }
  return p;
}

const std::vector<std::string> kFastNames{"alpha_kg_m2", "beta_kg_m2", "delta_kg_m2", "Fv1_N_m_s_per_rad",
                                          "Fv2_N_m_s_per_rad"};

/// The rigid inertial and Coriolis torque of eq. 2 (N m) on prepared signals.
Vec2 inertial_torque(const InertialConstants& c, const Prepared& p, size_t i) {
  return mass_matrix(c, p.q[i](1)) * p.ddq[i] + coriolis_torque(c, p.q[i](1), p.dq[i]);
}

/// Step 3 for joint j, x = (Fs_j, Fv_j):
/// Gamma_j - inertial_j = Fs_j filtered sign(dq_j) + Fv_j dq_j over the
/// low-speed samples faster than min_speed; `inertia` (when given) supplies
/// the inertial torque, else it is neglected. sigma^2 from the unfiltered
/// torque against the unfiltered sign.
LinearLeastSquares fit_dry_friction(const std::vector<Prepared>& prepared, int j, const DynamicSettings& s,
                                const InertialConstants* inertia) {
  std::vector<std::array<double, 5>> rows;  // filtered sign, dq, filtered torque, raw torque, sign
  for (const auto& p : prepared) {
    if (!p.record->low_speed) continue;
    for (size_t i = 0; i < p.q.size(); ++i) {
      if (sign_above(p.dq[i](j), s.min_speed_rad_per_s) == 0) continue;
      const double rigid = inertia ? inertial_torque(*inertia, p, i)(j) : 0.0;
      rows.push_back({p.filtered_sign[i](j), p.dq[i](j), p.torque[i](j) - rigid, p.raw_torque[i](j) - rigid,
                      p.sign[i](j)});
    }
  }
  const auto m = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd w(m, 2), w_raw(m, 2);
  Eigen::VectorXd y(m), y_raw(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto& r = rows[static_cast<size_t>(i)];
    w.row(i) << r[0], r[1];
    w_raw.row(i) << r[4], r[1];
    y(i) = r[2];
    y_raw(i) = r[3];
  }
  const std::string n = std::to_string(j + 1);
  auto fit = solve_linear_least_squares(w, y, {"Fs" + n, "Fv" + n}, "low_speed motions, joint " + n);
  use_residuals(fit, y_raw - w_raw * fit.x);
  return fit;
}

/// Step 4: alpha, beta, delta, Fv1, Fv2 from the fast motions with Fs given.
struct FastFit {
  LinearLeastSquares fit;
  Eigen::MatrixXd w;             ///< the regressor (filtered signals)
  Eigen::VectorXd y;             ///< filtered torque minus Fs times the filtered sign (N m)
  Eigen::MatrixXd sign_columns;  ///< the filtered sign(dq_j) of each row, column j: y = torque - S Fs
  std::vector<int> joint_of_row;
  InertialConstants inertia;
};

FastFit fit_fast_motions(const std::vector<Prepared>& prepared, const Vec2& fs, const DynamicSettings& s) {
  std::vector<Eigen::Matrix<double, 1, 5>> rows;
  std::vector<double> rhs, rhs_raw;
  std::vector<Eigen::RowVector2d> signs;
  FastFit out;
  for (const auto& p : prepared) {
    if (p.record->low_speed) continue;
    for (size_t i = 0; i < p.q.size(); ++i) {
      const double c2 = std::cos(p.q[i](1)), s2 = std::sin(p.q[i](1));
      const Vec2& dq = p.dq[i];
      const Vec2& ddq = p.ddq[i];
      if (sign_above(dq(0), s.min_speed_rad_per_s) != 0) {
        Eigen::Matrix<double, 1, 5> r;
        r << ddq(0), c2 * (2 * ddq(0) + ddq(1)) - s2 * (2 * dq(0) * dq(1) + dq(1) * dq(1)), ddq(1), dq(0), 0.0;
        rows.push_back(r);
        rhs.push_back(p.torque[i](0) - fs(0) * p.filtered_sign[i](0));
        rhs_raw.push_back(p.raw_torque[i](0) - fs(0) * p.sign[i](0));
        signs.emplace_back(p.filtered_sign[i](0), 0.0);
        out.joint_of_row.push_back(0);
      }
      if (sign_above(dq(1), s.min_speed_rad_per_s) != 0) {
        Eigen::Matrix<double, 1, 5> r;
        r << 0.0, c2 * ddq(0) + s2 * dq(0) * dq(0), ddq(0) + ddq(1), 0.0, dq(1);
        rows.push_back(r);
        rhs.push_back(p.torque[i](1) - fs(1) * p.filtered_sign[i](1));
        rhs_raw.push_back(p.raw_torque[i](1) - fs(1) * p.sign[i](1));
        signs.emplace_back(0.0, p.filtered_sign[i](1));
        out.joint_of_row.push_back(1);
      }
    }
  }
  const auto m = static_cast<Eigen::Index>(rows.size());
  out.w.resize(m, 5);
  out.y.resize(m);
  out.sign_columns.resize(m, 2);
  Eigen::VectorXd y_raw(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    out.w.row(i) = rows[static_cast<size_t>(i)];
    out.y(i) = rhs[static_cast<size_t>(i)];
    y_raw(i) = rhs_raw[static_cast<size_t>(i)];
    out.sign_columns.row(i) = signs[static_cast<size_t>(i)];
  }
  out.fit = solve_linear_least_squares(out.w, out.y, kFastNames, "fast motions");
  use_residuals(out.fit, y_raw - out.w * out.fit.x);
  out.inertia = {out.fit.x(0), out.fit.x(1), out.fit.x(2)};
  return out;
}

}  // namespace

Vec2 rigid_model_torque(const InertialConstants& c, const Vec2& fs, const Vec2& fv, const Vec2& q, const Vec2& dq,
                        const Vec2& ddq, double min_speed) {
  const Vec2 rigid = mass_matrix(c, q(1)) * ddq + coriolis_torque(c, q(1), dq);
  return rigid + Vec2(fs(0) * sign_above(dq(0), min_speed) + fv(0) * dq(0),
                      fs(1) * sign_above(dq(1), min_speed) + fv(1) * dq(1));
}

DynamicIdentification identify_dynamics(const DynamicMeasurements& m, const DynamicSettings& s) {
  IssueCollector issues;
  for (int j = 0; j < kJoints; ++j) {
    issues.check_range("torque_constant_N_m_per_A[" + std::to_string(j) + "]", m.torque_constant_N_m_per_A(j), 0.0,
                       1e6, false, true);
  }
  issues.check_range("min_speed_rad_per_s", s.min_speed_rad_per_s, 0.0, 100.0, false, true);
  issues.check_range("rest_speed_rad_per_s", s.rest_speed_rad_per_s, 0.0, 100.0);
  if (m.motions.empty()) issues.add("motions", "0", "needs at least one low-speed and one fast motion");
  issues.throw_if_any();

  std::vector<Prepared> prepared;
  for (const auto& r : m.motions) prepared.push_back(prepare(r, m.torque_constant_N_m_per_A, s, "motion " + std::to_string(r.id)));

  // Two passes: the low-speed fit leaves out the inertial torque, which
  // does not bias Fs by symmetry on rest-to-rest or periodic moves but
  // dominates its residuals (sigma_Fs came out 7 to 8 times too large), so
  // the second pass subtracts the first pass's inertial torque from the
  // low-speed torques, and the fast fit then uses the second pass's Fs.
  DynamicIdentification out;
  std::array<LinearLeastSquares, kJoints> dry;
  FastFit fast;
  for (int pass = 0; pass < 2; ++pass) {
    const InertialConstants* inertia = pass == 0 ? nullptr : &fast.inertia;
    for (int j = 0; j < kJoints; ++j) dry[static_cast<size_t>(j)] = fit_dry_friction(prepared, j, s, inertia);
    fast = fit_fast_motions(prepared, Vec2(dry[0].x(0), dry[1].x(0)), s);
  }
  for (int j = 0; j < kJoints; ++j) {
    const std::string n = std::to_string(j + 1);
    const auto& fit = dry[static_cast<size_t>(j)];
    out.dry_friction_N_m(j) = fit.x(0);
    out.dry_friction_estimates.push_back({"Fs" + n + "_N_m", fit.x(0), std::sqrt(fit.covariance(0, 0))});
    out.dry_friction_estimates.push_back(
        {"Fv" + n + "_low_speed_N_m_s_per_rad", fit.x(1), std::sqrt(fit.covariance(1, 1))});
  }

  // The fast fit holds Fs fixed at the low-speed estimates: x = P (y - S Fs)
  // with P = (W^T W)^-1 W^T and S the filtered sign columns, so Fs's error
  // moves x by -P S dFs; Fs comes from other motions (independent noise),
  // so cov(x) = sigma^2 (W^T W)^-1 + (P S) cov(Fs) (P S)^T. Leaving the
  // second term out made sigma_Fv 7 to 16 times too small.
  const auto& fit = fast.fit;
  const Eigen::MatrixXd ps = fit.normal_inverse * (fast.w.transpose() * fast.sign_columns);
  Eigen::Matrix2d cov_fs = Eigen::Matrix2d::Zero();
  for (int j = 0; j < kJoints; ++j) cov_fs(j, j) = dry[static_cast<size_t>(j)].covariance(0, 0);
  const Eigen::MatrixXd covariance = fit.covariance + ps * cov_fs * ps.transpose();
  for (size_t i = 0; i < kFastNames.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    out.estimates.push_back({kFastNames[i], fit.x(k), std::sqrt(covariance(k, k))});
  }
  const auto& joint_of_row = fast.joint_of_row;
  out.inertia = fast.inertia;
  out.viscous_friction_N_m_s = {fit.x(3), fit.x(4)};
  out.condition_number = fit.condition_number;
  out.equations = joint_of_row.size();
  std::vector<double> r1, r2, all;
  for (size_t i = 0; i < joint_of_row.size(); ++i) {
    const double r = fit.residuals(static_cast<Eigen::Index>(i));
    (joint_of_row[i] == 0 ? r1 : r2).push_back(r);
    all.push_back(r);
  }
  out.residual_joint1 = residual_statistics(r1);
  out.residual_joint2 = residual_statistics(r2);
  out.residual = residual_statistics(all);
  const Eigen::VectorXd filtered = fast.y - fast.w * fit.x;
  out.filtered_residual = residual_statistics(std::span<const double>(filtered.data(), static_cast<size_t>(filtered.size())));

  for (const auto& p : prepared) {
    TorqueTrace t;
    t.motion = p.record->id;
    t.low_speed = p.record->low_speed;
    t.t_s = p.record->t_s;
    t.measured_N_m = p.torque;
    t.raw_N_m = p.raw_torque;
    t.dq_rad_per_s = p.dq;
    for (size_t i = 0; i < p.q.size(); ++i) {
      t.model_N_m.push_back(rigid_model_torque(out.inertia, out.dry_friction_N_m, out.viscous_friction_N_m_s, p.q[i],
                                               p.dq[i], p.ddq[i], s.min_speed_rad_per_s));
    }
    out.traces.push_back(std::move(t));
  }
  return out;
}

RobotParameters robot_with_base_parameters(const RobotParameters& base, const InertialConstants& c, const Vec2& fs,
                                           const Vec2& fv, std::vector<std::string>& notes) {
  RobotParameters r = base;
  auto& j1 = r.joints[0];
  auto& j2 = r.joints[1];
  const double l1 = j1.length_m, m1 = j1.mass_kg, lc1 = j1.com_distance_m, m2 = j2.mass_kg;
  IssueCollector issues;
  if (!(c.beta_kg_m2 > 0)) issues.add("beta_kg_m2", c.beta_kg_m2, "must be > 0 (m2 L1 Lc2 with Lc2 > 0)");
  issues.throw_if_any();
  const double lc2 = c.beta_kg_m2 / (m2 * l1);
  const double i2 = c.delta_kg_m2 - m2 * lc2 * lc2;
  const double i1 = c.alpha_kg_m2 - m1 * lc1 * lc1 - m2 * l1 * l1 - c.delta_kg_m2;
  if (!(i2 >= 0)) {
    issues.add("delta_kg_m2", c.delta_kg_m2,
               "must be >= m2 Lc2^2 = " + format_number(m2 * lc2 * lc2) + " (Lc2 = beta / (m2 L1) with the base m2 = " +
                   format_number(m2) + " kg) for I2 >= 0");
  }
  if (!(i1 >= 0)) {
    issues.add("alpha_kg_m2", c.alpha_kg_m2,
               "must be >= m1 Lc1^2 + m2 L1^2 + delta = " + format_number(m1 * lc1 * lc1 + m2 * l1 * l1 + c.delta_kg_m2) +
                   " (base m1, Lc1, m2, L1) for I1 >= 0");
  }
  issues.throw_if_any();
  j2.com_distance_m = lc2;
  j2.inertia_kg_m2 = i2;
  j1.inertia_kg_m2 = i1;
  for (int j = 0; j < kJoints; ++j) {
    r.joints[static_cast<size_t>(j)].dry_friction_N_m = fs(j);
    r.joints[static_cast<size_t>(j)].viscous_friction_N_m_s_per_rad = fv(j);
  }
  notes.push_back("only alpha, beta, delta are identifiable from torques (eq. 2 has 3 inertial base parameters), "
                  "and only they enter FlexTune's dynamics");
  notes.push_back("kept from the base robot: L1 = " + format_number(l1) + " m, L2, m1 = " + format_number(m1) +
                  " kg, Lc1 = " + format_number(lc1) + " m, m2 = " + format_number(m2) +
                  " kg, stiffness, damping, limits");
  notes.push_back("derived so that alpha, beta, delta are met exactly: Lc2 = beta / (m2 L1) = " + format_number(lc2) +
                  " m, I2 = delta - m2 Lc2^2 = " + format_number(i2) + " kg m^2, I1 = alpha - m1 Lc1^2 - m2 L1^2 - delta = " +
                  format_number(i1) + " kg m^2");
  notes.push_back("identified: Fs1, Fs2 (low-speed motions), Fv1, Fv2 (fast motions)");
  return r;
}

}  // namespace flextune::identification
