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

/// eq. 10 on an arm of any joint count (issue 17 point 3): each joint's own
/// a_ii, the largest A_ii over the move, and c_ii, the largest |d c_i / d dq_i|
/// (N m s/rad), from the arm model's mass matrix and bias velocity Jacobian.
/// On the paper's arm a_11 and c_11 are FeedforwardGainInputs' a11 and c11.
/// 101 samples, not the paper scan's 2001: each costs a mass matrix and 2n
/// bias passes on a KDL arm (about 11 us on six joints), and the maxima of
/// these smooth profiles barely move: 2001 samples change no Kp of the
/// shipped presets and their Kd by 7.4e-7 relative at most (the PUMA's
/// joint 4; the articulated arm's 8.2e-8), by `flextune simulate
/// presets/puma560.json --json` (the gains) at either count.
struct JointFeedforwardInputs {
  JointVector a_kg_m2;   ///< a_ii per joint (kg m^2)
  JointVector c_N_m_s;   ///< c_ii per joint (N m s/rad)
};
JointFeedforwardInputs joint_feedforward_inputs(const ArmModel& arm, const PointToPointMove& move, int samples = 101);

/// eq. 10 per joint: Kp_i = a_ii wd^2, Kd_i = 2 a_ii zeta wd - c_ii.
Gains feedforward_gains(double tr5_s, const JointFeedforwardInputs& inputs, double zeta = 1.0);

}  // namespace flextune
