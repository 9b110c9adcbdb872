#include "flextune/algebraic_loop.hpp"

#include <cmath>
#include <utility>

namespace flextune {
namespace {

/// Generalised dead zone: for net Coulomb level f >= 0 the usual dz(r, f);
/// for f < 0 (friction over-compensated) the branch with the sign of r.
std::pair<double, double> net_dead_zone(double r, double f) {
  if (f >= 0) {
    if (r > f) return {r - f, 1.0};
    if (r < -f) return {r + f, 1.0};
    return {0.0, 0.0};
  }
  if (r > 0) return {r - f, 1.0};
  if (r < 0) return {r + f, 1.0};
  return {0.0, 1.0};
}

using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

}  // namespace

LoopSolution solve_motor_speed_loop(const FlexibleJointPlant& plant, const Controller& controller, double t,
                                    std::span<const double> y, std::span<const double> xc, const Vec2& guess) {
  const JointDrives& drives = plant.drives();
  const Vec2 k = drives.stiffness_N_m_per_rad, xi = drives.damping_N_m_s_per_rad, fs = drives.dry_friction_N_m,
             fv = drives.viscous_friction_N_m_s_per_rad;
  const Vec2 fs_hat = controller.dry_friction_feedback();
  const PlantState s = plant.unpack(y);
  // Plant: dq = dz(G_smooth + r_static, Fs - Fs^) / (xi + Fv), where
  // G_smooth is the law's torque without its Fs^ sign(dq) term.
  const Vec2 r_static = -k.cwiseProduct(s.q - s.qe) + xi.cwiseProduct(s.dqe);
  const Vec2 net_coulomb = fs - fs_hat;
  const Vec2 gain = (xi + fv).cwiseInverse();

  LoopSolution sol;
  sol.measurement = plant.measurement(t, s);  // dq: the loop's unknown
  const auto at_speed = [&](const Vec2& dq) {
    Measurement m = sol.measurement;
    m.dq_rad_per_s = dq;
    return m;
  };
  // Unknowns x = [dq; w]: w is the law's internal unknown when it has one.
  ImplicitLawEvaluation probe;
  const bool implicit = controller.implicit_form(at_speed(Vec2::Zero()), xc, Vec2::Zero(), probe);
  Vec4 x = Vec4::Zero();
  if (guess.allFinite()) x.head<2>() = guess;
  if (implicit) {
    // Start the law's unknown from one Newton step at the guessed speed
    // (skipped where that step is singular; the joint iteration is not).
    ImplicitLawEvaluation e;
    controller.implicit_form(at_speed(x.head<2>()), xc, Vec2::Zero(), e);
    const double det = e.residual_unknown_jacobian.determinant();
    if (std::isfinite(det) && std::abs(det) > 1e-12) {
      const Vec2 w = -e.residual_unknown_jacobian.inverse() * e.residual;
      if (w.allFinite()) x.tail<2>() = w;
    }
  }

  for (sol.iterations = 1; sol.iterations <= 40; ++sol.iterations) {
    const Measurement m = at_speed(x.head<2>());
    Vec2 torque, law_residual = Vec2::Zero();
    Mat2 dg_ddq, dg_dw = Mat2::Zero(), dres_ddq = Mat2::Zero(), dres_dw = Mat2::Identity();
    ControlOutput out;
    if (implicit) {
      ImplicitLawEvaluation e;
      controller.implicit_form(m, xc, x.tail<2>(), e);
      torque = e.torque_N_m;
      dg_ddq = e.torque_speed_jacobian;
      dg_dw = e.torque_unknown_jacobian;
      law_residual = e.residual;
      dres_ddq = e.residual_speed_jacobian;
      dres_dw = e.residual_unknown_jacobian;
      out.torque_N_m = e.torque_N_m;
      out.link_estimate_rad = e.link_estimate_rad;
    } else {
      out = controller.compute(m, xc);
      if (!out.ok) return sol;
      torque = out.torque_N_m;
      dg_ddq = out.torque_speed_jacobian;
    }
    const Vec2 sign{friction_sign(x(0), 0), friction_sign(x(1), 0)};
    const Vec2 g_smooth = torque - fs_hat.cwiseProduct(sign);
    if (!g_smooth.allFinite() || !law_residual.allFinite()) return sol;
    Vec2 phi, slope;
    for (int i = 0; i < 2; ++i) {
      const auto [value, dvalue] = net_dead_zone(g_smooth(i) + r_static(i), net_coulomb(i));
      phi(i) = value * gain(i);
      slope(i) = dvalue * gain(i);
    }
    Vec4 residual;
    residual << x.head<2>() - phi, law_residual;
    // Converged when the speed is consistent to round-off and the law's
    // residual (N m) is negligible against the torque.
    if ((x.head<2>() - phi).norm() <= 1e-12 * (1 + x.head<2>().norm()) &&
        law_residual.norm() <= 1e-11 * (1 + torque.norm())) {
      out.ok = true;
      sol.measurement.dq_rad_per_s = x.head<2>();
      sol.output = out;
      sol.converged = true;
      return sol;
    }
    Mat4 jac = Mat4::Identity();
    jac.topLeftCorner<2, 2>() = Mat2::Identity() - slope.asDiagonal() * dg_ddq;
    if (implicit) {
      jac.topRightCorner<2, 2>() = -(slope.asDiagonal() * dg_dw);
      jac.bottomLeftCorner<2, 2>() = dres_ddq;
      jac.bottomRightCorner<2, 2>() = dres_dw;
    }
    const Eigen::PartialPivLU<Mat4> lu(jac);
    const double det = lu.determinant();
    if (!std::isfinite(det) || std::abs(det) < 1e-14) return sol;
    x -= lu.solve(residual);
    if (!x.allFinite()) return sol;
  }
  return sol;
}

LoopSolution evaluate_continuous_law(const FlexibleJointPlant& plant, const Controller& controller, double t,
                                     std::span<const double> y, std::span<const double> xc) {
  const PlantState ps = plant.unpack(y);
  if (plant.reduced_order()) return solve_motor_speed_loop(plant, controller, t, y, xc, ps.dqe);
  LoopSolution sol;
  sol.measurement = plant.measurement(t, ps);
  sol.output = controller.compute(sol.measurement, xc);
  sol.converged = sol.output.ok;
  return sol;
}

}  // namespace flextune
