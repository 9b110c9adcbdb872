#include "flextune/gains.hpp"

#include <algorithm>
#include <cmath>

namespace flextune {

Gains computed_torque_gains(double tr5_s, int joints) {
  const double wd = 5.0 / tr5_s;  // desired natural frequency (rad/s)
  return {JointVector::Constant(joints, wd * wd), JointVector::Constant(joints, 2 * wd)};
}

FeedforwardGainInputs feedforward_gain_inputs(const InertialConstants& inertia, const PointToPointMove& move,
                                              int samples) {
  FeedforwardGainInputs in;
  const int n = std::max(samples, 2);
  for (int i = 0; i < n; ++i) {
    const double t = move.start_time_s() + move.duration_s() * i / (n - 1);
    const JointReference r = move.at(t);
    in.a11_kg_m2 = std::max(in.a11_kg_m2, mass_matrix(inertia, r.q_rad(1))(0, 0));
    const double h = inertia.beta_kg_m2 * std::sin(r.q_rad(1));
    in.c11_N_m_s = std::max(in.c11_N_m_s, std::abs(2 * h * r.dq_rad_per_s(1)));
  }
  return in;
}

Gains feedforward_gains(double tr5_s, const FeedforwardGainInputs& in, double zeta, int joints) {
  const double wd = 5.0 / tr5_s;
  return {JointVector::Constant(joints, in.a11_kg_m2 * wd * wd),
          JointVector::Constant(joints, 2 * in.a11_kg_m2 * zeta * wd - in.c11_N_m_s)};
}

JointFeedforwardInputs joint_feedforward_inputs(const ArmModel& arm, const PointToPointMove& move, int samples) {
  const int joints = arm.joint_count();
  JointFeedforwardInputs in{JointVector::Zero(joints), JointVector::Zero(joints)};
  const int n = std::max(samples, 2);
  for (int i = 0; i < n; ++i) {
    const double t = move.start_time_s() + move.duration_s() * i / (n - 1);
    const JointReference r = move.at(t);
    in.a_kg_m2 = in.a_kg_m2.cwiseMax(arm.mass_matrix(r.q_rad).diagonal());
    // Only the diagonal of dc/d(dq): d c_j / d dq_j by a central difference
    // along dq_j, exact whatever its step (1 rad/s) because c is quadratic
    // in dq; 2n bias passes, where the whole Jacobian of a KDL arm takes n (n + 1) / 2.
    for (int j = 0; j < joints; ++j) {
      JointVector faster = r.dq_rad_per_s, slower = r.dq_rad_per_s;
      faster(j) += 1.0;
      slower(j) -= 1.0;
      const double c_jj = (arm.bias_torque(r.q_rad, faster)(j) - arm.bias_torque(r.q_rad, slower)(j)) / 2.0;
      in.c_N_m_s(j) = std::max(in.c_N_m_s(j), std::abs(c_jj));
    }
  }
  return in;
}

Gains feedforward_gains(double tr5_s, const JointFeedforwardInputs& in, double zeta) {
  const double wd = 5.0 / tr5_s;
  return {in.a_kg_m2 * wd * wd, 2 * zeta * wd * in.a_kg_m2 - in.c_N_m_s};
}

}  // namespace flextune
