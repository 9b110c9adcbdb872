#include "flextune/joint_inverse.hpp"

#include <cmath>

#include <Eigen/LU>

namespace flextune {

bool invert_joint_matrix(const JointMatrix& m, JointMatrix& inverse) {
  if (m.rows() == 2) {
    const Mat2 m2 = m;
    const double det = m2.determinant();
    if (!std::isfinite(det) || det == 0) return false;
    inverse = m2.inverse();
    return true;
  }
  if (!m.allFinite()) return false;
  const Eigen::FullPivLU<JointMatrix> lu(m);
  if (!lu.isInvertible()) return false;
  inverse = lu.inverse();
  return inverse.allFinite();
}

}  // namespace flextune
