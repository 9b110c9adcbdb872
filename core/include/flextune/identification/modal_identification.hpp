// Joint stiffness and damping from a modal analysis (paper sections 2.4.1
// and 2.4.3): natural frequencies measured at several q2 (Table 1) and the
// modal damping ratios of one configuration.
//
//  1. k1, k2 by non-linear least squares on eq. 4 over every measured
//     frequency: min sum_rows sum_i (f_i(q2; k) - f_i,measured)^2 (Hz^2),
//     with f_i from det(K - A(q2) w^2) = 0 and A from the given inertial
//     constants. A coarse logarithmic grid gives the start (the problem has
//     several local minima, e.g. with the two modes' roles swapped), then
//     Levenberg-Marquardt (Eigen's NonLinearOptimization, as the circle fit)
//     in ln k, with the analytic Jacobian d(w_i^2)/dk_j = v_ij^2 for
//     A-normalised mode shapes v_i.
//  2. c_j = 2 zeta_j sqrt(k_j a_jj) at the first row that has both damping
//     ratios, a_jj the diagonal of A(q2) there (the paper uses the extended
//     arm, q2 = 0).
#pragma once

#include <array>
#include <optional>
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
};

/// Fits k (and c when ratios are given). At least 2 rows (4 frequencies for
/// 2 unknowns and their deviations). Throws ValidationError naming "modes[i]".
ModalIdentification identify_modal(const std::vector<MeasuredModes>& modes, const InertialConstants& inertia);

/// The base robot with k, c (when identified) and the measured modes replaced.
RobotParameters robot_with_modal_parameters(const RobotParameters& base, const ModalIdentification& modal,
                                            const std::vector<MeasuredModes>& modes, std::vector<std::string>& notes);

}  // namespace flextune::identification
