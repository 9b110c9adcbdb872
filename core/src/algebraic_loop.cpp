#include "flextune/algebraic_loop.hpp"

#include <cmath>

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

}  // namespace

LoopSolution solve_motor_speed_loop(const FlexibleJointPlant& plant, const Controller& controller, double t,
                                    std::span<const double> y, std::span<const double> xc, const Vec2& guess) {
  const RobotModel& robot = plant.robot();
  const Vec2 k = robot.stiffness(), xi = robot.damping(), fs = robot.dry_friction(), fv = robot.viscous_friction();
  const Vec2 fs_hat = controller.dry_friction_feedback();
  const PlantState s = plant.unpack(y);
  // r = Gm_smooth(dq) - k (q - qe) + xi dqe, net Coulomb level Fs - Fs^.
  const Vec2 r_static = -k.cwiseProduct(s.q - s.qe) + xi.cwiseProduct(s.dqe);
  const Vec2 net_coulomb = fs - fs_hat;
  const Vec2 gain = (xi + fv).cwiseInverse();

  LoopSolution sol;
  sol.measurement.t_s = t;
  sol.measurement.q_rad = s.q;
  auto smooth_torque = [&](const Vec2& dq, ControlOutput* full) {
    Measurement m{t, s.q, dq};
    ControlOutput out = controller.compute(m, xc);
    if (full) *full = out;
    Vec2 sign{friction_sign(dq(0), 0), friction_sign(dq(1), 0)};
    return Vec2(out.torque_N_m - fs_hat.cwiseProduct(sign));
  };

  Vec2 x = guess.allFinite() ? guess : Vec2::Zero();
  for (sol.iterations = 1; sol.iterations <= 40; ++sol.iterations) {
    ControlOutput out;
    const Vec2 g = smooth_torque(x, &out);
    if (!out.ok || !g.allFinite()) return sol;
    Vec2 phi, slope;
    for (int i = 0; i < 2; ++i) {
      const auto [value, dvalue] = net_dead_zone(g(i) + r_static(i), net_coulomb(i));
      phi(i) = value * gain(i);
      slope(i) = dvalue * gain(i);
    }
    const Vec2 residual = x - phi;
    if (residual.norm() <= 1e-12 * (1 + x.norm())) {
      sol.measurement.dq_rad_per_s = x;
      sol.output = out;
      sol.converged = true;
      return sol;
    }
    // J = I - diag(slope) dG/ddq, dG/ddq by forward differences (G is smooth).
    Mat2 dg;
    for (int j = 0; j < 2; ++j) {
      Vec2 xp = x;
      const double h = 1e-7 * (1 + std::abs(x(j)));
      xp(j) += h;
      dg.col(j) = (smooth_torque(xp, nullptr) - g) / h;
    }
    const Mat2 jac = Mat2::Identity() - slope.asDiagonal() * dg;
    const Eigen::PartialPivLU<Mat2> lu(jac);
    if (!std::isfinite(lu.determinant()) || std::abs(lu.determinant()) < 1e-14) return sol;
    x -= lu.solve(residual);
    if (!x.allFinite()) return sol;
  }
  return sol;
}

}  // namespace flextune
