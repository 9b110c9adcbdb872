// Synthetic identification data with stated noise, for the round-trip tests
// and the example files of docs/identification/:
//  - geometric: static tool positions from eq. 1 in a tilted, shifted tracker
//    frame, each coordinate with Gaussian noise (a Leica AT901 class tracker:
//    15 um by default);
//  - dynamic: moves run by the simulator (flexible-joint plant of eq. 3 with
//    dry friction, feedforward + PD at the paper's gains, continuous control);
//    the logged motor angle q is quantised to the encoder resolution and the
//    current is torque / K plus Gaussian noise;
//  - modal: eq. 4's frequencies at the given q2 plus Gaussian noise, and the
//    damping ratios the robot's joint damping gives through c = 2 zeta sqrt(k a)
//    (eq. 4 has no damping, so a simulated modal test would add nothing here).
// Every generator is deterministic for a given seed (std::mt19937_64).
#pragma once

#include <cstdint>
#include <vector>

#include "flextune/identification/dynamic_identification.hpp"
#include "flextune/identification/geometric_identification.hpp"
#include "flextune/robot.hpp"

namespace flextune::identification {

struct GeometricGeneratorSettings {
  Vec2 lengths_m{0.324489, 0.275019};  ///< true L1, L2 (m): the paper's identified values
  double tracker_noise_m = 15e-6;      ///< standard deviation of each coordinate (m)
  std::uint64_t seed = 1;
  /// The robot base in the tracker frame: origin (m), and a rotation given
  /// as a turn about z then a tilt about x (rad), so the plane is not a
  /// coordinate plane.
  Vec3 base_origin_m{2.1, -0.7, 0.45};
  double base_turn_rad = 2.0;
  double base_tilt_rad = 0.05;
  double tool_height_m = 0.18;  ///< height of the target above the base frame (m)
  // The paper's motions: 20 points over ~45 deg of q1, 14 over ~40 deg of q2, 5 validation points.
  int q1_points = 20;
  double q1_from_rad = -0.35, q1_to_rad = 0.4363;  ///< 45 deg
  double q2_fixed_rad = 1.0;
  int q2_points = 14;
  double q2_from_rad = 0.2, q2_to_rad = 0.8981;  ///< 40 deg
  double q1_fixed_rad = 0.3;
  /// q2 drifting during the q1 circle, linearly from q2_fixed_rad to
  /// q2_fixed_rad + this (rad): a joint that did not hold. 0 by default.
  double q2_drift_rad = 0;
  int validation_points = 5;  ///< uniform in q1 in [-1.5, 1.5], q2 in [-2, 2] rad
};

GeometricMeasurements generate_geometric(const GeometricGeneratorSettings& settings);

struct DynamicGeneratorSettings {
  RobotParameters robot;  ///< the truth (validated)
  Vec2 torque_constant_N_m_per_A{5.0, 2.5};  ///< K_j of eq. 5 (N m/A)
  double current_noise_A = 0.01;             ///< standard deviation of each current sample (A)
  double encoder_resolution_rad = 2 * 3.14159265358979323846 / 1048576.0;  ///< 2^-20 rev
  double sample_period_s = 1e-3;             ///< logging period (s)
  std::uint64_t seed = 1;
};

/// Eight motions: q1 alone and q2 alone, both ways, slowly (4 s each), then
/// the same at the robot's limits, then both joints together both ways.
DynamicMeasurements generate_dynamic(const DynamicGeneratorSettings& settings);

/// Eq. 2 itself (rigid arm, Coulomb + viscous friction) evaluated along
/// prescribed rest-to-rest moves: no simulator, no flexibility, no controller, so
/// the logged data differ from eq. 2 only by the stated noise and the
/// encoder's quantisation. For the statistical round trip (many seeds in
/// seconds) and for motions that reverse at low speed, which the simulated
/// moves of generate_dynamic (rest to rest, one way) never do.
struct RigidDynamicGeneratorSettings {
  InertialConstants inertia{1.435051, 0.453392, 0.526381};  ///< true alpha, beta, delta (kg m^2): the paper's robot
  Vec2 dry_friction_N_m{2.73, 3.61};           ///< true Fs (N m)
  Vec2 viscous_friction_N_m_s{23.12, 8.915};   ///< true Fv (N m s/rad)
  Vec2 torque_constant_N_m_per_A{5.0, 2.5};    ///< K_j of eq. 5 (N m/A)
  double current_noise_A = 0.01;               ///< standard deviation of each current sample (A)
  double encoder_resolution_rad = 2 * 3.14159265358979323846 / 1048576.0;  ///< 2^-20 rev
  double sample_period_s = 2e-3;               ///< logging period (s)
  double low_speed_duration_s = 8;             ///< each low-speed move (s)
  double fast_duration_s = 4;                  ///< each fast move (s)
  std::uint64_t seed = 1;
};

/// Four motions, each from rest to rest (zero speed, acceleration and jerk
/// at both ends) with 0.3 s at rest before and after: joint 1 alone then
/// joint 2 alone, two cycles of 0.3 (1 - cos)^2 / 4 rad (peak speed
/// 0.31 rad/s for 8 s, three reversals), the other joint at rest; then two
/// fast motions of both joints together, sums of such terms of 1 to 3
/// cycles (speeds up to about 2 rad/s). The torque's sign(dq) is that of
/// the exact speed (0 at rest).
DynamicMeasurements generate_dynamic_rigid(const RigidDynamicGeneratorSettings& settings);

struct ModalGeneratorSettings {
  RobotParameters robot;                      ///< the truth
  std::vector<double> q2_rad{0.0, 0.7853981633974483, 1.5707963267948966};  ///< Table 1's configurations
  double frequency_noise_Hz = 0.05;           ///< standard deviation of each frequency (Hz)
  std::uint64_t seed = 1;
};

/// Rows at every q2; damping ratios on the first row only (as Table 1).
std::vector<MeasuredModes> generate_modal(const ModalGeneratorSettings& settings);

}  // namespace flextune::identification
