#include "flextune/planar_newton_euler.hpp"

#include <cmath>
#include <vector>

namespace flextune {
namespace {

/// A quantity and its first two time derivatives.
struct Jet {
  double v = 0, d1 = 0, d2 = 0;
};

Jet operator+(Jet a, Jet b) { return {a.v + b.v, a.d1 + b.d1, a.d2 + b.d2}; }
Jet operator-(Jet a, Jet b) { return {a.v - b.v, a.d1 - b.d1, a.d2 - b.d2}; }
Jet operator*(double s, Jet a) { return {s * a.v, s * a.d1, s * a.d2}; }
/// (ab)' = a'b + ab', (ab)'' = a''b + 2a'b' + ab''.
Jet operator*(Jet a, Jet b) { return {a.v * b.v, a.d1 * b.v + a.v * b.d1, a.d2 * b.v + 2 * a.d1 * b.d1 + a.v * b.d2}; }
Jet sin(Jet a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {s, c * a.d1, c * a.d2 - s * a.d1 * a.d1};
}
Jet cos(Jet a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {c, -s * a.d1, -s * a.d2 - c * a.d1 * a.d1};
}

/// A vector in the plane of jets.
struct JetPoint {
  Jet x, y;
};
JetPoint operator+(const JetPoint& a, const JetPoint& b) { return {a.x + b.x, a.y + b.y}; }
JetPoint operator*(double s, const JetPoint& a) { return {s * a.x, s * a.y}; }
JetPoint operator*(Jet s, const JetPoint& a) { return {s * a.x, s * a.y}; }
/// The planar cross product a x b (its z component).
Jet cross(const JetPoint& a, const JetPoint& b) { return a.x * b.y - a.y * b.x; }

}  // namespace

RigidTorqueDerivatives planar_inverse_dynamics_rates(std::span<const PlanarLink> links, const JointReference& r) {
  const int n = static_cast<int>(links.size());
  // Forward: each link's absolute angle, rate and acceleration (sums of the
  // joints' up to it), and the acceleration of its joint and centre of mass.
  // A point at distance l along link i accelerates by l (alpha_i n_i - omega_i^2 u_i)
  // relative to the joint, u_i = (cos, sin) theta_i and n_i = (-sin, cos) theta_i.
  std::vector<JetPoint> along(n), com_acceleration(n), next_joint_offset(n);
  std::vector<Jet> angular_acceleration(n);
  Jet theta, omega, alpha;
  JetPoint joint_acceleration;
  for (int i = 0; i < n; ++i) {
    theta = theta + Jet{r.q_rad(i), r.dq_rad_per_s(i), r.ddq_rad_per_s2(i)};
    omega = omega + Jet{r.dq_rad_per_s(i), r.ddq_rad_per_s2(i), r.d3q_rad_per_s3(i)};
    alpha = alpha + Jet{r.ddq_rad_per_s2(i), r.d3q_rad_per_s3(i), r.d4q_rad_per_s4(i)};
    const JetPoint u{cos(theta), sin(theta)};
    const JetPoint normal{-1.0 * u.y, u.x};
    const JetPoint unit_relative = alpha * normal + (-1.0 * (omega * omega)) * u;  // (1/s^2) per metre
    along[i] = u;
    angular_acceleration[i] = alpha;
    com_acceleration[i] = joint_acceleration + links[i].com_distance_m * unit_relative;
    next_joint_offset[i] = links[i].length_m * u;
    joint_acceleration = joint_acceleration + links[i].length_m * unit_relative;
  }
  // Backward: the force f_i link i - 1 passes to link i at joint i (N) and
  // the torque about joint i's axis (N m): f_i = m_i a_ci + f_{i+1},
  // tau_i = I_i alpha_i + Lc_i u_i x m_i a_ci + L_i u_i x f_{i+1} + tau_{i+1}.
  RigidTorqueDerivatives g;
  g.torque_N_m = JointVector::Zero(n);
  g.rate_N_m_per_s = JointVector::Zero(n);
  g.second_rate_N_m_per_s2 = JointVector::Zero(n);
  JetPoint force;
  Jet torque;
  for (int i = n - 1; i >= 0; --i) {
    const JetPoint inertial_force = links[i].mass_kg * com_acceleration[i];
    torque = torque + links[i].inertia_kg_m2 * angular_acceleration[i] +
             cross(links[i].com_distance_m * along[i], inertial_force) + cross(next_joint_offset[i], force);
    force = force + inertial_force;
    g.torque_N_m(i) = torque.v;
    g.rate_N_m_per_s(i) = torque.d1;
    g.second_rate_N_m_per_s2(i) = torque.d2;
  }
  return g;
}

}  // namespace flextune
