// The flexible-joint plant (Spong model, paper eq. 3), with motor inertia Jm,
// for any arm (ArmModel) of n joints:
//
//   link : A(qe) ddqe + c(qe, dqe) + g(qe) = K (q - qe) + Xi (dq - dqe)
//   motor: Jm ddq = Gm - K (q - qe) - Xi (dq - dqe) - Fv dq - Fs sign(dq)
//
// q is the motor angle after reduction (what the encoders see), qe the link
// angle (what moves the tool). Two orders:
//  - Jm > 0 on every joint: 4n states [qe, dqe, q, dq]; dry friction uses
//    sign(v) ~ tanh(v / v_s) with a documented velocity scale v_s.
//  - Jm = 0 on every joint: 3n states [qe, dqe, q]; the motor speed is
//    algebraic, dq = dz(r, Fs) / (xi + Fv) with r = Gm - k (q - qe) + xi dqe,
//    dz(r, F) = 0 if |r| <= F else r - F sign(r): Coulomb friction becomes an
//    exact dead zone, with no regularisation.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "flextune/arm_model.hpp"
#include "flextune/controller.hpp"
#include "flextune/dynamics.hpp"
#include "flextune/errors.hpp"
#include "flextune/robot.hpp"

namespace flextune {

struct PlantSettings {
  /// Jm per joint (kg m^2); 0 on every joint or > 0 on every joint. The
  /// default is the scenario's two joints at 0; an n-joint plant takes n.
  JointVector motor_inertia_kg_m2 = JointVector::Zero(kJoints);
  /// v_s in tanh(v / v_s) for the dry friction of the full-order plant (rad/s).
  double dry_friction_velocity_scale_rad_per_s = 1e-4;
  /// false: the robot's Coulomb friction Fs is set to zero, in the plant and
  /// in every law's model alike (a modelling choice of the reproduction study).
  bool dry_friction = true;
};

/// Jm's size (one per joint), range and order rule (zero on every joint or
/// positive on every joint), and v_s's range, as issues at "plant.*": what
/// the plant's constructor and validate_scenario both check.
void check_plant_settings(IssueCollector& issues, const PlantSettings& settings, int joints);

/// What each joint's transmission and motor add to the rigid links, one
/// entry per joint, motor side after reduction.
struct JointDrives {
  JointVector stiffness_N_m_per_rad;           ///< k, > 0
  JointVector damping_N_m_s_per_rad;           ///< xi, > 0
  JointVector dry_friction_N_m;                ///< Fs, >= 0
  JointVector viscous_friction_N_m_s_per_rad;  ///< Fv, >= 0
};

/// The drives of a robot file's joints.
JointDrives joint_drives(const RobotModel& robot);

/// Named views into the plant state vector, one entry per joint each.
struct PlantState {
  JointVector qe;   ///< link angle (rad)
  JointVector dqe;  ///< link speed (rad/s)
  JointVector q;    ///< motor angle (rad)
  JointVector dq;   ///< motor speed (rad/s); algebraic when Jm = 0
};

class FlexibleJointPlant {
 public:
  /// The robot file's arm (make_arm: the closed forms for two joints) and drives.
  FlexibleJointPlant(const RobotModel& robot, PlantSettings settings);
  /// Any arm. `drives` and `settings.motor_inertia_kg_m2` have one entry per
  /// joint; throws ValidationError naming the field ("drives.stiffness_N_m_per_rad[2]", ...).
  FlexibleJointPlant(std::shared_ptr<const ArmModel> arm, JointDrives drives, PlantSettings settings);

  [[nodiscard]] int joint_count() const { return n_; }
  /// 4n for Jm > 0, 3n for Jm = 0.
  [[nodiscard]] int state_size() const { return (reduced_ ? 3 : 4) * n_; }
  [[nodiscard]] bool reduced_order() const { return reduced_; }
  [[nodiscard]] const PlantSettings& settings() const { return settings_; }
  [[nodiscard]] const ArmModel& arm() const { return *arm_; }
  [[nodiscard]] const JointDrives& drives() const { return drives_; }

  /// Packs / unpacks the state vector. For Jm = 0 `unpack` leaves dq at zero:
  /// use `motor_speed` with the applied torque.
  void pack(const PlantState& s, std::span<double> y) const;
  [[nodiscard]] PlantState unpack(std::span<const double> y) const;

  /// Motor speed for Jm = 0 given the state and the motor torque (dead zone).
  [[nodiscard]] JointVector motor_speed(std::span<const double> y, const JointVector& torque_N_m) const;

  /// The full state at rest with the links at q: each motor ahead of its
  /// link by the deflection that holds it against gravity, K^-1 g(q) (none
  /// for an arm whose axes are vertical).
  [[nodiscard]] PlantState at_rest(const JointVector& q_rad) const;

  /// dy/dt for motor torque Gm (N m).
  void derivative(std::span<const double> y, const JointVector& torque_N_m, std::span<double> dydt) const;

  /// d(dy/dt)/dy for constant Gm, row-major into `jacobian` (n x n).
  void jacobian(std::span<const double> y, const JointVector& torque_N_m, std::span<double> jacobian) const;

  /// Reduced order only: the 2n functions r_i - Fs_i, r_i + Fs_i whose zero
  /// crossings are the dead zone's kinks (stick <-> slip), for constant Gm.
  void dead_zone_switching(std::span<const double> y, const JointVector& torque_N_m, std::span<double> g) const;

  /// Reduced order only, one rate per state (1/s): on a slipping joint the
  /// motor angle's dq/dt = (r - Fs sign(r)) / (xi + Fv) holds -k q / (xi + Fv)
  /// exactly, so its entry is k / (xi + Fv); 0 for a sticking joint (dq = 0,
  /// |r| <= Fs with Fs > 0) and for the link states. Constant while every
  /// dead_zone_switching function keeps its sign. For the fixed step's
  /// exponential stages.
  void motor_decay_rates(std::span<const double> y, const JointVector& torque_N_m, std::span<double> rates) const;
  /// What decays at those rates is the deflection q - qe: each motor angle's
  /// anchor is its link angle (-1 for the other states).
  [[nodiscard]] std::vector<int> motor_decay_anchors() const;

  /// Total mechanical energy: link kinetic + motor kinetic + spring + the
  /// links' potential energy in gravity (J).
  [[nodiscard]] double energy(const PlantState& s) const;

  /// What the sensors read at time t in state s, noise-free: motor angle and
  /// speed, link angle and speed, spring torque k (q - qe).
  [[nodiscard]] Measurement measurement(double t_s, const PlantState& s) const;

  /// Elastic torque K (q - qe) + Xi (dq - dqe) transmitted by the joints (N m).
  [[nodiscard]] JointVector elastic_torque(const PlantState& s) const;

 private:
  /// derivative for a joint count fixed at compile time (Eigen::Dynamic: n_).
  template <int Joints>
  void derivative_of(std::span<const double> y, const JointVector& torque_N_m, std::span<double> dydt) const;

  std::shared_ptr<const ArmModel> arm_;
  JointDrives drives_;
  PlantSettings settings_;
  int n_;
  bool reduced_;
};

}  // namespace flextune
