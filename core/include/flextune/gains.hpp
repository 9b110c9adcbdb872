// Gain rules of the paper.
//   eq. 9 (computed-torque laws): wd = 5 / tr5, kp = wd^2, kd = 2 wd.
//   eq. 10 (feedforward + PD): Kp = a11 wd^2, Kd = 2 a11 zeta wd - c11, zeta = 1,
//   with a11 the largest A11 over the move and c11 the largest |d c1 / d dq1|
//   = 2 |h dq2| over the move. (The paper prints Kp = a11 wd; its numbers,
//   Kp = 4441 at tr5 = 0.103 s, show wd^2 is meant.)
#pragma once

#include "flextune/controller.hpp"
#include "flextune/trajectory.hpp"

namespace flextune {

/// eq. 9: identical gains on every joint of `joints`.
Gains computed_torque_gains(double tr5_s, int joints = kJoints);

/// a11 and c11 of eq. 10, scanned along the move (`samples` points).
struct FeedforwardGainInputs {
  double a11_kg_m2 = 0;   ///< max_t A11(q2(t)) (kg m^2)
  double c11_N_m_s = 0;   ///< max_t |2 h(q2(t)) dq2(t)| (N m s/rad)
};
FeedforwardGainInputs feedforward_gain_inputs(const InertialConstants& inertia, const PointToPointMove& move,
                                              int samples = 2001);

/// eq. 10 with zeta = 1, identical on every joint of `joints` (a11 and c11
/// are joint 1's, as for the paper's two axes).
Gains feedforward_gains(double tr5_s, const FeedforwardGainInputs& inputs, double zeta = 1.0, int joints = kJoints);

}  // namespace flextune
