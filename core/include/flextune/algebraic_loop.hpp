// With Jm = 0 and continuous-time control the motor speed is algebraic: it
// depends on the torque, which depends on the measured speed. This solves
//
//   (xi + Fv) dq + Fs sign(dq) = Gm(dq) - k (q - qe) + xi dqe
//
// exactly at one instant. The law's own dry-friction feedback Fs^ sign(dq)
// is folded into the dead zone (net Coulomb level Fs - Fs^), so the remaining
// torque is smooth in dq and semi-smooth Newton converges, including when
// the motor sticks.
#pragma once

#include <span>

#include "flextune/controller.hpp"
#include "flextune/plant.hpp"

namespace flextune {

struct LoopSolution {
  Measurement measurement;  ///< with the consistent motor speed
  ControlOutput output;     ///< the law's torque at that speed
  bool converged = false;
  int iterations = 0;  ///< evaluations of the law
  /// Accepted after its last Newton step without evaluating the law there:
  /// the step's contraction predicted a residual a tenth of the tolerance,
  /// and the torque moved with the step along the law's Jacobians.
  bool predicted = false;
};

/// `guess` is the starting motor speed (rad/s), typically the previous solution.
LoopSolution solve_motor_speed_loop(const FlexibleJointPlant& plant, const Controller& controller, double t_s,
                                    std::span<const double> plant_state, std::span<const double> controller_state,
                                    const JointVector& guess);

/// The law's answer at one instant of continuous timing, as every
/// continuous-time consumer (the simulation, the linear analysis) evaluates
/// it: with Jm = 0 the torque/speed loop above, started from the link speed;
/// with Jm > 0 the law at the measured motor speed, a state.
LoopSolution evaluate_continuous_law(const FlexibleJointPlant& plant, const Controller& controller, double t_s,
                                     std::span<const double> plant_state, std::span<const double> controller_state);

}  // namespace flextune
