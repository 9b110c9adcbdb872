// Flatness-based feedforward for elastic joints (De Luca, "Feedforward/
// feedback laws for the control of flexible robots", IEEE ICRA 2000; De
// Luca, "Decoupling and feedback linearization of robots with mixed
// rigid/elastic joints", Int. J. Robust Nonlinear Control 8, 1998). Without
// joint damping the link angle qe is a flat output: the reference qd(t) of the
// links and its derivatives up to the fourth give the motor reference and
// the motor torque algebraically. The move is the link reference:
//   Ge_d = A^(qd) ddqd + c^(qd, dqd)                the torque the springs must pass (N m)
//   d_d  = (Ge_d - tau Ge_d' + tau^2 Ge_d'') / k^  the deflection reference (rad)
//   d_d' = (Ge_d' - tau Ge_d'') / k^,   d_d'' = Ge_d'' / k^,   tau = xi^ / k^ (s)
//   theta_d = qd + d_d                               the motor reference
//   Gm = Ge_d + Jm^ theta_d'' + Fs^ sign(theta_d') + Fv^ theta_d'
//        + Kp (theta_d - q) + Kd (theta_d' - dq).
// The joint damping xi makes the deflection follow xi d' + k d = Ge instead
// of d = Ge / k: its stable inverse is the series sum (-tau)^n Ge^(n) / k,
// cut here after Ge'' (the fourth derivative of qd). The pair (d_d, d_d')
// meets xi^ d_d' + k^ d_d = Ge_d exactly; d_d' differs from the time
// derivative of d_d by tau^2 Ge_d''' / k^, which is 1e-6 of d_d' on the
// paper's move. Jm^ theta_d'' is the motor inertia's share (the law's
// parameter, 0 on the paper's reduced-order plant). The quintic move's jerk
// jumps at its ends, so Ge_d' does too: the septic move (trajectory.hpp)
// keeps it continuous. Gains follow eq. 10 like feedforward + PD.
#pragma once

#include <array>

#include "flextune/controller.hpp"

namespace flextune {

inline constexpr std::array<LawParameterSpec, 1> kFlatnessParameters{{
    {"motor_inertia_kg_m2", "kg m^2", 0.0, 0.0, 1.0,
     "Jm^: the motor inertia (after reduction) the feedforward assumes on each joint; 0 is the paper's reduced-order "
     "model (eq. 3). Jm^ > 0 adds Jm^ times the motor reference's acceleration, which needs the move's fourth "
     "derivative"},
}};

/// The motor reference theta_d (rad), its rate and acceleration, and the
/// feedforward torque, at one instant.
/// One entry per joint each.
struct FlatnessReference {
  JointVector motor_rad;
  JointVector deflection_rad;  ///< d_d = theta_d - qd
  JointVector motor_rad_per_s;
  JointVector motor_rad_per_s2;
  JointVector torque_N_m;  ///< Ge_d + Jm^ theta_d'' + friction (N m)
};

class FlatnessController final : public Controller {
 public:
  /// Any arm: the torque's time derivatives come from the law model's arm
  /// (ArmModel::inverse_dynamics_rates).
  FlatnessController(ControllerModel model, TorqueGains gains, PointToPointMove move, double motor_inertia_kg_m2);
  [[nodiscard]] LawKind kind() const override { return LawKind::flatness; }
  [[nodiscard]] int joint_count() const override { return model_.joint_count(); }
  [[nodiscard]] ControlOutput compute(const Measurement& m, std::span<const double> state) const override;
  [[nodiscard]] FlatnessReference reference_at(double t_s) const;

 private:
  ControllerModel model_;
  TorqueGains gains_;
  PointToPointMove move_;
  double motor_inertia_kg_m2_;
};

std::unique_ptr<Controller> make_flatness_law(const LawInputs& in);

}  // namespace flextune
