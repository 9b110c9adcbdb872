// The inverse of a joint-space matrix for the laws' Newton steps and their
// implicit-function Jacobians. Two joints keep Eigen's closed-form 2 x 2
// inverse and determinant test, with which every published two-link result
// was computed (the bits stay the same); more joints use LU with full
// pivoting, whose rank test replaces the determinant's.
#pragma once

#include "flextune/types.hpp"

namespace flextune {

/// Writes M^-1 to `inverse` and returns true, or returns false when M is
/// singular or not finite (then `inverse` is unspecified).
bool invert_joint_matrix(const JointMatrix& m, JointMatrix& inverse);

}  // namespace flextune
