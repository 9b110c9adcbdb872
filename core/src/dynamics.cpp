#include "flextune/dynamics.hpp"

#include <cmath>
#include <string>

#include "flextune/errors.hpp"

namespace flextune {

InertialConstants inertial_constants(const RobotParameters& robot, double scale, double coupling_com_distance_m) {
  if (robot.urdf) {
    throw ValidationError("robot.urdf", robot.urdf->file,
                          "the two-link closed forms need the joints' own lengths, masses and inertias");
  }
  if (robot.joints.size() != 2) {
    throw ValidationError("robot.joints", std::to_string(robot.joints.size()) + " entries",
                          "must be 2 for the two-link closed forms");
  }
  const auto& j1 = robot.joints[0];
  const auto& j2 = robot.joints[1];
  const double m1 = scale * j1.mass_kg, m2 = scale * j2.mass_kg;
  const double i1 = scale * j1.inertia_kg_m2, i2 = scale * j2.inertia_kg_m2;
  const double l1 = j1.length_m, lc1 = j1.com_distance_m, lc2 = j2.com_distance_m;
  const double lc_coupling = coupling_com_distance_m > 0 ? coupling_com_distance_m : lc2;
  InertialConstants c;
  c.alpha_kg_m2 = m1 * lc1 * lc1 + i1 + m2 * (l1 * l1 + lc2 * lc2) + i2;
  c.beta_kg_m2 = m2 * l1 * lc_coupling;
  c.delta_kg_m2 = m2 * lc2 * lc2 + i2;
  return c;
}

Mat2 mass_matrix(const InertialConstants& c, double q2) {
  const double b = c.beta_kg_m2 * std::cos(q2);
  Mat2 a;
  a << c.alpha_kg_m2 + 2 * b, c.delta_kg_m2 + b, c.delta_kg_m2 + b, c.delta_kg_m2;
  return a;
}

Mat2 mass_matrix_derivative_q2(const InertialConstants& c, double q2) {
  const double s = -c.beta_kg_m2 * std::sin(q2);
  Mat2 d;
  d << 2 * s, s, s, 0;
  return d;
}

Mat2 coriolis_matrix(const InertialConstants& c, double q2, const Vec2& dq) {
  const double h = c.beta_kg_m2 * std::sin(q2);
  Mat2 m;
  m << -h * dq(1), -h * (dq(0) + dq(1)), h * dq(0), 0;
  return m;
}

Vec2 coriolis_torque_from_h(double h, const Vec2& dq) {
  return {-h * (2 * dq(0) * dq(1) + dq(1) * dq(1)), h * dq(0) * dq(0)};
}

Mat2 coriolis_torque_velocity_jacobian_from_h(double h, const Vec2& dq) {
  Mat2 j;
  j << -2 * h * dq(1), -2 * h * (dq(0) + dq(1)), 2 * h * dq(0), 0;
  return j;
}

Vec2 coriolis_torque(const InertialConstants& c, double q2, const Vec2& dq) {
  return coriolis_torque_from_h(c.beta_kg_m2 * std::sin(q2), dq);
}

Mat2 coriolis_torque_velocity_jacobian(const InertialConstants& c, double q2, const Vec2& dq) {
  return coriolis_torque_velocity_jacobian_from_h(c.beta_kg_m2 * std::sin(q2), dq);
}

Vec2 coriolis_torque_derivative_q2(const InertialConstants& c, double q2, const Vec2& dq) {
  const double dh = c.beta_kg_m2 * std::cos(q2);
  return {-dh * (2 * dq(0) * dq(1) + dq(1) * dq(1)), dh * dq(0) * dq(0)};
}

double link_kinetic_energy(const InertialConstants& c, double q2, const Vec2& dq) {
  return 0.5 * dq.dot(mass_matrix(c, q2) * dq);
}

double friction_sign(double v, double scale) {
  if (scale > 0) return std::tanh(v / scale);
  return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0);
}

JointMatrix friction_torque_velocity_jacobian(const JointVector& dry, const JointVector& viscous,
                                              const JointVector& dq, double scale) {
  JointMatrix j = viscous.asDiagonal();
  if (scale > 0) {
    for (Eigen::Index i = 0; i < dq.size(); ++i) {
      const double th = std::tanh(dq(i) / scale);
      j(i, i) += dry(i) * (1 - th * th) / scale;
    }
  }
  return j;
}

JointVector friction_torque(const JointVector& dry, const JointVector& viscous, const JointVector& dq, double scale) {
  JointVector f(dq.size());
  for (Eigen::Index i = 0; i < dq.size(); ++i) f(i) = dry(i) * friction_sign(dq(i), scale) + viscous(i) * dq(i);
  return f;
}

}  // namespace flextune
