#include "flextune/arm_model.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "flextune/errors.hpp"
#include "flextune/kdl_chain_arm.hpp"
#include "flextune/kinematics.hpp"
#include "flextune/planar_newton_euler.hpp"

namespace flextune {
namespace {

/// Central-difference step for the N-link bias Jacobian in q (rad): c is a
/// sum of sines and cosines of the angles times the speeds squared, so its
/// truncation error is about h^2 |c| = 1e-12 |c|.
constexpr double kBiasDifferenceStep_rad = 1e-6;

Vec2 two(const JointVector& v) { return {v(0), v(1)}; }

/// (cos theta, sin theta) and its derivative (-sin theta, cos theta).
Vec2 along(double theta) { return {std::cos(theta), std::sin(theta)}; }
Vec2 across(double theta) { return {-std::sin(theta), std::cos(theta)}; }

/// A point of the x-y plane in the base frame (z = 0).
Point3 point_in_plane(const Vec2& p) { return {p(0), p(1), 0}; }

/// A planar Jacobian as a tip Jacobian (no z row: the tip stays in its plane).
TipJacobian jacobian_in_plane(const PlanarJacobian& j) {
  TipJacobian out = TipJacobian::Zero(3, j.cols());
  out.topRows(2) = j;
  return out;
}

}  // namespace

JointMatrix ArmModel::central_differences(const JointVector& x, double h,
                                          const std::function<JointVector(const JointVector&)>& f) {
  JointMatrix j(static_cast<Eigen::Index>(f(x).size()), x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    JointVector step = JointVector::Zero(x.size());
    step(k) = h;
    j.col(k) = (f(x + step) - f(x - step)) / (2 * h);
  }
  return j;
}

JointVector ArmModel::link_acceleration(const JointVector& q, const JointVector& dq, const JointVector& tau) const {
  return mass_matrix(q).llt().solve(tau - bias_torque(q, dq));
}

std::shared_ptr<const ArmModel> make_arm(const RobotParameters& robot, double mass_scale,
                                         double coupling_com_distance_m) {
  if (robot.urdf) {
    if (coupling_com_distance_m > 0) {
      throw ValidationError("model_coupling_com_distance_m", format_number(coupling_com_distance_m),
                            "must be 0 for a robot of a URDF (it replaces Lc2 in the two-link closed forms)");
    }
    return std::make_shared<KdlChainArm>(robot.urdf->text, robot.urdf->base_link, robot.urdf->tip_link, mass_scale);
  }
  if (robot.joints.size() == 2) {
    const Vec2 lengths{robot.joints[0].length_m, robot.joints[1].length_m};
    return std::make_shared<TwoLinkPlanarArm>(inertial_constants(robot, mass_scale, coupling_com_distance_m), lengths);
  }
  if (coupling_com_distance_m > 0) {
    throw ValidationError("model_coupling_com_distance_m", format_number(coupling_com_distance_m),
                          "must be 0 for an arm of " + std::to_string(robot.joints.size()) +
                              " joints (it replaces Lc2 in the two-link closed forms)");
  }
  std::vector<PlanarLink> links;
  for (const JointParameters& j : robot.joints) {
    links.push_back({j.length_m, j.com_distance_m, mass_scale * j.mass_kg, mass_scale * j.inertia_kg_m2});
  }
  return std::make_shared<PlanarSerialArm>(std::move(links));
}

// ---- the two-link closed forms ----

TwoLinkPlanarArm::TwoLinkPlanarArm(const InertialConstants& inertia, const Vec2& lengths_m)
    : inertia_(inertia), lengths_m_(lengths_m) {}

JointMatrix TwoLinkPlanarArm::mass_matrix(const JointVector& q) const { return flextune::mass_matrix(inertia_, q(1)); }

JointMatrix TwoLinkPlanarArm::mass_matrix_derivative(const JointVector& q, int k) const {
  if (k == 0) return JointMatrix::Zero(2, 2);  // A depends on q2 only
  return mass_matrix_derivative_q2(inertia_, q(1));
}

JointVector TwoLinkPlanarArm::bias_torque(const JointVector& q, const JointVector& dq) const {
  return coriolis_torque(inertia_, q(1), two(dq));
}

JointMatrix TwoLinkPlanarArm::bias_torque_position_jacobian(const JointVector& q, const JointVector& dq) const {
  JointMatrix j = JointMatrix::Zero(2, 2);
  j.col(1) = coriolis_torque_derivative_q2(inertia_, q(1), two(dq));
  return j;
}

JointMatrix TwoLinkPlanarArm::bias_torque_velocity_jacobian(const JointVector& q, const JointVector& dq) const {
  return coriolis_torque_velocity_jacobian(inertia_, q(1), two(dq));
}

// One sine and cosine of q2 (fused into sincos) and the 2 x 2 solve written
// out: mass_matrix, coriolis_torque and Eigen's LLT took two trigonometric
// calls and an out-of-line factorisation, half the time of a fixed-step
// sampled run.
JointVector TwoLinkPlanarArm::link_acceleration(const JointVector& q, const JointVector& dq,
                                                const JointVector& tau) const {
  const InertialConstants& c = inertia_;
  const double b = c.beta_kg_m2 * std::cos(q(1));
  const Vec2 w = two(tau) - coriolis_torque_from_h(c.beta_kg_m2 * std::sin(q(1)), two(dq));
  const double a11 = c.alpha_kg_m2 + 2 * b, a21 = c.delta_kg_m2 + b, a22 = c.delta_kg_m2;
  // The inverse by its adjugate, one division: a Cholesky solve chains two
  // square roots and four divisions, whose latency was a third of a sampled
  // run's right-hand side (perf). det A = (I1 + m1 Lc1^2 + m2 L1^2)
  // (I2 + m2 Lc2^2) - (m2 L1 Lc2 cos q2)^2 > 0 at every q2 when the links'
  // own inertias are positive. (Its round-off differs from the Cholesky's:
  // the exact-model MBC's noise, which CVODE follows, takes 441 steps
  // instead of 315 on the paper's continuous run, docs/benchmarks.md.)
  const double inverse_det = 1 / (a11 * a22 - a21 * a21);
  return JointVector{(a22 * w(0) - a21 * w(1)) * inverse_det, (a11 * w(1) - a21 * w(0)) * inverse_det};
}

Point3 TwoLinkPlanarArm::tip_position(const JointVector& q) const {
  return point_in_plane(forward_kinematics(lengths_m_, two(q)));
}

TipJacobian TwoLinkPlanarArm::tip_jacobian(const JointVector& q) const {
  return jacobian_in_plane(PlanarJacobian(kinematic_jacobian(lengths_m_, two(q))));
}

std::vector<Point3> TwoLinkPlanarArm::joint_positions(const JointVector& q) const {
  return {Point3::Zero(), point_in_plane(lengths_m_(0) * along(q(0))), tip_position(q)};
}

RigidTorqueDerivatives TwoLinkPlanarArm::inverse_dynamics_rates(const JointReference& r) const {
  return rigid_torque_derivatives(inertia_, r);
}

// ---- any planar serial chain ----

PlanarSerialArm::PlanarSerialArm(std::vector<PlanarLink> links) : links_(std::move(links)) {
  IssueCollector issues;
  if (links_.empty()) issues.add("links", "[]", "must have at least one link");
  if (links_.size() > static_cast<std::size_t>(kMaxJoints)) {
    issues.add("links", std::to_string(links_.size()) + " links", "must have at most " + std::to_string(kMaxJoints));
  }
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const PlanarLink& link = links_[i];
    const std::string at = "links[" + std::to_string(i) + "].";
    issues.check_non_negative(at + "length_m", link.length_m);
    issues.check_non_negative(at + "com_distance_m", link.com_distance_m);
    issues.check_non_negative(at + "mass_kg", link.mass_kg);
    issues.check_non_negative(at + "inertia_kg_m2", link.inertia_kg_m2);
    // The last link's own inertia is all that resists its joint's turning when the others are still.
    if (link.mass_kg == 0 && link.inertia_kg_m2 == 0) {
      issues.add(at + "inertia_kg_m2", 0.0, "must be > 0 when mass_kg is 0 (the mass matrix would be singular)");
    }
  }
  issues.throw_if_any();
}

JointVector PlanarSerialArm::absolute_angles(const JointVector& q) const {
  JointVector theta(joint_count());
  double sum = 0;
  for (int i = 0; i < joint_count(); ++i) theta(i) = (sum += q(i));
  return theta;
}

PlanarJacobian PlanarSerialArm::com_jacobian(const JointVector& theta, int i) const {
  // p_i = sum_{l < i} L_l u(theta_l) + Lc_i u(theta_i), and d theta_l / d q_j = 1 for j <= l.
  PlanarJacobian j = PlanarJacobian::Zero(2, joint_count());
  for (int col = 0; col <= i; ++col) {
    for (int l = col; l < i; ++l) j.col(col) += links_[l].length_m * across(theta(l));
    j.col(col) += links_[i].com_distance_m * across(theta(i));
  }
  return j;
}

PlanarJacobian PlanarSerialArm::com_jacobian_derivative(const JointVector& theta, int i, int k) const {
  // d across(theta_l) / d q_k = -along(theta_l) when k <= l, else 0.
  PlanarJacobian d = PlanarJacobian::Zero(2, joint_count());
  for (int col = 0; col <= i; ++col) {
    for (int l = col; l < i; ++l) {
      if (k <= l) d.col(col) -= links_[l].length_m * along(theta(l));
    }
    if (k <= i) d.col(col) -= links_[i].com_distance_m * along(theta(i));
  }
  return d;
}

JointMatrix PlanarSerialArm::mass_matrix(const JointVector& q) const {
  const int n = joint_count();
  const JointVector theta = absolute_angles(q);
  JointMatrix a = JointMatrix::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const PlanarJacobian jv = com_jacobian(theta, i);
    a += links_[i].mass_kg * jv.transpose() * jv;
    // Link i turns at dtheta_i = dq_0 + .. + dq_i.
    a.topLeftCorner(i + 1, i + 1).array() += links_[i].inertia_kg_m2;
  }
  return a;
}

JointMatrix PlanarSerialArm::mass_matrix_derivative(const JointVector& q, int k) const {
  const int n = joint_count();
  const JointVector theta = absolute_angles(q);
  JointMatrix d = JointMatrix::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const PlanarJacobian jv = com_jacobian(theta, i);
    const PlanarJacobian djv = com_jacobian_derivative(theta, i, k);
    d += links_[i].mass_kg * (djv.transpose() * jv + jv.transpose() * djv);
  }
  return d;
}

JointVector PlanarSerialArm::bias_torque(const JointVector& q, const JointVector& dq) const {
  // c = dA/dt dq - 1/2 d(dq' A dq)/dq, dA/dt = sum_i dq_i dA/dq_i (Christoffel symbols of A).
  const int n = joint_count();
  JointMatrix a_dot = JointMatrix::Zero(n, n);
  JointVector half_gradient(n);
  for (int k = 0; k < n; ++k) {
    const JointMatrix d = mass_matrix_derivative(q, k);
    a_dot += dq(k) * d;
    half_gradient(k) = 0.5 * dq.dot(d * dq);
  }
  return a_dot * dq - half_gradient;
}

JointMatrix PlanarSerialArm::bias_torque_position_jacobian(const JointVector& q, const JointVector& dq) const {
  return central_differences(q, kBiasDifferenceStep_rad, [&](const JointVector& at) { return bias_torque(at, dq); });
}

JointMatrix PlanarSerialArm::bias_torque_velocity_jacobian(const JointVector& q, const JointVector& dq) const {
  // c = dA/dt dq - 1/2 g, g_k = dq' D_k dq (D_k = dA/dq_k): dc/d(dq) = dA/dt + M - M', column k of M = D_k dq.
  const int n = joint_count();
  JointMatrix a_dot = JointMatrix::Zero(n, n);
  JointMatrix m(n, n);
  for (int k = 0; k < n; ++k) {
    const JointMatrix d = mass_matrix_derivative(q, k);
    a_dot += dq(k) * d;
    m.col(k) = d * dq;
  }
  return a_dot + m - m.transpose();
}

Point3 PlanarSerialArm::tip_position(const JointVector& q) const { return joint_positions(q).back(); }

TipJacobian PlanarSerialArm::tip_jacobian(const JointVector& q) const {
  const int n = joint_count();
  const JointVector theta = absolute_angles(q);
  PlanarJacobian j = PlanarJacobian::Zero(2, n);
  for (int col = 0; col < n; ++col) {
    for (int l = col; l < n; ++l) j.col(col) += links_[l].length_m * across(theta(l));
  }
  return jacobian_in_plane(j);
}

std::vector<Point3> PlanarSerialArm::joint_positions(const JointVector& q) const {
  const JointVector theta = absolute_angles(q);
  std::vector<Point3> points{Point3::Zero()};
  for (int l = 0; l < joint_count(); ++l) {
    points.push_back(points.back() + point_in_plane(links_[l].length_m * along(theta(l))));
  }
  return points;
}

RigidTorqueDerivatives PlanarSerialArm::inverse_dynamics_rates(const JointReference& r) const {
  return planar_inverse_dynamics_rates(links_, r);
}

}  // namespace flextune
