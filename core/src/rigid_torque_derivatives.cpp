#include "flextune/rigid_torque_derivatives.hpp"

#include <cmath>

namespace flextune {

RigidTorqueDerivatives rigid_torque_derivatives(const InertialConstants& inertia, const JointReference& r) {
  const Vec2& v = r.dq_rad_per_s;
  const Vec2& a = r.ddq_rad_per_s2;
  const Vec2& j = r.d3q_rad_per_s3;
  const double b = inertia.beta_kg_m2 * std::cos(r.q_rad(1));
  const double h = inertia.beta_kg_m2 * std::sin(r.q_rad(1));
  const double db = -h * v(1), ddb = -b * v(1) * v(1) - h * a(1);
  const double dh = b * v(1), ddh = -h * v(1) * v(1) + b * a(1);
  Mat2 s;
  s << 2, 1, 1, 0;
  const Vec2 w{-(2 * v(0) * v(1) + v(1) * v(1)), v(0) * v(0)};
  const Vec2 dw{-2 * (a(0) * v(1) + v(0) * a(1) + v(1) * a(1)), 2 * v(0) * a(0)};
  const Vec2 ddw{-2 * (j(0) * v(1) + 2 * a(0) * a(1) + v(0) * j(1) + a(1) * a(1) + v(1) * j(1)),
                 2 * (a(0) * a(0) + v(0) * j(0))};
  const Mat2 mass = mass_matrix(inertia, r.q_rad(1));
  RigidTorqueDerivatives g;
  g.torque_N_m = mass * a + h * w;
  g.rate_N_m_per_s = db * s * a + mass * j + dh * w + h * dw;
  g.second_rate_N_m_per_s2 = ddb * s * a + 2 * db * s * j + mass * r.d4q_rad_per_s4 + ddh * w + 2 * dh * dw + h * ddw;
  return g;
}

}  // namespace flextune
