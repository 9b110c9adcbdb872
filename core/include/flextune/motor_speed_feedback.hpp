// How strongly a law feeds the measured motor speed back into its torque,
// against the damping the drive itself gives that speed (DESIGN.md 6.2 and
// 6.3). The motor equation is
//
//   Jm ddq = Gm(dq) - (xi + Fv) dq - Fs sign(dq) - k (q - qe) + xi dqe,
//
// so a law whose torque rises with the speed faster than xi + Fv (plus the
// slope of the plant's regularised dry friction when Jm > 0) takes away the
// motor's net damping:
// - with Jm > 0 the motor speeds' own loop Jm ddq = (S - D) dq grows;
// - with Jm = 0 the speed is algebraic, and on a joint whose plant has more
//   dry friction than the law compensates (Fs > Fs^), a motor at the edge of
//   sticking has three consistent speeds (docs/model.md, "The torque/speed
//   loop with Jm = 0").
// MBC's slope is Xi^ (M - Xi^)^-1 M + Fv^ with M = A^ kd - dc^/d(dqe^); for
// one joint xi^ M / (M - xi^) + Fv^, above xi + Fv at every gain where
// M > xi^, by xi^2 / (M - xi^) with an exact model. The simulation asks this where a continuous run fails, to
// say why in plain words.
#pragma once

#include <span>

#include "flextune/controller.hpp"
#include "flextune/plant.hpp"
#include "flextune/types.hpp"

namespace flextune {

struct MotorSpeedFeedback {
  bool ok = false;  ///< false when the law has no answer or no finite slope at the state
  /// S = d Gm / d dq (N m s/rad), the law's internal unknown eliminated
  /// (ImplicitLawEvaluation), without the jump of a Fs^ sign(dq) feedback.
  JointMatrix law_slope_N_m_s_per_rad;
  /// D per joint (N m s/rad): xi + Fv, and with Jm > 0 also the slope of the
  /// plant's Fs tanh(dq / v_s) at the state's motor speed.
  JointVector drive_damping_N_m_s_per_rad;
  /// Jm > 0: the largest real part of the eigenvalues of Jm^-1 (S - D) (1/s),
  /// the motor speeds' own loop linearised at the state; it grows when
  /// positive. 0 with Jm = 0, where the speed is not a state.
  double growth_rate_per_s = 0;

  /// The joint (0-based) where S_ii - D_ii is largest; -1 when !ok.
  [[nodiscard]] int joint_of_largest_excess() const;
  /// S_ii - D_ii (N m s/rad) of joint `i`.
  [[nodiscard]] double excess_N_m_s_per_rad(int i) const;
};

/// The law's speed feedback at time `t_s` and the plant and controller states
/// of a continuous run. With Jm = 0 the law is evaluated at the link speed
/// (the torque/speed loop's own starting point, evaluate_continuous_law), its
/// internal unknown solved by Newton; with Jm > 0 at the state's
/// motor speed.
MotorSpeedFeedback motor_speed_feedback(const FlexibleJointPlant& plant, const Controller& controller, double t_s,
                                        std::span<const double> plant_state, std::span<const double> controller_state);

}  // namespace flextune
