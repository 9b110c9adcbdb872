// Kinematics of the planar SCARA (paper eq. 1):
//   x = L1 cos q1 + L2 cos(q1 + q2),  y = L1 sin q1 + L2 sin(q1 + q2).
#pragma once

#include "flextune/types.hpp"

namespace flextune {

/// Which of the two inverse-kinematics branches: `negative` has q2 < 0
/// (the paper's start, q2 = -pi/2), `positive` has q2 > 0.
enum class Elbow { negative, positive };

/// Tool-tip position (m) for link angles q (rad) and arm lengths L (m).
Vec2 forward_kinematics(const Vec2& lengths_m, const Vec2& q_rad);

/// Jacobian d(x, y)/dq (m/rad).
Mat2 kinematic_jacobian(const Vec2& lengths_m, const Vec2& q_rad);

/// Result of inverse kinematics: the angles, or why the point is out of reach.
struct InverseKinematicsResult {
  bool reachable = false;
  Vec2 q_rad = Vec2::Zero();
  double distance_m = 0;      ///< |p|, distance of the point from the base axis (m)
  double min_reach_m = 0;     ///< |L1 - L2| (m)
  double max_reach_m = 0;     ///< L1 + L2 (m)
};

/// Angles that place the tip at `tip_m`, on the requested elbow branch.
/// q1 is in (-pi, pi]; q2 has the sign of the branch.
InverseKinematicsResult inverse_kinematics(const Vec2& lengths_m, const Vec2& tip_m, Elbow elbow);

}  // namespace flextune
