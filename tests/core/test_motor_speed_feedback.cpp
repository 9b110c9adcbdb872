// The law's motor-speed feedback against the drive's damping
// (motor_speed_feedback.hpp), checked against known answers: MBC's slope at
// rest in closed form, every law's slope against central differences of its
// own torque, and the sign of the motor speeds' own loop with motor inertia.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <vector>

#include "flextune/motor_speed_feedback.hpp"
#include "flextune/prepared_law.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

constexpr int kJoints = 2;

/// The paper's law `kind` at t_r5% = `tr5_s`, continuous, with motor inertia `jm` (kg m^2).
PreparedLaw paper_law(LawKind kind, double tr5_s, double jm = 0) {
  Scenario s = test::paper_scenario(kind, tr5_s);
  s.timing.mode = TimingMode::continuous;
  s.plant.motor_inertia_kg_m2 = JointVector::Constant(kJoints, jm);
  return prepare_law(s, 0);
}

struct PackedState {
  std::vector<double> plant;
  std::vector<double> controller;
};

/// The plant at `s` and the law's state at rest.
PackedState packed(const PreparedLaw& p, const PlantState& s) {
  PackedState y{std::vector<double>(static_cast<size_t>(p.plant.state_size())),
                std::vector<double>(static_cast<size_t>(p.controller->state_size()))};
  p.plant.pack(s, y.plant);
  p.controller->initial_state(y.controller);
  return y;
}

/// A moving state half-way through the paper's move, the motor 0.3 rad/s ahead
/// of the link (clear of the plant's steep tanh(dq / 1e-4) near rest).
PlantState moving_state(const PreparedLaw& p) {
  const JointReference r = p.move.at(p.move.start_time_s() + 0.5 * p.move.duration_s());
  PlantState s = p.plant.at_rest(r.q_rad);
  s.dqe = r.dq_rad_per_s;
  if (!p.plant.reduced_order()) s.dq = r.dq_rad_per_s + JointVector::Constant(kJoints, 0.3);
  return s;
}

TEST(MotorSpeedFeedback, MbcAtRestHasTheClosedFormSlope) {
  // At rest c^'s speed Jacobian is zero, so residual = Ge^ - A^ u with
  // d residual/d dq = M = A^ kd and d residual/d Ge^ = I - M / xi^:
  // S = -(I - M Xi^-1)^-1 M + Fv^, above xi + Fv on joint 1 by about
  // xi^2 / (M - xi) (DESIGN.md 6.3).
  const PreparedLaw p = paper_law(LawKind::mbc, 0.0143);
  const PlantState s = p.plant.at_rest(test::paper_start());
  const PackedState y = packed(p, s);
  const MotorSpeedFeedback f = motor_speed_feedback(p.plant, *p.controller, 0.0, y.plant, y.controller);
  ASSERT_TRUE(f.ok);

  const JointMatrix a = p.model.arm->mass_matrix(s.qe);
  const JointVector kd = JointVector::Constant(kJoints, 2 * 5 / 0.0143);
  const JointMatrix m = a * kd.asDiagonal();
  const JointMatrix i_minus = JointMatrix::Identity(kJoints, kJoints) - m * p.model.damping.cwiseInverse().asDiagonal();
  const JointMatrix expected = -i_minus.inverse() * m + JointMatrix(p.model.viscous_friction.asDiagonal());
  EXPECT_LT((f.law_slope_N_m_s_per_rad - expected).norm(), 1e-9 * expected.norm())
      << "S =\n" << f.law_slope_N_m_s_per_rad << "\nexpected\n" << expected;
  EXPECT_NEAR(f.drive_damping_N_m_s_per_rad(0), test::kXi1 + test::kFv1, 1e-12);
  EXPECT_GT(f.excess_N_m_s_per_rad(0), 0);
  EXPECT_EQ(f.growth_rate_per_s, 0);  // Jm = 0: the speed is not a state
}

/// Central differences of the law's torque in the measured motor speed (N m s/rad).
JointMatrix torque_speed_differences(const PreparedLaw& p, const PlantState& s, std::span<const double> xc) {
  constexpr double kStep_rad_per_s = 1e-6;
  Measurement m = p.plant.measurement(0.3, s);
  if (p.plant.reduced_order()) m.dq_rad_per_s = s.dqe;
  // MBC with Jm = 0 is implicit: its Ge^ solved for each speed by Newton.
  const auto torque_at = [&](const Measurement& at) -> JointVector {
    ImplicitLawEvaluation e;
    JointVector w = JointVector::Zero(kJoints);
    if (!p.controller->implicit_form(at, xc, w, e)) return p.controller->compute(at, xc).torque_N_m;
    for (int k = 0; k < 20; ++k) {
      w -= e.residual_unknown_jacobian.partialPivLu().solve(e.residual);
      p.controller->implicit_form(at, xc, w, e);
    }
    return e.torque_N_m;
  };
  JointMatrix d(kJoints, kJoints);
  for (int j = 0; j < kJoints; ++j) {
    Measurement up = m, down = m;
    up.dq_rad_per_s(j) += kStep_rad_per_s;
    down.dq_rad_per_s(j) -= kStep_rad_per_s;
    d.col(j) = (torque_at(up) - torque_at(down)) / (2 * kStep_rad_per_s);
  }
  return d;
}

TEST(MotorSpeedFeedback, EveryLawsSlopeIsTheDifferenceOfItsTorque) {
  for (const LawKind kind : {LawKind::mbc, LawKind::rigid, LawKind::feedforward_pd, LawKind::composite,
                             LawKind::torque_feedback, LawKind::flatness}) {
    for (const double jm : {0.0, 1e-3}) {
      const PreparedLaw p = paper_law(kind, 0.1, jm);
      const PlantState s = moving_state(p);
      const PackedState y = packed(p, s);
      const MotorSpeedFeedback f = motor_speed_feedback(p.plant, *p.controller, 0.3, y.plant, y.controller);
      ASSERT_TRUE(f.ok) << law_name(kind) << " Jm " << jm;
      const JointMatrix expected = torque_speed_differences(p, s, y.controller);
      EXPECT_LT((f.law_slope_N_m_s_per_rad - expected).norm(), 1e-6 * (1 + expected.norm()))
          << law_name(kind) << " Jm " << jm << "\nS =\n" << f.law_slope_N_m_s_per_rad << "\ndifferences\n" << expected;
    }
  }
}

TEST(MotorSpeedFeedback, WithMotorInertiaMbcsSpeedLoopGrowsAndFeedforwardsDecays) {
  // Jm ddq = (S - D) dq: MBC's slope outweighs the drive's damping (the
  // motor runs away, Divergence.MbcWithMotorInertiaInContinuousTimeIsUnstable),
  // feedforward + PD's -Kd adds to it.
  for (const double tr5 : {0.0143, 0.1}) {
    const PreparedLaw mbc = paper_law(LawKind::mbc, tr5, 1e-3);
    const PackedState ym = packed(mbc, moving_state(mbc));
    const MotorSpeedFeedback fm = motor_speed_feedback(mbc.plant, *mbc.controller, 0.3, ym.plant, ym.controller);
    ASSERT_TRUE(fm.ok);
    EXPECT_GT(fm.growth_rate_per_s, 0) << tr5;
    const JointMatrix loop = 1e3 * (fm.law_slope_N_m_s_per_rad - JointMatrix(fm.drive_damping_N_m_s_per_rad.asDiagonal()));
    EXPECT_NEAR(fm.growth_rate_per_s, Eigen::EigenSolver<JointMatrix>(loop).eigenvalues().real().maxCoeff(),
                1e-9 * fm.growth_rate_per_s);
  }
  const PreparedLaw ff = paper_law(LawKind::feedforward_pd, 0.103, 1e-3);
  const PackedState yf = packed(ff, moving_state(ff));
  const MotorSpeedFeedback f = motor_speed_feedback(ff.plant, *ff.controller, 0.3, yf.plant, yf.controller);
  ASSERT_TRUE(f.ok);
  EXPECT_LT(f.growth_rate_per_s, 0);
  EXPECT_LT(f.excess_N_m_s_per_rad(f.joint_of_largest_excess()), 0);
}

}  // namespace
}  // namespace flextune
