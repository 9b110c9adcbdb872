// The flexible-joint plant (Spong model, paper eq. 3), with motor inertia Jm:
//
//   link : A(qe) ddqe + c(qe, dqe) = K (q - qe) + Xi (dq - dqe)
//   motor: Jm ddq = Gm - K (q - qe) - Xi (dq - dqe) - Fv dq - Fs sign(dq)
//
// q is the motor angle after reduction (what the encoders see), qe the link
// angle (what moves the tool). Two orders:
//  - Jm > 0 on both joints: 8 states [qe, dqe, q, dq]; dry friction uses
//    sign(v) ~ tanh(v / v_s) with a documented velocity scale v_s.
//  - Jm = 0 on both joints: 6 states [qe, dqe, q]; the motor speed is
//    algebraic, dq = dz(r, Fs) / (xi + Fv) with r = Gm - k (q - qe) + xi dqe,
//    dz(r, F) = 0 if |r| <= F else r - F sign(r): Coulomb friction becomes an
//    exact dead zone, with no regularisation.
#pragma once

#include <span>

#include "flextune/controller.hpp"
#include "flextune/dynamics.hpp"
#include "flextune/robot.hpp"

namespace flextune {

struct PlantSettings {
  Vec2 motor_inertia_kg_m2 = Vec2::Zero();  ///< Jm per joint (kg m^2); both 0 or both > 0
  /// v_s in tanh(v / v_s) for the dry friction of the full-order plant (rad/s).
  double dry_friction_velocity_scale_rad_per_s = 1e-4;
  /// false: the robot's Coulomb friction Fs is set to zero, in the plant and
  /// in every law's model alike (a modelling choice of the reproduction study).
  bool dry_friction = true;
};

/// Named views into the plant state vector.
struct PlantState {
  Vec2 qe = Vec2::Zero();   ///< link angle (rad)
  Vec2 dqe = Vec2::Zero();  ///< link speed (rad/s)
  Vec2 q = Vec2::Zero();    ///< motor angle (rad)
  Vec2 dq = Vec2::Zero();   ///< motor speed (rad/s); algebraic when Jm = 0
};

class FlexibleJointPlant {
 public:
  FlexibleJointPlant(const RobotModel& robot, PlantSettings settings);

  /// 8 for Jm > 0, 6 for Jm = 0.
  [[nodiscard]] int state_size() const { return reduced_ ? 6 : 8; }
  [[nodiscard]] bool reduced_order() const { return reduced_; }
  [[nodiscard]] const PlantSettings& settings() const { return settings_; }
  [[nodiscard]] const InertialConstants& inertia() const { return inertia_; }
  [[nodiscard]] const RobotModel& robot() const { return robot_; }

  /// Packs / unpacks the state vector. For Jm = 0 `unpack` leaves dq at zero:
  /// use `motor_speed` with the applied torque.
  void pack(const PlantState& s, std::span<double> y) const;
  [[nodiscard]] PlantState unpack(std::span<const double> y) const;

  /// Motor speed for Jm = 0 given the state and the motor torque (dead zone).
  [[nodiscard]] Vec2 motor_speed(std::span<const double> y, const Vec2& torque_N_m) const;

  /// The full state at rest at q (no deflection).
  [[nodiscard]] PlantState at_rest(const Vec2& q_rad) const;

  /// dy/dt for motor torque Gm (N m).
  void derivative(std::span<const double> y, const Vec2& torque_N_m, std::span<double> dydt) const;

  /// d(dy/dt)/dy for constant Gm, row-major into `jacobian` (n x n).
  void jacobian(std::span<const double> y, const Vec2& torque_N_m, std::span<double> jacobian) const;

  /// Reduced order only: the four functions r_i - Fs_i, r_i + Fs_i whose zero
  /// crossings are the dead zone's kinks (stick <-> slip), for constant Gm.
  void dead_zone_switching(std::span<const double> y, const Vec2& torque_N_m, std::span<double> g) const;

  /// Total mechanical energy: link kinetic + motor kinetic + spring (J).
  [[nodiscard]] double energy(const PlantState& s) const;

  /// What the sensors read at time t in state s, noise-free: motor angle and
  /// speed, link angle and speed, spring torque k (q - qe).
  [[nodiscard]] Measurement measurement(double t_s, const PlantState& s) const;

  /// Elastic torque K (q - qe) + Xi (dq - dqe) transmitted by the joints (N m).
  [[nodiscard]] Vec2 elastic_torque(const PlantState& s) const;

 private:
  RobotModel robot_;
  PlantSettings settings_;
  InertialConstants inertia_;
  bool reduced_;
  Vec2 k_, xi_, fs_, fv_;
};

}  // namespace flextune
