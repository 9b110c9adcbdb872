// The rigid inverse dynamics along a reference and its first two time
// derivatives, for the flatness-based feedforward (flatness_controller.hpp):
//   G(t)   = A(q) ddq + c(q, dq)                       (N m)
//   G'(t)  = A' ddq + A d3q + c'                       (N m/s)
//   G''(t) = A'' ddq + 2 A' d3q + A d4q + c''          (N m/s^2)
// With A = A0 + b S, b = beta cos q2, S = [[2, 1], [1, 0]], and
// c = h w, h = beta sin q2, w = [-(2 dq1 dq2 + dq2^2), dq1^2]:
//   b' = -h dq2, b'' = -b dq2^2 - h ddq2, h' = b dq2, h'' = -h dq2^2 + b ddq2,
//   c' = h' w + h w', c'' = h'' w + 2 h' w' + h w''.
// G'' needs the reference's fourth derivative. Any planar chain:
// planar_newton_euler.hpp.
#pragma once

#include "flextune/dynamics.hpp"
#include "flextune/trajectory.hpp"

namespace flextune {

/// G, G' and G'' along a reference, one entry per joint each.
struct RigidTorqueDerivatives {
  JointVector torque_N_m;              ///< (N m)
  JointVector rate_N_m_per_s;          ///< (N m/s)
  JointVector second_rate_N_m_per_s2;  ///< (N m/s^2)
};

/// The paper's two-link arm by its closed forms (above).
RigidTorqueDerivatives rigid_torque_derivatives(const InertialConstants& inertia, const JointReference& r);

}  // namespace flextune
