#include "flextune/motor_speed_feedback.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "flextune/dynamics.hpp"

namespace flextune {
namespace {

/// S of an implicit law at `m`: torque(dq, w) with residual(dq, w) = 0, so
/// dGm/ddq = dG/ddq - dG/dw (dres/dw)^-1 dres/ddq at the root w, found by
/// Newton from w = 0 (`e` holds the law's answer there). MBC's residual is
/// affine in w but for the Coriolis terms, whose speed Jacobian moves S by
/// a sixth at the middle of the paper's move if w is left one step short.
/// False where dres/dw is singular (MBC: an eigenvalue of A^ kd / xi^ at 1)
/// or Newton does not converge.
bool implicit_slope(const Controller& controller, const Measurement& m, std::span<const double> xc, JointMatrix& slope,
                    ImplicitLawEvaluation& e) {
  JointVector w = JointVector::Zero(controller.joint_count());
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Eigen::PartialPivLU<JointMatrix> lu(e.residual_unknown_jacobian);
    if (!std::isfinite(lu.determinant()) || std::abs(lu.determinant()) < 1e-12) return false;
    const JointVector step = lu.solve(e.residual);
    w -= step;
    if (!w.allFinite()) return false;
    controller.implicit_form(m, xc, w, e);
    if (step.norm() <= 1e-14 * (1 + w.norm())) {
      const Eigen::PartialPivLU<JointMatrix> at_root(e.residual_unknown_jacobian);
      slope = e.torque_speed_jacobian - e.torque_unknown_jacobian * at_root.solve(e.residual_speed_jacobian);
      return slope.allFinite();
    }
  }
  return false;
}

}  // namespace

int MotorSpeedFeedback::joint_of_largest_excess() const {
  if (!ok) return -1;
  int best = 0;
  for (int i = 1; i < drive_damping_N_m_s_per_rad.size(); ++i) {
    if (excess_N_m_s_per_rad(i) > excess_N_m_s_per_rad(best)) best = i;
  }
  return best;
}

double MotorSpeedFeedback::excess_N_m_s_per_rad(int i) const {
  return law_slope_N_m_s_per_rad(i, i) - drive_damping_N_m_s_per_rad(i);
}

MotorSpeedFeedback motor_speed_feedback(const FlexibleJointPlant& plant, const Controller& controller, double t,
                                        std::span<const double> y, std::span<const double> xc) {
  const int n = plant.joint_count();
  const PlantState s = plant.unpack(y);
  const JointDrives& drives = plant.drives();
  MotorSpeedFeedback f;
  f.drive_damping_N_m_s_per_rad = drives.damping_N_m_s_per_rad + drives.viscous_friction_N_m_s_per_rad;
  Measurement m = plant.measurement(t, s);
  if (plant.reduced_order()) m.dq_rad_per_s = s.dqe;  // the loop's start: dq is not a state
  ImplicitLawEvaluation e;
  JointMatrix slope(n, n);
  // With Jm > 0 a run evaluates the law as an explicit one (evaluate_continuous_law): so here.
  if (plant.reduced_order() && controller.implicit_form(m, xc, JointVector::Zero(n), e)) {
    if (!implicit_slope(controller, m, xc, slope, e)) return f;
  } else {
    const ControlOutput out = controller.compute(m, xc);
    if (!out.ok || !out.torque_speed_jacobian.allFinite()) return f;
    slope = out.torque_speed_jacobian;
  }
  f.law_slope_N_m_s_per_rad = slope;
  if (!plant.reduced_order()) {
    // The plant's Fs tanh(dq / v_s) damps too, steeply near dq = 0.
    const double v_s = plant.settings().dry_friction_velocity_scale_rad_per_s;
    const JointMatrix dry = friction_torque_velocity_jacobian(drives.dry_friction_N_m, JointVector::Zero(n), s.dq, v_s);
    f.drive_damping_N_m_s_per_rad += dry.diagonal();
    const JointMatrix loop = plant.settings().motor_inertia_kg_m2.cwiseInverse().asDiagonal() *
                             (slope - JointMatrix(f.drive_damping_N_m_s_per_rad.asDiagonal()));
    const Eigen::EigenSolver<JointMatrix> eigen(loop, false);
    if (eigen.info() != Eigen::Success) return f;
    f.growth_rate_per_s = eigen.eigenvalues().real().maxCoeff();
  }
  f.ok = std::isfinite(f.growth_rate_per_s);
  return f;
}

}  // namespace flextune
