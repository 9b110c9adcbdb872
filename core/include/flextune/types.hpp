// Basic numeric types shared by the whole engine. All quantities are SI:
// rad, m, s, kg, N m.
#pragma once

#include <Eigen/Dense>

namespace flextune {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;

/// Number of actuated axes of the SCARA (axes 1 and 2 of the Cobra S600).
inline constexpr int kJoints = 2;

}  // namespace flextune
