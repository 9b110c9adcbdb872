// Motor PD with joint-torque feedback (the DLR approach: Albu-Schaeffer, Ott
// and Hirzinger, "A unified passivity-based control framework for position,
// torque and impedance control of flexible joint robots", Int. J. Robotics
// Research 26(1), 2007, eq. 8 with K_T = B / B_theta - 1):
//   tau_ff = A^(qd) ddqd + c^(qd, dqd)             rigid inverse model
//   theta_d = qd + tau_ff / k^                      motor reference (the spring's static deflection)
//   u  = tau_ff + Kp (theta_d - q) + Kd (dqd - dq)  the desired joint torque
//   Gm = u + K_T (u - tau_J) + Fs^ sign(dqd) + Fv^ dqd,
// with tau_J = k (q - qe) + n the joint torque from a torque sensor (the
// shaft's spring torque, its damping part is not measured) and n a white
// noise of standard deviation sigma drawn once per control tick. K_T = 0 is
// feedforward + PD on the deflection-compensated motor reference. The torque
// loop divides the motor friction the link feels by 1 + K_T.
#pragma once

#include <array>
#include <cstdint>

#include "flextune/controller.hpp"

namespace flextune {

inline constexpr std::array<LawParameterSpec, 3> kTorqueFeedbackParameters{{
    {"torque_gain", "", 2.0, 0.0, 1000.0,
     "K_T: the joint-torque feedback gain, Gm = u + K_T (u - tau_J); the link feels the motor friction divided by "
     "1 + K_T"},
    {"torque_noise_N_m", "N m", 0.0, 0.0, 1000.0,
     "sigma: standard deviation of the torque sensor's white noise, drawn once per control tick (sampled timing "
     "only)",
     true},
    {"noise_seed", "", 1.0, 0.0, 4294967295.0, "seed of the torque noise (an integer); the same seed gives the same run"},
}};

class TorqueFeedbackController final : public Controller {
 public:
  /// The sensor reads the real spring (Measurement::joint_torque_N_m); the
  /// motor reference uses the model's k^.
  TorqueFeedbackController(ControllerModel model, TorqueGains gains, PointToPointMove move, double torque_gain,
                           double noise_N_m, std::uint64_t seed);
  [[nodiscard]] LawKind kind() const override { return LawKind::torque_feedback; }
  [[nodiscard]] int joint_count() const override { return model_.joint_count(); }
  [[nodiscard]] ControlOutput compute(const Measurement& m, std::span<const double> state) const override;

  /// The torque sensor's reading at m (N m): k (q - qe) plus the tick's noise.
  [[nodiscard]] JointVector measured_joint_torque(const Measurement& m) const;

 private:
  ControllerModel model_;
  TorqueGains gains_;
  PointToPointMove move_;
  double torque_gain_;
  double noise_N_m_;
  std::uint64_t seed_;
};

/// Standard normal deviate, a pure function of (seed, t_s, joint): the same
/// tick always reads the same noise, whichever integrator runs the plant.
double sensor_noise(std::uint64_t seed, double t_s, int joint);

std::unique_ptr<Controller> make_torque_feedback_law(const LawInputs& in);

}  // namespace flextune
