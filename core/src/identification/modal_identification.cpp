#include "flextune/identification/modal_identification.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <limits>

#include <unsupported/Eigen/NonLinearOptimization>

#include "flextune/errors.hpp"
#include "flextune/modal.hpp"

namespace flextune::identification {
namespace {

/// Residuals f_model - f_measured (Hz) in x = (ln k1, ln k2).
struct FrequencyResiduals {
  const std::vector<MeasuredModes>* modes;
  InertialConstants inertia;

  [[nodiscard]] Eigen::Index values() const { return static_cast<Eigen::Index>(2 * modes->size()); }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    const Vec2 k(std::exp(x(0)), std::exp(x(1)));
    for (size_t r = 0; r < modes->size(); ++r) {
      const ModalResult m = natural_frequencies(inertia, k, (*modes)[r].q2_rad);
      for (size_t i = 0; i < 2; ++i) {
        f(static_cast<Eigen::Index>(2 * r + i)) = m.frequencies_Hz[i] - (*modes)[r].frequencies_Hz[i];
      }
    }
    return 0;
  }

  /// d f_i / d ln k_j = k_j v_ij^2 / (4 pi sqrt(lambda_i)), lambda = w^2, v A-normalised.
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& j) const {
    const Vec2 k(std::exp(x(0)), std::exp(x(1)));
    for (size_t r = 0; r < modes->size(); ++r) {
      const Mat2 a = mass_matrix(inertia, (*modes)[r].q2_rad);
      Eigen::GeneralizedSelfAdjointEigenSolver<Mat2> solver(Mat2(k.asDiagonal()), a);
      for (int i = 0; i < 2; ++i) {
        const double lambda = std::max(solver.eigenvalues()(i), 1e-300);
        const Vec2 v = solver.eigenvectors().col(i);  // Eigen normalises v' A v = 1
        for (int jj = 0; jj < 2; ++jj) {
          j(static_cast<Eigen::Index>(2 * r) + i, jj) = k(jj) * v(jj) * v(jj) / (4 * kPi * std::sqrt(lambda));
        }
      }
    }
    return 0;
  }
};

}  // namespace

namespace {

/// The configurations as eq. 4 sees them: cos q2 of each row (A depends on
/// q2 only through it, so q2 and -q2 are one configuration).
std::vector<double> configuration_cosines(const std::vector<MeasuredModes>& modes) {
  std::vector<double> c;
  for (const auto& m : modes) c.push_back(std::cos(m.q2_rad));
  return c;
}

}  // namespace

ModalIdentification identify_modal(const std::vector<MeasuredModes>& modes, const InertialConstants& inertia) {
  IssueCollector issues;
  if (modes.size() < 2) {
    issues.add("modes", std::to_string(modes.size()) + " rows",
               "needs at least 2 configurations (4 frequencies for 2 stiffnesses and their deviations)");
  }
  for (size_t r = 0; r < modes.size(); ++r) {
    const std::string p = "modes[" + std::to_string(r) + "].";
    issues.check_range(p + "q2_deg", modes[r].q2_rad / kDegToRad, -360, 360);
    issues.check_range(p + "f1_Hz", modes[r].frequencies_Hz[0], 0.0, 1e5, false, true);
    issues.check_range(p + "f2_Hz", modes[r].frequencies_Hz[1], 0.0, 1e5, false, true);
    if (std::isfinite(modes[r].frequencies_Hz[0]) && std::isfinite(modes[r].frequencies_Hz[1]) &&
        !(modes[r].frequencies_Hz[1] > modes[r].frequencies_Hz[0])) {
      issues.add(p + "f2_Hz", modes[r].frequencies_Hz[1],
                 "must be > f1_Hz = " + format_number(modes[r].frequencies_Hz[0]) + " (modes in ascending order)");
    }
    for (size_t i = 0; i < 2; ++i) {
      if (!std::isnan(modes[r].damping_ratios[i])) {
        issues.check_range(p + "zeta" + std::to_string(i + 1), modes[r].damping_ratios[i], 0.0, 1.0);
      }
    }
  }
  if (modes.size() >= 2) {
    // One configuration's two frequencies are met by two stiffness pairs
    // (the modes' roles traded); only a second, different A(q2) tells them apart.
    const auto c = configuration_cosines(modes);
    const auto [lo, hi] = std::minmax_element(c.begin(), c.end());
    if (std::isfinite(*lo) && std::isfinite(*hi) && !(*hi - *lo >= kMinConfigurationSeparation)) {
      const auto q2_deg = [&](auto row) {
        return format_number(modes[static_cast<size_t>(row - c.begin())].q2_rad / kDegToRad);
      };
      issues.add("modes", std::to_string(modes.size()) + " rows with cos q2 from " + format_number(*lo) + " (q2 = " +
                              q2_deg(lo) + " deg) to " + format_number(*hi) + " (q2 = " + q2_deg(hi) + " deg)",
                 "needs 2 configurations whose cos q2 differ by at least " + format_number(kMinConfigurationSeparation) +
                     " (e.g. q2 = 0 and " + format_number(std::acos(1 - kMinConfigurationSeparation) / kDegToRad) +
                     " deg): at one configuration two stiffness pairs give the same frequencies");
    }
  }
  issues.throw_if_any();

  FrequencyResiduals residuals{&modes, inertia};
  Eigen::VectorXd f(residuals.values());
  // Starts: every local minimum of a grid over 10 .. 1e9 N m/rad per joint,
  // 8 points a decade; each refined by Levenberg-Marquardt. The best is the
  // answer; another nearly as good makes the answer ambiguous (a warning).
  constexpr int kGrid = 65;
  const auto grid_x = [](int a, int b) {
    Eigen::VectorXd x(2);
    x << std::log(10.0) * (1 + a / 8.0), std::log(10.0) * (1 + b / 8.0);
    return x;
  };
  std::vector<double> cost(kGrid * kGrid);
  for (int a = 0; a < kGrid; ++a) {
    for (int b = 0; b < kGrid; ++b) {
      residuals(grid_x(a, b), f);
      cost[static_cast<size_t>(a * kGrid + b)] = f.allFinite() ? f.squaredNorm() : std::numeric_limits<double>::infinity();
    }
  }
  struct Minimum {
    Eigen::VectorXd x;
    double cost;
    int evaluations;
  };
  std::vector<Minimum> minima;
  for (int a = 0; a < kGrid; ++a) {
    for (int b = 0; b < kGrid; ++b) {
      const double here = cost[static_cast<size_t>(a * kGrid + b)];
      if (!std::isfinite(here)) continue;
      bool lowest = true;
      for (int da = -1; da <= 1 && lowest; ++da) {
        for (int db = -1; db <= 1; ++db) {
          const int na = a + da, nb = b + db;
          if ((da == 0 && db == 0) || na < 0 || nb < 0 || na >= kGrid || nb >= kGrid) continue;
          if (cost[static_cast<size_t>(na * kGrid + nb)] < here) {
            lowest = false;
            break;
          }
        }
      }
      if (!lowest) continue;
      Eigen::LevenbergMarquardt<FrequencyResiduals> lm(residuals);
      lm.parameters.xtol = 1e-14;
      lm.parameters.ftol = 1e-14;
      lm.parameters.maxfev = 2000;
      Eigen::VectorXd x = grid_x(a, b);
      lm.minimize(x);
      if (!x.allFinite()) continue;
      residuals(x, f);
      if (!f.allFinite()) continue;
      // The same minimum reached from two grid points: keep one (1e-4 in ln k is 0.01 % of k).
      bool seen = false;
      for (const auto& m : minima) seen = seen || (m.x - x).cwiseAbs().maxCoeff() < 1e-4;
      if (!seen) minima.push_back({x, f.squaredNorm(), static_cast<int>(lm.nfev)});
    }
  }
  if (minima.empty()) throw ValidationError("modes", std::to_string(modes.size()) + " rows", "the stiffness fit failed");
  std::sort(minima.begin(), minima.end(), [](const Minimum& l, const Minimum& r) { return l.cost < r.cost; });
  const Eigen::VectorXd x = minima.front().x;

  ModalIdentification out;
  for (const auto& m : minima) out.evaluations += m.evaluations;
  residuals(x, f);
  Eigen::MatrixXd jac(residuals.values(), 2);
  residuals.df(x, jac);
  const Vec2 k(std::exp(x(0)), std::exp(x(1)));
  // Covariance in ln k, then sigma_k = k sigma_ln k (first order).
  const double best_cost = f.squaredNorm();
  const Eigen::MatrixXd cov = covariance_from_jacobian(jac, best_cost);
  out.k1 = {"k1_N_m_per_rad", k(0), k(0) * std::sqrt(std::max(0.0, cov(0, 0)))};
  out.k2 = {"k2_N_m_per_rad", k(1), k(1) * std::sqrt(std::max(0.0, cov(1, 1)))};
  // J's columns are d f / d ln k (Hz per relative change of k): already on one scale.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jac);
  out.condition_number = svd.singularValues()(0) / std::max(svd.singularValues()(1), 1e-300);
  if (out.condition_number > kMaxConditionNumber) {
    out.warnings.push_back("the fit is ill-conditioned (condition number " + format_number(out.condition_number) +
                           ", above " + format_number(kMaxConditionNumber) +
                           "): the configurations hardly separate k1 from k2, so a small error in a frequency "
                           "moves them far; measure at q2 further apart (0 and 90 deg)");
  }
  // sigma^2 = best cost / (m - n), as for the covariance; an alternative
  // minimum within 9 sigma^2 of the best cost (3 sigma on one parameter) is
  // one the data cannot tell from the answer.
  const double dof = static_cast<double>(f.size() - 2);
  const double sigma2 = dof > 0 ? best_cost / dof : 0.0;
  for (size_t i = 1; i < minima.size(); ++i) {
    if (minima[i].cost - best_cost <= kAmbiguityCostSigmas2 * sigma2) {
      const Vec2 k_alt(std::exp(minima[i].x(0)), std::exp(minima[i].x(1)));
      out.warnings.push_back("the data have two answers: k1 = " + format_number(k_alt(0)) + ", k2 = " +
                             format_number(k_alt(1)) + " N m/rad fits them nearly as well (sum of squares " +
                             format_number(minima[i].cost) + " against " + format_number(best_cost) +
                             " Hz^2 for the answer); measure at q2 further apart (0 and 90 deg)");
    }
  }
  std::vector<double> r;
  for (size_t row = 0; row < modes.size(); ++row) {
    ModalFitRow fr;
    fr.q2_rad = modes[row].q2_rad;
    fr.measured_Hz = modes[row].frequencies_Hz;
    fr.fitted_Hz = natural_frequencies(inertia, k, modes[row].q2_rad).frequencies_Hz;
    for (size_t i = 0; i < 2; ++i) r.push_back(fr.fitted_Hz[i] - fr.measured_Hz[i]);
    out.rows.push_back(fr);
  }
  out.residual_Hz = residual_statistics(r);

  for (const auto& mode : modes) {
    if (std::isnan(mode.damping_ratios[0]) || std::isnan(mode.damping_ratios[1])) continue;
    const Mat2 a = mass_matrix(inertia, mode.q2_rad);
    out.damping_q2_rad = mode.q2_rad;
    out.damping_inertia_kg_m2 = {a(0, 0), a(1, 1)};
    // c = 2 zeta sqrt(k a): dc/dk = c / (2 k), so sigma_c = c sigma_k / (2 k).
    const double c1 = damping_from_ratio(mode.damping_ratios[0], k(0), a(0, 0));
    const double c2 = damping_from_ratio(mode.damping_ratios[1], k(1), a(1, 1));
    out.c1 = Estimate{"c1_N_m_s_per_rad", c1, c1 * out.k1.sigma / (2 * k(0))};
    out.c2 = Estimate{"c2_N_m_s_per_rad", c2, c2 * out.k2.sigma / (2 * k(1))};
    break;
  }
  return out;
}

RobotParameters robot_with_modal_parameters(const RobotParameters& base, const ModalIdentification& modal,
                                            const std::vector<MeasuredModes>& modes, std::vector<std::string>& notes) {
  RobotParameters r = base;
  r.joints[0].stiffness_N_m_per_rad = modal.k1.value;
  r.joints[1].stiffness_N_m_per_rad = modal.k2.value;
  if (modal.c1 && modal.c2) {
    r.joints[0].damping_N_m_s_per_rad = modal.c1->value;
    r.joints[1].damping_N_m_s_per_rad = modal.c2->value;
    notes.push_back("identified: k1, k2 (eq. 4 fit), c1, c2 (c = 2 zeta sqrt(k a_jj) at q2 = " +
                    format_number(*modal.damping_q2_rad / kDegToRad) + " deg)");
  } else {
    notes.push_back("identified: k1, k2 (eq. 4 fit); no row has both damping ratios, so c1, c2 are kept from the base robot");
  }
  notes.push_back("kept from the base robot: lengths, masses, centres of mass, inertias (they give A(q2) in eq. 4), "
                  "friction, limits; measured_modes replaced by the data");
  r.measured_modes = modes;
  return r;
}

}  // namespace flextune::identification
