// Joint stiffness and damping from a modal analysis (paper sections 2.4.1
// and 2.4.3): natural frequencies measured at several q2 (Table 1) and the
// modal damping ratios of one configuration.
//
//  1. k1, k2 by non-linear least squares on eq. 4 over every measured
//     frequency, unweighted residuals in Hz: min sum_rows sum_i
//     (f_i(q2; k) - f_i,measured)^2 (a sum in Hz^2; the residuals are
//     frequencies, not squared frequencies). That is the maximum-likelihood
//     fit when each frequency has the same Gaussian error in Hz, as a modal
//     test's frequency resolution gives (and the generator's 0.05 Hz); a fit
//     on w^2 = eigenvalues would weight each error by 2 f, so the second
//     mode (4 times the first here) would count 16 times more.
//     f_i from det(K - A(q2) w^2) = 0 and A from the given inertial
//     constants. Every local minimum of a coarse logarithmic grid is a start
//     (the problem has several, e.g. with the two modes' roles swapped),
//     each refined by Levenberg-Marquardt (Eigen's NonLinearOptimization,
//     as the circle fit) in ln k, with the analytic Jacobian d(w_i^2)/dk_j =
//     v_ij^2 for A-normalised mode shapes v_i; the lowest is the answer. A
//     second minimum within kAmbiguityCostSigmas2 sigma^2 of it, or a
//     condition number above kMaxConditionNumber, is a warning.
//  2. c_j = 2 zeta_j sqrt(k_j a_jj) at the first row that has both damping
//     ratios, a_jj the diagonal of A(q2) there (the paper uses the extended
//     arm, q2 = 0).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "flextune/dynamics.hpp"
#include "flextune/identification/least_squares.hpp"
#include "flextune/robot.hpp"

namespace flextune::identification {

/// A fitted configuration: measured and model frequencies.
struct ModalFitRow {
  double q2_rad = 0;
  std::array<double, 2> measured_Hz{};
  std::array<double, 2> fitted_Hz{};
};

struct ModalIdentification {
  Estimate k1, k2;            ///< joint stiffness (N m/rad)
  std::vector<ModalFitRow> rows;
  ResidualStatistics residual_Hz;  ///< fitted - measured over every frequency (Hz)
  /// Damping from the ratios; empty when no row has both ratios.
  std::optional<Estimate> c1, c2;  ///< (N m s/rad); sigma propagated from k's only
  std::optional<double> damping_q2_rad;  ///< the configuration the damping was taken at (rad)
  std::array<double, 2> damping_inertia_kg_m2{};  ///< a11, a22 there (kg m^2)
  int evaluations = 0;
  /// Of the Jacobian d f / d ln k at the answer (ratio of its singular values).
  double condition_number = 0;
  /// Ill-conditioned or ambiguous fits, in words (empty when neither).
  std::vector<std::string> warnings;
};

/// Configurations must differ in cos q2 (eq. 4's A depends on q2 only
/// through it) by at least this much between some two rows: measured on the
/// paper's robot with 0.05 Hz of frequency noise (docs/identification.md).
inline constexpr double kMinConfigurationSeparation = 0.1;
/// Above this condition number of d f / d ln k the fit is reported ill-conditioned.
inline constexpr double kMaxConditionNumber = 100;
/// An alternative minimum whose sum of squares exceeds the answer's by at
/// most this many sigma^2 makes the answer ambiguous (9: 3 sigma).
inline constexpr double kAmbiguityCostSigmas2 = 9;

/// Fits k (and c when ratios are given). At least 2 rows (4 frequencies for
/// 2 unknowns and their deviations) at configurations kMinConfigurationSeparation
/// apart. Throws ValidationError naming "modes" or "modes[i]".
ModalIdentification identify_modal(const std::vector<MeasuredModes>& modes, const InertialConstants& inertia);

/// The base robot with k, c (when identified) and the measured modes replaced.
RobotParameters robot_with_modal_parameters(const RobotParameters& base, const ModalIdentification& modal,
                                            const std::vector<MeasuredModes>& modes, std::vector<std::string>& notes);

}  // namespace flextune::identification
