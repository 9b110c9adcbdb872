#include "flextune/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace flextune {

Vec2 forward_kinematics(const Vec2& l, const Vec2& q) {
  return {l(0) * std::cos(q(0)) + l(1) * std::cos(q(0) + q(1)),
          l(0) * std::sin(q(0)) + l(1) * std::sin(q(0) + q(1))};
}

Mat2 kinematic_jacobian(const Vec2& l, const Vec2& q) {
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
  const double s12 = std::sin(q(0) + q(1)), c12 = std::cos(q(0) + q(1));
  Mat2 j;
  j << -l(0) * s1 - l(1) * s12, -l(1) * s12, l(0) * c1 + l(1) * c12, l(1) * c12;
  return j;
}

InverseKinematicsResult inverse_kinematics(const Vec2& l, const Vec2& p, Elbow elbow) {
  InverseKinematicsResult r;
  r.distance_m = p.norm();
  r.min_reach_m = std::abs(l(0) - l(1));
  r.max_reach_m = l(0) + l(1);
  // A tolerance of 1e-12 m keeps points computed by forward kinematics at the
  // boundary reachable despite rounding.
  constexpr double kSlack_m = 1e-12;
  if (!std::isfinite(r.distance_m) || r.distance_m > r.max_reach_m + kSlack_m ||
      r.distance_m < r.min_reach_m - kSlack_m) {
    return r;
  }
  const double c2 = std::clamp((p.squaredNorm() - l(0) * l(0) - l(1) * l(1)) / (2 * l(0) * l(1)), -1.0, 1.0);
  const double s2 = (elbow == Elbow::positive ? 1.0 : -1.0) * std::sqrt(1 - c2 * c2);
  const double q2 = std::atan2(s2, c2);
  const double q1 = std::atan2(p(1), p(0)) - std::atan2(l(1) * s2, l(0) + l(1) * c2);
  r.q_rad = {std::remainder(q1, 2 * kPi), q2};
  r.reachable = true;
  return r;
}

}  // namespace flextune
