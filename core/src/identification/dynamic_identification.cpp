#include "flextune/identification/dynamic_identification.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "flextune/errors.hpp"
#include "flextune/identification/butterworth.hpp"

namespace flextune::identification {
namespace {

/// eq. 2's regressor row of joint `joint` (0 or 1) in the unknowns
/// (alpha, beta, delta, Fv1, Fv2): Gamma_joint - Coulomb = row . x.
using RegressorRow = Eigen::Matrix<double, 1, 5>;

RegressorRow regressor_row(int joint, double q2, const Vec2& dq, const Vec2& ddq) {
  const double c2 = std::cos(q2), s2 = std::sin(q2);
  RegressorRow r;
  if (joint == 0) {
    r << ddq(0), c2 * (2 * ddq(0) + ddq(1)) - s2 * (2 * dq(0) * dq(1) + dq(1) * dq(1)), ddq(1), dq(0), 0.0;
  } else {
    r << 0.0, c2 * ddq(0) + s2 * dq(0) * dq(0), ddq(0) + ddq(1), 0.0, dq(1);
  }
  return r;
}

/// Signals of one motion after filtering and differentiation.
struct Prepared {
  const MotionRecord* record = nullptr;
  std::vector<Vec2> q, dq;  ///< angles and speeds from the derivative filter (rad, rad/s)
  /// Per joint and sample, eq. 2's regressor from those signals, through
  /// the torque's filter column by column: the parallel filtering that keeps
  /// the non-linear columns consistent with the filtered torque.
  std::array<std::vector<RegressorRow>, kJoints> regressor;
  std::vector<Vec2> torque;      ///< K v through the derivative filter, then the torque filter (N m)
  std::vector<Vec2> raw_torque;  ///< K v before filtering (N m)
  /// sign(dq) (-1, 0, 1), and the same passed through the filters that the
  /// torque passed: the filtered torque holds Fs times the filtered sign,
  /// which differs from Fs sign(dq) for a few filter lengths around a
  /// reversal (fitted against the plain sign, Fs came back 0.16 % low on
  /// generate_dynamic_rigid's reversing moves, 0.4 to 0.5 % high in issue
  /// 13's data).
  std::vector<Vec2> sign, filtered_sign;
  /// How much of a sample's filtered torque comes from samples where the
  /// joint is at rest for the sign column: sum |g(i - k)| over them, g the
  /// filters' impulse response (0 to 1). See rest_leakage below.
  std::vector<Vec2> rest_leakage;
  double rest_reach_s = 0;  ///< how far a long rest's leakage stays above the limit (s)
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

/// The derivative filter's cut-off (Hz): four times the torque filter's,
/// below 0.45 times the sample rate, never below the torque filter's.
double derivative_cutoff_Hz(double cutoff_Hz, double sample_rate_Hz) {
  return std::max(cutoff_Hz, std::min(4 * cutoff_Hz, 0.45 * sample_rate_Hz));
}

/// The share of a sample's filtered torque that may come from samples where
/// the sign column is 0 (rest) above which it is left out. At rest and as
/// a joint starts or stops, its speed is below rest_speed while the true
/// Coulomb torque may already (or still) be +-Fs or anything below it
/// (static friction): the filters smear that unknown torque over about
/// 3 / fc, where it biased the inertial constants (+0.085, -0.075, +0.070 %
/// at 10 Hz on generate_dynamic_rigid's moves without noise). 1e-3 bounds
/// the smeared error at 1e-3 Fs (3 mN m on the paper's robot).
constexpr double kMaxRestLeakage = 1e-3;

/// |g|, g the impulse response of `first` then `second` (both zero-phase),
/// centred at index (size - 1) / 2 and cut where the rest of |g| sums to
/// less than 1e-6.
std::vector<double> absolute_impulse_response(const DigitalFilter& first, const DigitalFilter& second,
                                              double cutoff_Hz, double sample_rate_Hz) {
  // 10 / fc holds every tail that matters: the slowest pole of an order-8
  // Butterworth decays as exp(-2 pi fc sin(pi / 16) t), 1e-8 by 7.7 / fc.
  const auto half = static_cast<size_t>(std::ceil(10 * sample_rate_Hz / cutoff_Hz));
  std::vector<double> impulse(2 * half + 1, 0.0);
  impulse[half] = 1;
  std::vector<double> g = filtfilt(second, filtfilt(first, impulse));
  for (double& v : g) v = std::abs(v);
  size_t keep = half;
  double tail = 0;
  while (keep > 0 && tail + g[half + keep] + g[half - keep] < 1e-6) {
    tail += g[half + keep] + g[half - keep];
    --keep;
  }
  return {g.begin() + static_cast<std::ptrdiff_t>(half - keep), g.begin() + static_cast<std::ptrdiff_t>(half + keep + 1)};
}

/// The distance from the edge of a long rest beyond which its leakage is
/// below `limit` (s): where the one-sided tail of `kernel` falls below it.
double rest_reach_s(const std::vector<double>& kernel, double limit, double sample_period_s) {
  const size_t half = kernel.size() / 2;
  double tail = 0;
  size_t d = half;
  for (; d > 0; --d) {
    tail += kernel[half + d];
    if (tail >= limit) break;
  }
  return static_cast<double>(d) * sample_period_s;
}

/// sum over k of kernel(i - k) at_rest(k), for every i (kernel centred).
std::vector<double> leakage(const std::vector<double>& kernel, const std::vector<double>& at_rest) {
  const auto n = static_cast<std::ptrdiff_t>(at_rest.size());
  const auto half = static_cast<std::ptrdiff_t>(kernel.size() / 2);
  std::vector<double> out(at_rest.size(), 0.0);
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    if (at_rest[static_cast<size_t>(k)] == 0) continue;
    for (std::ptrdiff_t i = std::max<std::ptrdiff_t>(0, k - half); i < std::min(n, k + half + 1); ++i) {
      out[static_cast<size_t>(i)] += kernel[static_cast<size_t>(i - k + half)];
    }
  }
  return out;
}

/// filtfilt of column `c` of `rows`.
std::vector<double> filtered_column(const DigitalFilter& f, const std::vector<RegressorRow>& rows, int c) {
  std::vector<double> x(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) x[i] = rows[i](c);
  return filtfilt(f, x);
}

Prepared prepare(const MotionRecord& r, const Vec2& k, const DynamicSettings& s, const std::string& field) {
  const double h0 = r.t_s.size() >= 2 ? (r.t_s.back() - r.t_s.front()) / static_cast<double>(r.t_s.size() - 1) : 0.0;
  const double fs = h0 > 0 ? 1.0 / h0 : 1.0;
  const DigitalFilter filter = butterworth_low_pass(s.filter_order, s.cutoff_Hz, fs);
  const DigitalFilter derivative_filter =
      butterworth_low_pass(s.filter_order, derivative_cutoff_Hz(s.cutoff_Hz, fs), fs);
  const double h = sample_period(r, field, filtfilt_padding(filter) + 1);
  Prepared p;
  p.record = &r;
  const size_t n = r.t_s.size();
  p.q.resize(n);
  p.dq.resize(n);
  p.torque.resize(n);
  p.raw_torque.resize(n);
  p.sign.resize(n);
  p.filtered_sign.resize(n);
  p.rest_leakage.resize(n);
  std::vector<Vec2> ddq(n);
  const std::vector<double> kernel = absolute_impulse_response(derivative_filter, filter, s.cutoff_Hz, fs);
  p.rest_reach_s = rest_reach_s(kernel, kMaxRestLeakage, h);
  // Never above the speed that leaves a joint's equation (a caller may lower that).
  const double rest_speed = std::min(s.rest_speed_rad_per_s, s.min_speed_rad_per_s);
  for (int j = 0; j < kJoints; ++j) {
    std::vector<double> q(n), tau(n);
    for (size_t i = 0; i < n; ++i) {
      q[i] = r.q_rad[i](j);
      tau[i] = k(j) * r.current_A[i](j);  // eq. 5
    }
    const auto qf = filtfilt(derivative_filter, q);
    const auto dq = derivative(qf, h);
    const auto ddq_j = derivative(dq, h);
    const auto tf = filtfilt(filter, filtfilt(derivative_filter, tau));
    std::vector<double> sg(n);
    for (size_t i = 0; i < n; ++i) sg[i] = sign_above(dq[i], rest_speed);
    const auto sgf = filtfilt(filter, filtfilt(derivative_filter, sg));
    std::vector<double> at_rest(n);
    for (size_t i = 0; i < n; ++i) at_rest[i] = sg[i] == 0 ? 1.0 : 0.0;
    const auto leak = leakage(kernel, at_rest);
    for (size_t i = 0; i < n; ++i) {
      p.sign[i](j) = sg[i];
      p.filtered_sign[i](j) = sgf[i];
      p.rest_leakage[i](j) = leak[i];
      p.q[i](j) = qf[i];
      p.dq[i](j) = dq[i];
      ddq[i](j) = ddq_j[i];
      p.torque[i](j) = tf[i];
      p.raw_torque[i](j) = tau[i];
    }
  }
  for (int j = 0; j < kJoints; ++j) {
    std::vector<RegressorRow> raw(n);
    auto& filtered = p.regressor[static_cast<size_t>(j)];
    filtered.resize(n);
    for (size_t i = 0; i < n; ++i) raw[i] = regressor_row(j, p.q[i](1), p.dq[i], ddq[i]);
    for (int c = 0; c < RegressorRow::ColsAtCompileTime; ++c) {
      const auto column = filtered_column(filter, raw, c);
      for (size_t i = 0; i < n; ++i) filtered[i](c) = column[i];
    }
  }
  return p;
}

const std::vector<std::string> kFastNames{"alpha_kg_m2", "beta_kg_m2", "delta_kg_m2", "Fv1_N_m_s_per_rad",
                                          "Fv2_N_m_s_per_rad"};

/// The samples a joint's equations took and left out, and why.
struct EquationCount {
  size_t taken = 0, slow = 0, near_rest = 0;
  double rest_reach_s = 0;  ///< the longest reach of a rest over the motions seen (s)
};

/// Whether joint j's equation takes sample i: moving faster than min_speed
/// and far enough from rest. Counts the answer in `count`.
bool in_equation(const Prepared& p, size_t i, int j, const DynamicSettings& s, EquationCount& count) {
  count.rest_reach_s = std::max(count.rest_reach_s, p.rest_reach_s);
  if (sign_above(p.dq[i](j), s.min_speed_rad_per_s) == 0) {
    ++count.slow;
    return false;
  }
  if (!(p.rest_leakage[i](j) < kMaxRestLeakage)) {
    ++count.near_rest;
    return false;
  }
  ++count.taken;
  return true;
}

/// Throws ValidationError naming `field` when a joint's equations are
/// fewer than `needed`, with what left the samples out.
void require_equations(const EquationCount& c, size_t needed, const std::string& field, const DynamicSettings& s) {
  if (c.taken >= needed) return;
  throw ValidationError(
      field, std::to_string(c.taken) + " equations",
      "needs at least " + std::to_string(needed) + ": of the other samples " + std::to_string(c.slow) +
          " are slower than min_speed_rad_per_s = " + format_number(s.min_speed_rad_per_s) + " and " +
          std::to_string(c.near_rest) + " within the filter's reach of a joint at rest (" + format_number(c.rest_reach_s) +
          " s at cutoff_Hz = " + format_number(s.cutoff_Hz) +
          ", where a start or a stop smears the unknown static friction); record longer moves or raise cutoff_Hz");
}

/// The rigid inertial and Coriolis torque of eq. 2 on joint j (N m), from
/// the regressor `rows` (filtered or raw) of a prepared motion.
double inertial_torque(const InertialConstants& c, const std::vector<RegressorRow>& rows, size_t i) {
  return rows[i](0) * c.alpha_kg_m2 + rows[i](1) * c.beta_kg_m2 + rows[i](2) * c.delta_kg_m2;
}

/// Step 3 for joint j, x = (Fs_j, Fv_j):
/// Gamma_j - inertial_j = Fs_j filtered sign(dq_j) + Fv_j dq_j over the
/// low-speed samples faster than min_speed; `inertia` (when given) supplies
/// the inertial torque, else it is neglected. sigma^2 from the unfiltered
/// torque against the unfiltered sign and regressor.
LinearLeastSquares fit_dry_friction(const std::vector<Prepared>& prepared, int j, const DynamicSettings& s,
                                    const InertialConstants* inertia) {
  const auto ju = static_cast<size_t>(j);
  std::vector<Eigen::RowVector2d> w_rows, w_raw_rows;
  std::vector<double> rhs, rhs_raw;
  EquationCount count;
  for (const auto& p : prepared) {
    if (!p.record->low_speed) continue;
    for (size_t i = 0; i < p.q.size(); ++i) {
      if (!in_equation(p, i, j, s, count)) continue;
      const double rigid = inertia ? inertial_torque(*inertia, p.regressor[ju], i) : 0.0;
      w_rows.emplace_back(p.filtered_sign[i](j), p.regressor[ju][i](3 + j));
      w_raw_rows.emplace_back(p.sign[i](j), p.regressor[ju][i](3 + j));
      rhs.push_back(p.torque[i](j) - rigid);
      rhs_raw.push_back(p.raw_torque[i](j) - rigid);
    }
  }
  const std::string n = std::to_string(j + 1);
  require_equations(count, 3, "low_speed motions, joint " + n, s);
  const auto m = static_cast<Eigen::Index>(rhs.size());
  Eigen::MatrixXd w(m, 2), w_raw(m, 2);
  Eigen::VectorXd y(m), y_raw(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto u = static_cast<size_t>(i);
    w.row(i) = w_rows[u];
    w_raw.row(i) = w_raw_rows[u];
    y(i) = rhs[u];
    y_raw(i) = rhs_raw[u];
  }
  auto fit = solve_linear_least_squares(w, y, {"Fs" + n, "Fv" + n}, "low_speed motions, joint " + n);
  use_residuals(fit, y_raw - w_raw * fit.x);
  return fit;
}

/// Step 4: alpha, beta, delta, Fv1, Fv2 from the fast motions with Fs given.
struct FastFit {
  /// The weighted fit: rows of joint j divided by sigma_j, so its
  /// covariance is that of the estimates (sigma^2 of the weighted residuals ~ 1).
  LinearLeastSquares fit;
  Eigen::MatrixXd w;             ///< the regressor (filtered columns), unweighted
  Eigen::VectorXd y;             ///< filtered torque minus Fs times the filtered sign (N m), unweighted
  Eigen::MatrixXd sign_columns;  ///< the filtered sign(dq_j) of each row, column j: y = torque - S Fs
  Eigen::VectorXd weight;        ///< 1 / sigma_j of each row's joint (1 / N m)
  Eigen::VectorXd raw_residuals; ///< unfiltered torque minus the model (N m)
  std::vector<int> joint_of_row;
  InertialConstants inertia;
};

/// 1 / sigma_j per row, sigma_j^2 the mean square of joint j's `residuals`
/// with the n degrees of freedom shared by row count.
Eigen::VectorXd joint_weights(const Eigen::VectorXd& residuals, const std::vector<int>& joint_of_row, Eigen::Index n) {
  std::array<double, kJoints> sum2{}, rows{};
  for (size_t i = 0; i < joint_of_row.size(); ++i) {
    const auto j = static_cast<size_t>(joint_of_row[i]);
    sum2[j] += residuals(static_cast<Eigen::Index>(i)) * residuals(static_cast<Eigen::Index>(i));
    rows[j] += 1;
  }
  const double m = rows[0] + rows[1];
  Eigen::VectorXd weight(residuals.size());
  for (size_t i = 0; i < joint_of_row.size(); ++i) {
    const auto j = static_cast<size_t>(joint_of_row[i]);
    const double dof = rows[j] * (1 - static_cast<double>(n) / m);
    const double sigma2 = sum2[j] / dof;
    weight(static_cast<Eigen::Index>(i)) = sigma2 > 0 ? 1 / std::sqrt(sigma2) : 1.0;
  }
  return weight;
}

FastFit fit_fast_motions(const std::vector<Prepared>& prepared, const Vec2& fs, const DynamicSettings& s) {
  std::vector<RegressorRow> rows;
  std::vector<double> rhs, rhs_raw;
  std::vector<Eigen::RowVector2d> signs;
  FastFit out;
  std::array<EquationCount, kJoints> count;
  for (const auto& p : prepared) {
    if (p.record->low_speed) continue;
    for (size_t i = 0; i < p.q.size(); ++i) {
      for (int j = 0; j < kJoints; ++j) {
        if (!in_equation(p, i, j, s, count[static_cast<size_t>(j)])) continue;
        rows.push_back(p.regressor[static_cast<size_t>(j)][i]);
        rhs.push_back(p.torque[i](j) - fs(j) * p.filtered_sign[i](j));
        rhs_raw.push_back(p.raw_torque[i](j) - fs(j) * p.sign[i](j));
        Eigen::RowVector2d sign = Eigen::RowVector2d::Zero();
        sign(j) = p.filtered_sign[i](j);
        signs.push_back(sign);
        out.joint_of_row.push_back(j);
      }
    }
  }
  // Three per joint: its viscous friction and two of the inertial constants are in no other equation.
  for (int j = 0; j < kJoints; ++j) {
    require_equations(count[static_cast<size_t>(j)], 3, "fast motions, joint " + std::to_string(j + 1), s);
  }
  const auto m = static_cast<Eigen::Index>(rows.size());
  out.w.resize(m, 5);
  out.y.resize(m);
  out.sign_columns.resize(m, 2);
  Eigen::VectorXd y_raw(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto u = static_cast<size_t>(i);
    out.w.row(i) = rows[u];
    out.y(i) = rhs[u];
    y_raw(i) = rhs_raw[u];
    out.sign_columns.row(i) = signs[u];
  }
  // The joints' torques carry different noise (K_j differs, and so does
  // what eq. 2 leaves out): an unweighted fit pools them into one sigma and
  // overstated the sigmas of what joint 2 fixes (delta's z sd 0.58 over 40
  // seeds). So: unweighted, sigma_j from its residuals, then weighted.
  const LinearLeastSquares unweighted = solve_linear_least_squares(out.w, out.y, kFastNames, "fast motions");
  out.weight = joint_weights(y_raw - out.w * unweighted.x, out.joint_of_row, out.w.cols());
  out.fit = solve_linear_least_squares(out.weight.asDiagonal() * out.w, out.weight.asDiagonal() * out.y, kFastNames,
                                       "fast motions");
  out.raw_residuals = y_raw - out.w * out.fit.x;
  use_residuals(out.fit, out.weight.asDiagonal() * out.raw_residuals);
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
  const Eigen::MatrixXd ps =
      fit.normal_inverse * (fast.w.transpose() * fast.weight.cwiseAbs2().asDiagonal() * fast.sign_columns);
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
    const double r = fast.raw_residuals(static_cast<Eigen::Index>(i));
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
    // The model through the same filters as `measured_N_m`: what the fit compared.
    for (size_t i = 0; i < p.q.size(); ++i) {
      Vec2 model;
      for (int j = 0; j < kJoints; ++j) {
        model(j) = p.regressor[static_cast<size_t>(j)][i] * fit.x + out.dry_friction_N_m(j) * p.filtered_sign[i](j);
      }
      t.model_N_m.push_back(model);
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
