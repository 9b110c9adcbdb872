// Dynamic identification (paper section 2.4.2): the base parameters of the
// rigid model, eq. 2, from encoder angles and motor currents logged along
// moves.
//
//  1. torque from current, eq. 5: Gamma_j = K_j v_j (K_j = R_j g_j K_T, N m/A);
//  2. per motion, the angles through a zero-phase Butterworth low-pass at
//     four times the cut-off (at most 0.45 fs), speeds and accelerations by
//     central differences, eq. 2's regressor columns from those; then the
//     columns and the torques through the cut-off filter alike (parallel
//     filtering: eq. 2 is non-linear in q2 and dq, so filtering the angles
//     alone leaves the torque's harmonics attenuated and the regressor's not);
//  3. dry friction from the low-speed motions, joint by joint:
//     Gamma_j = Fs_j F(sign(dq_j)) + Fv_j dq_j, with F(sign) the sign passed
//     through the same filters as the torque (the filtered torque holds the
//     filtered Coulomb step: against the plain sign, Fs came back biased
//     wherever a motion reverses);
//  4. the remaining parameters by least squares on eq. 2's regressor form
//     over the fast motions, with Fs known, weighted by joint (rows of joint
//     j divided by the sigma_j of an unweighted fit's residuals):
//       Gamma_1 - Fs1 F(sign(dq1)) = alpha ddq1 + beta (cos q2 (2 ddq1 + ddq2)
//                                 - sin q2 (2 dq1 dq2 + dq2^2)) + delta ddq2 + Fv1 dq1
//       Gamma_2 - Fs2 F(sign(dq2)) = beta (cos q2 ddq1 + sin q2 dq1^2)
//                                 + delta (ddq1 + ddq2) + Fv2 dq2
//     (alpha, beta, delta as in dynamics.hpp: the Lagrange model has 3
//     inertial base parameters, not the 6 of m1 m2 Lc1 Lc2 I1 I2);
//  5. steps 3 and 4 once more, step 3 with step 4's inertial torque taken
//     off the low-speed torques: step 3 neglects it, which biases nothing on
//     symmetric moves but filled its residuals (sigma_Fs 7 to 8 times too large).
// The fits use the filtered torques, but sigma^2 = ||r||^2 / (m - n) takes
// the residuals of the unfiltered torques (against the unfiltered sign):
// the filter narrows the noise's band, so filtered residuals are correlated
// over ~fs / (2 fc) samples and would understate the scatter of the
// estimates several times over (a smooth regressor passes the filter, so
// W' (filtered noise) ~ W' (noise)). Torque content above the cut-off that
// eq. 2 cannot follow (a step in acceleration, a joint's mode) counts as
// noise there, so sigma is then on the safe side. The step-4 covariance adds
// the error of the Fs it holds fixed: cov = sigma^2 (W'D^2W)^-1 + P S cov(Fs)
// S' P' with P = (W'D^2W)^-1 W'D^2, D the joint weights, S the F(sign) columns.
// Samples near a rest are left out too: where a joint starts or stops its
// estimated speed is below rest_speed while the true friction is +-Fs or
// anything below, and the filters smear that unknown torque over their
// impulse response (2.47 s / cutoff_Hz at order 4); a sample is taken when
// the samples at rest weigh less than 1e-3 in its filtered value.
// Samples where a joint moves slower than `min_speed_rad_per_s` are left out
// of that joint's equation: there sign(dq) is undefined and the friction is
// static (any torque below Fs).
#pragma once

#include <string>
#include <vector>

#include "flextune/dynamics.hpp"
#include "flextune/identification/least_squares.hpp"
#include "flextune/robot.hpp"

namespace flextune::identification {

/// One logged move, uniformly sampled.
struct MotionRecord {
  int id = 0;              ///< the motion's number in the log
  bool low_speed = false;  ///< a low-speed motion (dry friction) or a fast one (the rest)
  std::vector<double> t_s;         ///< sample times (s), uniform
  std::vector<Vec2> q_rad;         ///< encoder angles (rad)
  std::vector<Vec2> current_A;     ///< motor currents (A)
  /// The file line of each sample (1-based), when read from a file: errors
  /// about a sample then name its line. Empty otherwise.
  std::vector<size_t> line;
};

struct DynamicMeasurements {
  Vec2 torque_constant_N_m_per_A = Vec2::Ones();  ///< K_j of eq. 5 (N m/A)
  std::vector<MotionRecord> motions;
};

struct DynamicSettings {
  int filter_order = 4;             ///< Butterworth order (2, 4, 6, 8)
  double cutoff_Hz = 10;            ///< cut-off: above the moves' content, below the 20 Hz first mode (Hz)
  double min_speed_rad_per_s = 0.05;  ///< slower samples are left out of a joint's equation (rad/s)
  /// Below this speed a joint is at rest for the Coulomb column: sign 0
  /// before filtering (rad/s). At rest the friction is static, not +-Fs,
  /// and the estimated speed is encoder and filter noise whose sign is
  /// random: on docs/identification/dynamic.csv, whose moves start and end
  /// at rest, the filtered residual's sd is 0.084 N m with 0, 0.061 with
  /// 1e-3. Larger values cut into real motion: 3e-3 biases Fs by -0.024 %,
  /// 1e-2 by -0.16 % on generate_dynamic_rigid's reversing moves (1e-3:
  /// -0.0006 %). In [0, 100]; min_speed_rad_per_s caps it.
  double rest_speed_rad_per_s = 1e-3;
};

/// Filtered signals and torques of one motion, for the plots.
struct TorqueTrace {
  int motion = 0;
  bool low_speed = false;
  std::vector<double> t_s;
  std::vector<Vec2> measured_N_m;   ///< K v, filtered (N m)
  std::vector<Vec2> raw_N_m;        ///< K v, unfiltered (N m)
  std::vector<Vec2> model_N_m;      ///< eq. 2 with the identified parameters (N m)
  std::vector<Vec2> dq_rad_per_s;   ///< estimated speed (rad/s)
};

struct DynamicIdentification {
  InertialConstants inertia;
  Vec2 dry_friction_N_m = Vec2::Zero();
  Vec2 viscous_friction_N_m_s = Vec2::Zero();
  /// Step 3 (second pass) per joint: Fs_j and the low-speed Fv_j (reported, not used).
  std::vector<Estimate> dry_friction_estimates;
  /// Step 4 (second pass): alpha_kg_m2, beta_kg_m2, delta_kg_m2, Fv1_N_m_s_per_rad,
  /// Fv2_N_m_s_per_rad; sigma includes Fs's error.
  std::vector<Estimate> estimates;
  double condition_number = 0;   ///< of the step-4 regressor with unit-norm columns
  size_t equations = 0;          ///< rows of the step-4 regressor
  /// Torque residuals Gamma_measured - Gamma_model over the step-4 equations,
  /// with the unfiltered measured torque (N m): joint 1, joint 2, both.
  ResidualStatistics residual_joint1, residual_joint2, residual;
  /// The same over both joints with the filtered torque the fit used (N m).
  ResidualStatistics filtered_residual;
  std::vector<TorqueTrace> traces;
};

/// Throws ValidationError naming the motion and the sample when the data
/// are unusable (too short, non-uniform, no low-speed motion of a joint, no
/// excitation of a parameter).
DynamicIdentification identify_dynamics(const DynamicMeasurements& measurements, const DynamicSettings& settings = {});

/// Eq. 2 torque for the base parameters (N m); sign(dq) is 0 below `min_speed`.
Vec2 rigid_model_torque(const InertialConstants& c, const Vec2& dry_N_m, const Vec2& viscous_N_m_s, const Vec2& q,
                        const Vec2& dq, const Vec2& ddq, double min_speed_rad_per_s);

/// A robot whose alpha, beta, delta, Fs, Fv are the identified ones. Only
/// those enter FlexTune's dynamics, but the robot file stores the physical
/// parameters: m1, Lc1, m2 and the lengths are kept from `base`; Lc2 = beta /
/// (m2 L1), I2 = delta - m2 Lc2^2, I1 = alpha - m1 Lc1^2 - m2 L1^2 - delta.
/// Each choice is described in `notes`. Throws ValidationError when the
/// identified constants cannot be met with positive inertias.
RobotParameters robot_with_base_parameters(const RobotParameters& base, const InertialConstants& c,
                                           const Vec2& dry_N_m, const Vec2& viscous_N_m_s,
                                           std::vector<std::string>& notes);

}  // namespace flextune::identification
