// Basic numeric types shared by the whole engine. All quantities are SI:
// rad, m, s, kg, N m.
#pragma once

#include <initializer_list>

#include <Eigen/Dense>

namespace flextune {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;

/// Number of actuated axes of the SCARA (axes 1 and 2 of the Cobra S600).
inline constexpr int kJoints = 2;

/// The most joints an arm may have. Joint vectors and matrices keep their
/// entries inline up to this size, so the right-hand side allocates nothing.
inline constexpr int kMaxJoints = 8;

using JointVectorStorage = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;

/// A joint-space vector (rad, rad/s, rad/s^2 or N m, as named), one entry per
/// joint, 0 to kMaxJoints entries. Written like Vec2 was: `JointVector{a, b}`
/// lists the entries; `JointVector(n)` has n entries, uninitialised;
/// `JointVector::Zero(n)` n zeros.
class JointVector : public JointVectorStorage {
 public:
  JointVector() = default;
  explicit JointVector(Eigen::Index size) : JointVectorStorage(size) {}
  JointVector(std::initializer_list<double> entries) : JointVectorStorage(static_cast<Eigen::Index>(entries.size())) {
    Eigen::Index i = 0;
    for (const double e : entries) (*this)(i++) = e;
  }
  /// From any Eigen expression of one column (a Vec2, a sum, a solve).
  template <typename Other>
  JointVector(const Eigen::EigenBase<Other>& other) : JointVectorStorage(other) {}  // NOLINT: implicit like Eigen's
  template <typename Other>
  JointVector& operator=(const Eigen::EigenBase<Other>& other) {
    JointVectorStorage::operator=(other.derived());
    return *this;
  }
};

/// A joint-space matrix, joint count x joint count.
using JointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;
/// A position in the robot's base frame (m), z up: a Cartesian quantity,
/// not a joint one. A planar arm's points have z = 0 (its plane is x-y).
using Point3 = Eigen::Vector3d;
/// d(tip position)/dq: 3 x joint count (m/rad).
using TipJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints>;
/// d(a point in the x-y plane)/dq: 2 x joint count (m/rad).
using PlanarJacobian = Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxJoints>;

}  // namespace flextune
