#include "flextune/algebraic_loop.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "flextune/dynamics.hpp"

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

/// Whether the Newton step just taken leaves the loop converged without
/// evaluating the law at its result: the residual over its tolerance
/// (`scaled_residual`, after `last_scaled_residual` one step before) shows
/// the contraction rho per step, which predicts the next as rho times this
/// one; that must be a tenth of the tolerance, and the iteration clearly
/// contracting. Newton with the law's Jacobians (exact but for the Coriolis
/// terms' pose, rounded: ArmModel) contracts by about 1e-4 per step, so this
/// saves the last, confirming evaluation of the law at almost every solve.
bool is_last_step(double scaled_residual, double last_scaled_residual) {
  const double rho = scaled_residual / last_scaled_residual;
  return rho < 0.1 && rho * scaled_residual <= 0.1;
}

/// Whether the law's dry-friction signs (where it has dry friction feedback
/// `fs_hat`) and the dead zone's branches are the same after the step as
/// before, the drive torque moving by `torque_change` (N m): a step across a
/// kink is not the linear one the acceptance assumes.
template <class Joint>
bool same_branches(const Joint& before, const Joint& after, const Joint& fs_hat, const Joint& drive,
                   const Joint& torque_change, const Joint& net_coulomb) {
  for (int i = 0; i < before.size(); ++i) {
    if (fs_hat(i) != 0 && friction_sign(before(i), 0) != friction_sign(after(i), 0)) return false;
    const double r0 = drive(i), r1 = drive(i) + torque_change(i), f = net_coulomb(i);
    if (net_dead_zone(r0, f).second != net_dead_zone(r1, f).second) return false;
    if (f != 0 && ((r0 > 0) != (r1 > 0))) return false;
  }
  return true;
}

/// The loop's types for N joints (N = 2, or Eigen::Dynamic up to kMaxJoints):
/// fixed sizes for the paper's arm keep its hot path unrolled, as the plant's
/// right-hand side does (plant.cpp, derivative_of).
template <int N>
struct LoopTypes {
  static constexpr int kMax = N == Eigen::Dynamic ? kMaxJoints : N;
  static constexpr int kUnknowns = N == Eigen::Dynamic ? Eigen::Dynamic : 2 * N;
  using Joint = Eigen::Matrix<double, N, 1, 0, kMax, 1>;
  using JointSquare = Eigen::Matrix<double, N, N, 0, kMax, kMax>;
  using Unknowns = Eigen::Matrix<double, kUnknowns, 1, 0, 2 * kMax, 1>;
  using UnknownSquare = Eigen::Matrix<double, kUnknowns, kUnknowns, 0, 2 * kMax, 2 * kMax>;
};

template <int N>
LoopSolution solve_loop_of(const FlexibleJointPlant& plant, const Controller& controller, double t,
                           std::span<const double> y, std::span<const double> xc, const JointVector& guess) {
  using T = LoopTypes<N>;
  using Joint = typename T::Joint;
  using JointSquare = typename T::JointSquare;
  const int n = plant.joint_count();
  const JointDrives& drives = plant.drives();
  const Joint k = drives.stiffness_N_m_per_rad, xi = drives.damping_N_m_s_per_rad, fs = drives.dry_friction_N_m,
              fv = drives.viscous_friction_N_m_s_per_rad;
  const Joint fs_hat = controller.dry_friction_feedback();
  const PlantState s = plant.unpack(y);
  // Plant: dq = dz(G_smooth + r_static, Fs - Fs^) / (xi + Fv), where
  // G_smooth is the law's torque without its Fs^ sign(dq) term.
  const Joint r_static = -k.cwiseProduct(Joint(s.q - s.qe)) + xi.cwiseProduct(Joint(s.dqe));
  const Joint net_coulomb = fs - fs_hat;
  const Joint gain = (xi + fv).cwiseInverse();

  LoopSolution sol{plant.measurement(t, s), ControlOutput(n)};  // dq: the loop's unknown
  const auto at_speed = [&](const auto& dq) {
    Measurement m = sol.measurement;
    m.dq_rad_per_s = dq;
    return m;
  };
  const JointVector zero = JointVector::Zero(n);
  // Unknowns x = [dq; w]: w is the law's internal unknown when it has one.
  typename T::Unknowns x = T::Unknowns::Zero(2 * n);
  if (guess.allFinite()) x.template head<N>(n) = guess;
  // One evaluation at the guessed speed and w = 0 both asks whether the law
  // is implicit and, when it is, starts its unknown from one Newton step
  // there (skipped where that step is singular; the joint iteration is not).
  ImplicitLawEvaluation start;
  const bool implicit = controller.implicit_form(at_speed(x.template head<N>(n)), xc, zero, start);
  if (implicit) {
    const JointSquare dres_dw = start.residual_unknown_jacobian;
    const double det = dres_dw.determinant();
    if (std::isfinite(det) && std::abs(det) > 1e-12) {
      const Joint w = -dres_dw.inverse() * Joint(start.residual);
      if (w.allFinite()) x.template segment<N>(n, n) = w;
    }
  }

  // The convergence test's two measures, each over its tolerance: the
  // speed's inconsistency (rad/s) and the law's residual (N m).
  double last_scaled_residual = 0;
  for (sol.iterations = 1; sol.iterations <= 40; ++sol.iterations) {
    const Measurement m = at_speed(x.template head<N>(n));
    Joint torque, law_residual = Joint::Zero(n);
    JointSquare dg_ddq, dg_dw = JointSquare::Zero(n, n), dres_ddq = JointSquare::Zero(n, n),
                        dres_dw = JointSquare::Identity(n, n);
    ControlOutput out(n);
    if (implicit) {
      ImplicitLawEvaluation e;
      controller.implicit_form(m, xc, x.template segment<N>(n, n), e);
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
    Joint sign(n);
    for (int i = 0; i < n; ++i) sign(i) = friction_sign(x(i), 0);
    const Joint g_smooth = torque - fs_hat.cwiseProduct(sign);
    if (!g_smooth.allFinite() || !law_residual.allFinite()) return sol;
    Joint phi(n), slope(n);
    for (int i = 0; i < n; ++i) {
      const auto [value, dvalue] = net_dead_zone(g_smooth(i) + r_static(i), net_coulomb(i));
      phi(i) = value * gain(i);
      slope(i) = dvalue * gain(i);
    }
    typename T::Unknowns residual(2 * n);
    residual << x.template head<N>(n) - phi, law_residual;
    // Converged when the speed is consistent to round-off and the law's
    // residual (N m) is negligible against the torque.
    const double speed_tolerance = 1e-12 * (1 + x.template head<N>(n).norm());
    const double law_tolerance = 1e-11 * (1 + torque.norm());
    const double scaled_residual = std::max(residual.template head<N>(n).norm() / speed_tolerance,
                                            law_residual.norm() / law_tolerance);
    if (scaled_residual <= 1) {
      out.ok = true;
      sol.measurement.dq_rad_per_s = x.template head<N>(n);
      sol.output = out;
      sol.converged = true;
      return sol;
    }
    const JointSquare speed_block = JointSquare::Identity(n, n) - slope.asDiagonal() * dg_ddq;
    typename T::Unknowns step = T::Unknowns::Zero(2 * n);
    if (implicit) {
      typename T::UnknownSquare jac(2 * n, 2 * n);
      jac.template topLeftCorner<N, N>(n, n) = speed_block;
      jac.template topRightCorner<N, N>(n, n) = -(slope.asDiagonal() * dg_dw);
      jac.template bottomLeftCorner<N, N>(n, n) = dres_ddq;
      jac.template bottomRightCorner<N, N>(n, n) = dres_dw;
      const Eigen::PartialPivLU<typename T::UnknownSquare> lu(jac);
      const double det = lu.determinant();
      if (!std::isfinite(det) || std::abs(det) < 1e-14) return sol;
      step = lu.solve(residual);
    } else {
      // No unknown of the law's: its rows are the identity and its residual
      // zero, so the speed block alone (n x n, not 2n x 2n) gives the step.
      const Eigen::PartialPivLU<JointSquare> lu(speed_block);
      const double det = lu.determinant();
      if (!std::isfinite(det) || std::abs(det) < 1e-14) return sol;
      step.template head<N>(n) = lu.solve(Joint(residual.template head<N>(n)));
    }
    const Joint before = x.template head<N>(n);
    x -= step;
    if (!x.allFinite()) return sol;
    if (last_scaled_residual > 0 && is_last_step(scaled_residual, last_scaled_residual)) {
      const Joint torque_change =
          -(dg_ddq * Joint(step.template head<N>(n)) + dg_dw * Joint(step.template segment<N>(n, n)));
      if (same_branches(before, Joint(x.template head<N>(n)), fs_hat, Joint(g_smooth + r_static), torque_change,
                        net_coulomb)) {
        // Accepted without evaluating the law once more: the torque moves with
        // the step along the law's Jacobians; the link estimate stays (a law's
        // is a function of its angles and state, ImplicitLawEvaluation).
        out.torque_N_m += torque_change;
        out.ok = true;
        sol.measurement.dq_rad_per_s = x.template head<N>(n);
        sol.output = out;
        sol.converged = true;
        sol.predicted = true;
        return sol;
      }
    }
    last_scaled_residual = scaled_residual;
  }
  return sol;
}

}  // namespace

LoopSolution solve_motor_speed_loop(const FlexibleJointPlant& plant, const Controller& controller, double t,
                                    std::span<const double> y, std::span<const double> xc, const JointVector& guess) {
  // Fixed sizes for two joints (the paper's arm) and six (the common industrial arm).
  if (plant.joint_count() == 2) return solve_loop_of<2>(plant, controller, t, y, xc, guess);
  if (plant.joint_count() == 6) return solve_loop_of<6>(plant, controller, t, y, xc, guess);
  return solve_loop_of<Eigen::Dynamic>(plant, controller, t, y, xc, guess);
}

LoopSolution evaluate_continuous_law(const FlexibleJointPlant& plant, const Controller& controller, double t,
                                     std::span<const double> y, std::span<const double> xc) {
  const PlantState ps = plant.unpack(y);
  if (plant.reduced_order()) return solve_motor_speed_loop(plant, controller, t, y, xc, ps.dqe);
  LoopSolution sol{plant.measurement(t, ps), ControlOutput(plant.joint_count())};
  sol.output = controller.compute(sol.measurement, xc);
  sol.converged = sol.output.ok;
  return sol;
}

}  // namespace flextune
