// The laws on any arm (issue 14 point 5): MBC, rigid computed torque,
// feedforward + PD, composite and torque feedback take A^, c^ and their
// Jacobians from the model's ArmModel; the flatness law stays written for
// the paper's two links and refuses any other arm. Checked here: the paper's
// arm as a general chain gives the same torques as the closed forms; on a
// three-link arm rigid computed torque is the exact inverse dynamics, MBC
// solves its loop with a Jacobian that matches differences, the Jm = 0
// torque/speed loop solves for three joints, and in closed loop MBC removes
// the deflection error that rigid computed torque leaves.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "flextune/algebraic_loop.hpp"
#include "flextune/controller.hpp"
#include "flextune/errors.hpp"
#include "flextune/flatness_controller.hpp"
#include "flextune/gains.hpp"
#include "flextune/law_registry.hpp"
#include "flextune/mbc_controller.hpp"
#include "flextune/plant.hpp"
#include "flextune/rigid_controller.hpp"
#include "paper_robot.hpp"
#include "planar_arms.hpp"

namespace flextune {
namespace {

/// The three-link arm's model: exact, with its drives, or `friction` off.
ControllerModel three_link_model(bool friction) {
  const JointDrives d = test::three_link_drives(1.0, friction);
  ControllerModel m;
  m.arm = test::three_link_arm();
  m.stiffness = d.stiffness_N_m_per_rad;
  m.damping = d.damping_N_m_s_per_rad;
  m.dry_friction = d.dry_friction_N_m;
  m.viscous_friction = d.viscous_friction_N_m_s_per_rad;
  return m;
}

PointToPointMove three_link_move() {
  // Limits per joint (rad/s, rad/s^2): the outer joints are lighter and faster.
  return PointToPointMove({0.0, 0.3, -0.2}, {1.0, -0.5, 0.6}, {3.0, 4.0, 6.0}, {10.0, 15.0, 20.0});
}

/// eq. 9 for `joints` joints: kp = wd^2, kd = 2 wd, wd = 5 / t_r5% (1/s).
AccelerationGains acceleration_gains_for(double tr5_s, int joints) {
  const double wd = 5.0 / tr5_s;
  return {JointVector::Constant(joints, wd * wd), JointVector::Constant(joints, 2 * wd)};
}

TEST(LawsOfAnyArm, ThePapersArmAsAChainGivesTheSameTorques) {
  const RobotModel robot(test::paper_robot_parameters());
  ModelErrorPercent error;  // no inertia error: the chain has no scale
  error.stiffness = 7;
  error.damping = -4;
  error.friction = 12;
  const ControllerModel closed = make_controller_model(robot, error);
  ControllerModel chain = closed;
  chain.arm = test::paper_chain();
  const PointToPointMove move = test::paper_move();
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> angle(-kPi, kPi), speed(-3, 3), deflection(-1e-3, 1e-3), torque(-50, 50);
  for (const LawKind kind : {LawKind::mbc, LawKind::rigid, LawKind::feedforward_pd, LawKind::composite,
                             LawKind::torque_feedback}) {
    const Gains gains = law_descriptor(kind).gain_rule == GainRule::computed_torque
                            ? computed_torque_gains(0.05)
                            : Gains{Vec2{3000.0, 800.0}, Vec2{60.0, 15.0}};
    const auto a = make_controller(kind, closed, gains, move);
    const auto b = make_controller(kind, chain, gains, move);
    ASSERT_EQ(a->state_size(), b->state_size());
    for (int trial = 0; trial < 200; ++trial) {
      Measurement m(move.start_time_s() + 0.3 * trial / 200.0, {angle(rng), angle(rng)}, {speed(rng), speed(rng)});
      m.link_q_rad = m.q_rad + JointVector{deflection(rng), deflection(rng)};
      m.link_dq_rad_per_s = {speed(rng), speed(rng)};
      m.joint_torque_N_m = {torque(rng), torque(rng)};
      std::vector<double> state(static_cast<size_t>(a->state_size()));
      for (auto& x : state) x = deflection(rng);
      const ControlOutput ca = a->compute(m, state), cb = b->compute(m, state);
      ASSERT_EQ(ca.ok, cb.ok) << law_name(kind);
      if (!ca.ok) continue;
      const double scale = 1 + ca.torque_N_m.norm();
      EXPECT_LT((ca.torque_N_m - cb.torque_N_m).norm(), 1e-9 * scale) << law_name(kind) << " trial " << trial;
      EXPECT_LT((ca.torque_speed_jacobian - cb.torque_speed_jacobian).norm(),
                1e-9 * (1 + ca.torque_speed_jacobian.norm()))
          << law_name(kind);
      EXPECT_LT((ca.link_estimate_rad - cb.link_estimate_rad).norm(), 1e-12) << law_name(kind);
    }
  }
}

TEST(LawsOfAnyArm, RigidComputedTorqueOnThreeLinksIsTheInverseDynamics) {
  // With an exact model on rigid links, A^-1 (G - c - friction) = u: the
  // law's whole point (eq. 9), here through the arm's own Cholesky solve.
  const ControllerModel model = three_link_model(true);
  const PointToPointMove move = three_link_move();
  const AccelerationGains gains = acceleration_gains_for(0.05, 3);
  const RigidController law(model, gains, move);
  ASSERT_EQ(law.joint_count(), 3);
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> angle(-kPi, kPi), speed(-3, 3);
  for (int trial = 0; trial < 100; ++trial) {
    const double t = move.duration_s() * trial / 100.0;
    const Measurement m(t, {angle(rng), angle(rng), angle(rng)}, {speed(rng), speed(rng), speed(rng)});
    const JointReference r = move.at(t);
    const JointVector u = r.ddq_rad_per_s2 + gains.kp_per_s2.cwiseProduct(r.q_rad - m.q_rad) +
                          gains.kd_per_s.cwiseProduct(r.dq_rad_per_s - m.dq_rad_per_s);
    const ControlOutput out = law.compute(m, {});
    const JointVector friction = friction_torque(model.dry_friction, model.viscous_friction, m.dq_rad_per_s);
    const JointVector accel = model.arm->link_acceleration(m.q_rad, m.dq_rad_per_s, out.torque_N_m - friction);
    EXPECT_LT((accel - u).norm(), 1e-9 * (1 + u.norm())) << "trial " << trial;
  }
}

TEST(LawsOfAnyArm, MbcOnThreeLinksSolvesItsLoopWithAJacobianThatMatchesDifferences) {
  const ControllerModel model = three_link_model(true);
  const PointToPointMove move = three_link_move();
  const MbcController law(model, acceleration_gains_for(0.05, 3), move, DeflectionRate::implicit);
  ASSERT_EQ(law.state_size(), 3);
  const std::vector<double> state{2e-4, -5e-4, 8e-4};  // d^ (rad)
  // Near the reference, as in tracking, with speeds away from 0 (no Fs^ sign change).
  const JointReference r = move.at(0.2);
  const Measurement m(0.2, r.q_rad + JointVector{3e-3, -2e-3, 4e-3}, r.dq_rad_per_s + JointVector{0.05, -0.04, 0.03});
  ASSERT_GT(m.dq_rad_per_s.cwiseAbs().minCoeff(), 0.1);
  const ControlOutput out = law.compute(m, state);
  ASSERT_TRUE(out.ok);
  // Its defining residual at the torque it returns: Ge^ = G - friction.
  const JointVector ge = out.torque_N_m - friction_torque(model.dry_friction, model.viscous_friction, m.dq_rad_per_s);
  ImplicitLawEvaluation e;
  ASSERT_TRUE(law.implicit_form(m, state, ge, e));
  EXPECT_LT(e.residual.norm(), 1e-10 * (1 + out.torque_N_m.norm()));
  // d torque / d dq by central differences (N m s/rad).
  const double h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    Measurement up = m, down = m;
    up.dq_rad_per_s(j) += h;
    down.dq_rad_per_s(j) -= h;
    const JointVector column = (law.compute(up, state).torque_N_m - law.compute(down, state).torque_N_m) / (2 * h);
    EXPECT_LT((column - out.torque_speed_jacobian.col(j)).norm(), 1e-6 * (1 + column.norm())) << "joint " << j;
  }
}

TEST(LawsOfAnyArm, TheJm0TorqueSpeedLoopSolvesForThreeJoints) {
  // The plant with Jm = 0: the motor speed the loop returns is the one the
  // plant's dead zone gives for the law's torque at that speed.
  const FlexibleJointPlant plant(test::three_link_arm(), test::three_link_drives(1.0, true),
                                 PlantSettings{JointVector::Zero(3)});
  const ControllerModel model = three_link_model(true);
  const PointToPointMove move = three_link_move();
  const MbcController mbc(model, acceleration_gains_for(0.05, 3), move, DeflectionRate::implicit);
  const RigidController rigid(model, acceleration_gains_for(0.05, 3), move);
  PlantState s = plant.at_rest({0.1, 0.3, -0.2});
  s.q += JointVector{1e-3, -2e-3, 3e-3};
  s.dqe = {0.4, -0.6, 0.8};
  std::vector<double> y(static_cast<size_t>(plant.state_size()));
  plant.pack(s, y);
  for (const Controller* law : {static_cast<const Controller*>(&mbc), static_cast<const Controller*>(&rigid)}) {
    const std::vector<double> xc(static_cast<size_t>(law->state_size()), 1e-4);
    const LoopSolution sol = solve_motor_speed_loop(plant, *law, 0.25, y, xc, s.dqe);
    ASSERT_TRUE(sol.converged) << law_name(law->kind());
    const JointVector dq = plant.motor_speed(y, sol.output.torque_N_m);
    EXPECT_LT((dq - sol.measurement.dq_rad_per_s).norm(), 1e-10 * (1 + dq.norm())) << law_name(law->kind());
  }
}

/// Max link error over a sampled run of `law` on the three-link plant with
/// Jm = 0 (rad), and the error at the end: RK4 with the torque held over each
/// 0.1 ms tick, 10 sub-steps (the drives' fastest time constant, xi/k, is 0.5 ms).
struct TrackingErrors {
  double max_rad = 0;
  double final_rad = 0;
};

TrackingErrors sampled_tracking_errors(const Controller& law, const PointToPointMove& move, double t_end_s) {
  const FlexibleJointPlant plant(test::three_link_arm(), test::three_link_drives(1.0, false),
                                 PlantSettings{JointVector::Zero(3)});
  const int np = plant.state_size();
  std::vector<double> y(static_cast<size_t>(np)), k1(y), k2(y), k3(y), k4(y), stage(y);
  plant.pack(plant.at_rest(move.start()), y);
  std::vector<double> xc(static_cast<size_t>(law.state_size()));
  law.initial_state(xc);
  const double tick = 1e-4, h = tick / 10;
  TrackingErrors errors;
  JointVector held = JointVector::Zero(3);  // the torque held over the last tick (N m)
  const int ticks = static_cast<int>(std::lround(t_end_s / tick));
  for (int k = 0; k <= ticks; ++k) {
    const double t = k * tick;
    const PlantState ps = plant.unpack(y);
    const double error = (move.at(t).q_rad - ps.qe).cwiseAbs().maxCoeff();
    if (!std::isfinite(error)) {
      errors = {error, error};  // diverged
      return errors;
    }
    errors.max_rad = std::max(errors.max_rad, error);
    errors.final_rad = error;
    if (k == ticks) break;
    Measurement m = plant.measurement(t, ps);
    // With Jm = 0 the motor speed is the plant's answer to the torque held
    // since the last tick (the left limit at the sampling instant).
    m.dq_rad_per_s = plant.motor_speed(y, held);
    const ControlOutput out = law.compute(m, xc);
    held = out.torque_N_m;
    if (!out.ok) {
      ADD_FAILURE() << "the law found no torque at t = " << t;
      return errors;
    }
    law.advance_state(m, xc, out.torque_N_m, tick);
    const auto rate = [&](const std::vector<double>& at, std::vector<double>& d) {
      plant.derivative(at, held, d);
    };
    for (int sub = 0; sub < 10; ++sub) {
      rate(y, k1);
      for (int i = 0; i < np; ++i) stage[i] = y[i] + h / 2 * k1[i];
      rate(stage, k2);
      for (int i = 0; i < np; ++i) stage[i] = y[i] + h / 2 * k2[i];
      rate(stage, k3);
      for (int i = 0; i < np; ++i) stage[i] = y[i] + h * k3[i];
      rate(stage, k4);
      for (int i = 0; i < np; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
  }
  return errors;
}

TEST(LawsOfAnyArm, MbcTracksAThreeLinkMoveWhereRigidComputedTorqueAtItsGainsDiverges) {
  // The paper's sampled finding (docs/reproduction.md, F3 and DESIGN.md 6.2)
  // on an arm it never saw: with Jm = 0 the motor speed answers the held
  // torque within the tick, so rigid computed torque, which feeds the
  // measured speed back with a gain A kd far above xi + Fv (the largest
  // eigenvalue of A kd / xi is about 25 at t_r5% = 0.05 s here), diverges. MBC feeds back the link
  // speed it estimates, dq - dd^/dt, in which the motor speed cancels, and
  // with an exact model tracks to the sampling's small error.
  const ControllerModel model = three_link_model(false);
  const PointToPointMove move = three_link_move();
  const AccelerationGains gains = acceleration_gains_for(0.05, 3);
  const double t_end = move.end_time_s() + 0.3;
  // Sampled timing's default deflection rate (prepared_law.cpp).
  const TrackingErrors mbc =
      sampled_tracking_errors(MbcController(model, gains, move, DeflectionRate::previous_torque), move, t_end);
  const TrackingErrors rigid = sampled_tracking_errors(RigidController(model, gains, move), move, t_end);
  RecordProperty("mbc_max_error_rad", format_number(mbc.max_rad));
  RecordProperty("mbc_final_error_rad", format_number(mbc.final_rad));
  RecordProperty("rigid_max_error_rad", format_number(rigid.max_rad));
  EXPECT_LT(mbc.max_rad, 1e-5);
  EXPECT_LT(mbc.final_rad, 1e-8);
  EXPECT_TRUE(!std::isfinite(rigid.final_rad) || rigid.max_rad > 0.1) << rigid.max_rad;
}

TEST(LawsOfAnyArm, ALawRefusesInputsOfAnotherSize) {
  const ControllerModel model = three_link_model(true);
  const PointToPointMove move = three_link_move();
  const auto field_of = [](const auto& make) -> std::string {
    try {
      make();
    } catch (const ValidationError& e) {
      return e.issues().front().field;
    }
    return "no error";
  };
  EXPECT_EQ(field_of([&] { RigidController(model, acceleration_gains_for(0.05, 2), move); }), "gains.kp");
  const PointToPointMove two_joints({0.0, 0.0}, {1.0, 1.0}, {1.0, 1.0}, {1.0, 1.0});
  EXPECT_EQ(field_of([&] { RigidController(model, acceleration_gains_for(0.05, 3), two_joints); }), "move.start");
  ControllerModel short_model = model;
  short_model.damping = JointVector{30.0, 10.0};
  EXPECT_EQ(field_of([&] { RigidController(short_model, acceleration_gains_for(0.05, 3), move); }), "model.damping");
  const TorqueGains torque_gains{JointVector::Constant(3, 1000.0), JointVector::Constant(3, 20.0)};
  // The flatness law takes any arm (its torque derivatives are the arm's, ArmModel::inverse_dynamics_rates).
  EXPECT_EQ(field_of([&] { FlatnessController(model, torque_gains, move, 0.0); }), "no error");
  const TorqueGains two_gains{JointVector::Constant(2, 1000.0), JointVector::Constant(2, 20.0)};
  EXPECT_EQ(field_of([&] { FlatnessController(model, two_gains, move, 0.0); }), "gains.kp");
}

}  // namespace
}  // namespace flextune
