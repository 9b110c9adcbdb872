// The three control laws, evaluated at single instants against their
// equations written out again here (DESIGN.md section 4).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flextune/controller.hpp"
#include "flextune/gains.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

using test::paper_move;

Vec2 sign_of(const Vec2& v) {
  return {v(0) > 0 ? 1.0 : (v(0) < 0 ? -1.0 : 0.0), v(1) > 0 ? 1.0 : (v(1) < 0 ? -1.0 : 0.0)};
}

TEST(Controllers, ModelErrorsScaleTheModel) {
  const RobotModel robot(test::paper_robot_parameters());
  ModelErrorPercent e;
  e.inertia = 12;
  e.stiffness = -10;
  e.damping = 3;
  e.friction = -50;
  const ControllerModel m = make_controller_model(robot, e);
  const InertialConstants exact = inertial_constants(robot.parameters());
  // Every mass and inertia scales, so do alpha, beta and delta.
  EXPECT_NEAR(m.two_link_inertia().alpha_kg_m2, 1.12 * exact.alpha_kg_m2, 1e-14);
  EXPECT_NEAR(m.two_link_inertia().beta_kg_m2, 1.12 * exact.beta_kg_m2, 1e-14);
  EXPECT_NEAR(m.two_link_inertia().delta_kg_m2, 1.12 * exact.delta_kg_m2, 1e-14);
  EXPECT_NEAR(m.stiffness(0), 0.9 * test::kK1, 1e-9);
  EXPECT_NEAR(m.damping(1), 1.03 * test::kXi2, 1e-12);
  EXPECT_NEAR(m.dry_friction(0), 0.5 * test::kFs1, 1e-14);
  EXPECT_NEAR(m.viscous_friction(1), 0.5 * test::kFv2, 1e-14);
  // The paper's printed coupling Lc1 in place of Lc2 changes beta only.
  const ControllerModel typo = make_controller_model(robot, {}, test::kLc1);
  EXPECT_NEAR(typo.two_link_inertia().beta_kg_m2, test::kM2 * test::kL1 * test::kLc1, 1e-14);
  EXPECT_NEAR(typo.two_link_inertia().delta_kg_m2, exact.delta_kg_m2, 1e-14);
}

TEST(Controllers, RigidComputedTorque) {
  const RobotModel robot(test::paper_robot_parameters());
  const ControllerModel model = make_controller_model(robot, {});
  const PointToPointMove move = paper_move();
  const Gains g = computed_torque_gains(0.3846);
  const auto law = make_controller(LawKind::rigid, model, g, move);
  EXPECT_EQ(law->kind(), LawKind::rigid);
  EXPECT_EQ(law->state_size(), 0);
  const Measurement m{0.3, {1.9, -1.3}, {1.2, 0.4}};
  const JointReference r = move.at(0.3);
  const Vec2 u = r.ddq_rad_per_s2 + g.kp.cwiseProduct(r.q_rad - m.q_rad) + g.kd.cwiseProduct(r.dq_rad_per_s - m.dq_rad_per_s);
  const Vec2 expected = mass_matrix(model.two_link_inertia(), m.q_rad(1)) * u + coriolis_torque(model.two_link_inertia(), m.q_rad(1), m.dq_rad_per_s) +
                        model.dry_friction.cwiseProduct(sign_of(m.dq_rad_per_s)) +
                        model.viscous_friction.cwiseProduct(m.dq_rad_per_s);
  const ControlOutput out = law->compute(m, {});
  EXPECT_TRUE(out.ok);
  EXPECT_LT((out.torque_N_m - expected).norm(), 1e-12 * expected.norm());
  EXPECT_EQ(out.link_estimate_rad, m.q_rad);  // the rigid law believes q = qe
  EXPECT_EQ(law->dry_friction_feedback(), model.dry_friction);
}

TEST(Controllers, FeedforwardPd) {
  const RobotModel robot(test::paper_robot_parameters());
  const ControllerModel model = make_controller_model(robot, {});
  const PointToPointMove move = paper_move();
  Gains g;
  g.kp = {4441.0, 1000.0};
  g.kd = {184.0, 20.0};
  const auto law = make_controller(LawKind::feedforward_pd, model, g, move);
  const Measurement m{0.5, {2.1, -1.1}, {0.7, 0.9}};
  const JointReference r = move.at(0.5);
  const Vec2 expected = mass_matrix(model.two_link_inertia(), r.q_rad(1)) * r.ddq_rad_per_s2 +
                        coriolis_torque(model.two_link_inertia(), r.q_rad(1), r.dq_rad_per_s) +
                        model.dry_friction.cwiseProduct(sign_of(r.dq_rad_per_s)) +
                        model.viscous_friction.cwiseProduct(r.dq_rad_per_s) + g.kp.cwiseProduct(r.q_rad - m.q_rad) +
                        g.kd.cwiseProduct(r.dq_rad_per_s - m.dq_rad_per_s);
  const ControlOutput out = law->compute(m, {});
  EXPECT_LT((out.torque_N_m - expected).norm(), 1e-12 * expected.norm());
  // Friction feed-forward on the desired speed, not the measured one: no sign(dq) feedback.
  EXPECT_EQ(law->dry_friction_feedback(), Vec2::Zero());
}

/// Residual of MBC's equations for a torque the law returned.
Vec2 mbc_residual(const ControllerModel& model, const Gains& g, const PointToPointMove& move, const Measurement& m,
                  const Vec2& d_hat, const Vec2& torque, const Vec2& torque_for_rate) {
  const JointReference r = move.at(m.t_s);
  const Vec2 friction = model.dry_friction.cwiseProduct(sign_of(m.dq_rad_per_s)) +
                        model.viscous_friction.cwiseProduct(m.dq_rad_per_s);
  const Vec2 ge_rate = torque_for_rate - friction;                      // Ge^ driving the spring model
  const Vec2 dd_hat = (ge_rate - model.stiffness.cwiseProduct(d_hat)).cwiseQuotient(model.damping);
  const Vec2 qe_hat = m.q_rad - d_hat, dqe_hat = m.dq_rad_per_s - dd_hat;
  const Vec2 u = r.ddq_rad_per_s2 + g.kp.cwiseProduct(r.q_rad - qe_hat) + g.kd.cwiseProduct(r.dq_rad_per_s - dqe_hat);
  return torque - (mass_matrix(model.two_link_inertia(), qe_hat(1)) * u + coriolis_torque(model.two_link_inertia(), qe_hat(1), dqe_hat) + friction);
}

TEST(Controllers, MbcImplicitSolvesItsAlgebraicLoop) {
  const RobotModel robot(test::paper_robot_parameters());
  ModelErrorPercent e;
  e.damping = -3;
  const ControllerModel model = make_controller_model(robot, e);
  const PointToPointMove move = paper_move();
  const Gains g = computed_torque_gains(0.0143);
  const auto law = make_controller(LawKind::mbc, model, g, move, DeflectionRate::implicit);
  ASSERT_EQ(law->state_size(), 2);
  std::vector<double> state(2);
  law->initial_state(state);
  EXPECT_EQ(state[0], 0.0);
  EXPECT_EQ(state[1], 0.0);
  state = {1.2e-4, -3e-4};
  const Measurement m{0.4, {2.0, -1.2}, {1.5, 0.8}};
  const ControlOutput out = law->compute(m, state);
  ASSERT_TRUE(out.ok);
  const Vec2 d_hat{state[0], state[1]};
  EXPECT_LT((out.link_estimate_rad - (m.q_rad - d_hat)).norm(), 1e-15);
  // With the implicit rate, the torque itself drives dd^/dt in U: residual at round-off
  // (the terms are kp d^ a ~ 100 N m, so 1e-9 N m is 1e-11 relative).
  EXPECT_LT(mbc_residual(model, g, move, m, d_hat, out.torque_N_m, out.torque_N_m).norm(), 1e-9);
  // The state derivative is the spring model: xi^ dd^/dt + k^ d^ = Gm - friction.
  std::vector<double> dstate(2);
  law->state_derivative(m, state, out.torque_N_m, dstate);
  const Vec2 friction = model.dry_friction.cwiseProduct(sign_of(m.dq_rad_per_s)) +
                        model.viscous_friction.cwiseProduct(m.dq_rad_per_s);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(dstate[static_cast<size_t>(i)],
                (out.torque_N_m(i) - friction(i) - model.stiffness(i) * d_hat(i)) / model.damping(i), 1e-9);
  }
}

TEST(Controllers, MbcPreviousTorqueUsesTheLastIssuedTorque) {
  const RobotModel robot(test::paper_robot_parameters());
  const ControllerModel model = make_controller_model(robot, {});
  const PointToPointMove move = paper_move();
  const Gains g = computed_torque_gains(0.0143);
  const auto law = make_controller(LawKind::mbc, model, g, move, DeflectionRate::previous_torque);
  ASSERT_EQ(law->state_size(), 4);
  std::vector<double> state{1.2e-4, -3e-4, 25.0, -4.0};  // d^ (rad), last torque (N m)
  const Measurement m{0.4, {2.0, -1.2}, {1.5, 0.8}};
  const ControlOutput out = law->compute(m, state);
  ASSERT_TRUE(out.ok);
  EXPECT_LT(mbc_residual(model, g, move, m, {state[0], state[1]}, out.torque_N_m, {25.0, -4.0}).norm(), 1e-9);
}

TEST(Controllers, MbcSpringModelAdvancesExactlyOverAHold) {
  // xi^ dd^/dt + k^ d^ = Ge^ with Ge^ constant: d(h) = d_inf + (d0 - d_inf) exp(-k^ h / xi^).
  const RobotModel robot(test::paper_robot_parameters());
  const ControllerModel model = make_controller_model(robot, {});
  const PointToPointMove move = paper_move();
  const auto law = make_controller(LawKind::mbc, model, computed_torque_gains(0.0143), move, DeflectionRate::implicit);
  const Measurement m{0.1, {1.7, -1.5}, {0.6, 0.3}};
  const Vec2 torque{40.0, 6.0};
  const Vec2 friction = model.dry_friction + model.viscous_friction.cwiseProduct(m.dq_rad_per_s);  // dq > 0
  for (double h : {1e-5, 1e-4, 1e-3, 1e-2}) {  // shorter and longer than xi/k = 0.46 ms (joint 1)
    std::vector<double> state{1e-4, -2e-4};
    law->advance_state(m, state, torque, h);
    for (int i = 0; i < 2; ++i) {
      const double d_inf = (torque(i) - friction(i)) / model.stiffness(i);
      const double d0 = i == 0 ? 1e-4 : -2e-4;
      const double expected = d_inf + (d0 - d_inf) * std::exp(-model.stiffness(i) * h / model.damping(i));
      EXPECT_NEAR(state[static_cast<size_t>(i)], expected, 1e-15) << "h = " << h << " joint " << i;
    }
  }
}

// ---- d torque / d measured speed, used by the Jm = 0 torque/speed loop ----

/// Central differences of a Vec2 function of a Vec2 argument.
template <class F>
Mat2 speed_difference(F f, const Vec2& x, double h = 1e-6) {
  Mat2 j;
  for (int c = 0; c < 2; ++c) {
    Vec2 e = Vec2::Zero();
    e(c) = h;
    j.col(c) = (f(x + e) - f(x - e)) / (2 * h);
  }
  return j;
}

// The torques are smooth in dq away from dq = 0 (where the exact sign jumps),
// of order 100 N m with slopes of order 100..1e5 N m s/rad: central
// differences with h = 1e-6 carry ~eps |G| / h ~ 1e-8 absolute error plus an
// O(h^2) truncation, so 1e-6 relative to the slope's norm is safe and still
// catches any missing term.
constexpr double kSlopeTolerance = 1e-6;

TEST(Controllers, TorqueSpeedJacobianMatchesDifferences) {
  const RobotModel robot(test::paper_robot_parameters());
  const PointToPointMove move = paper_move();
  const Vec2 q{2.0, -1.2}, dq{1.5, 0.8};  // dq far from 0: the sign term is constant
  for (double sign_scale : {0.0, 2.0}) {   // exact sign, and tanh(v / 2 rad/s) (a slope that matters)
    ControllerModel model = make_controller_model(robot, {});
    model.sign_velocity_scale = sign_scale;
    for (LawKind kind : {LawKind::rigid, LawKind::feedforward_pd}) {
      const Gains g = kind == LawKind::rigid ? computed_torque_gains(0.0143)
                                             : Gains{Vec2{4441.0, 900.0}, Vec2{184.0, 15.0}};
      const auto law = make_controller(kind, model, g, move);
      auto torque = [&](const Vec2& v) { return law->compute({0.4, q, v}, {}).torque_N_m; };
      const Mat2 fd = speed_difference(torque, dq);
      const Mat2 analytic = law->compute({0.4, q, dq}, {}).torque_speed_jacobian;
      EXPECT_LT((analytic - fd).norm(), kSlopeTolerance * fd.norm())
          << law_name(kind) << " scale " << sign_scale << "\n" << analytic << "\n" << fd;
    }
    // MBC, both ways of obtaining dd^/dt.
    for (bool implicit : {true, false}) {
      const auto law = make_controller(LawKind::mbc, model, computed_torque_gains(0.0143), move,
                                       implicit ? DeflectionRate::implicit : DeflectionRate::previous_torque);
      const std::vector<double> state = implicit ? std::vector<double>{1.2e-4, -3e-4}
                                                 : std::vector<double>{1.2e-4, -3e-4, 25.0, -4.0};
      auto torque = [&](const Vec2& v) {
        const ControlOutput out = law->compute({0.4, q, v}, state);
        EXPECT_TRUE(out.ok);
        return out.torque_N_m;
      };
      const Mat2 fd = speed_difference(torque, dq);
      const Mat2 analytic = law->compute({0.4, q, dq}, state).torque_speed_jacobian;
      EXPECT_LT((analytic - fd).norm(), kSlopeTolerance * fd.norm())
          << "mbc implicit " << implicit << " scale " << sign_scale << "\n" << analytic << "\n" << fd;
    }
  }
}

TEST(Controllers, MbcImplicitFormIsConsistentWithCompute) {
  const RobotModel robot(test::paper_robot_parameters());
  ModelErrorPercent e;
  e.damping = -3;
  e.inertia = 5;
  const ControllerModel model = make_controller_model(robot, e);
  const PointToPointMove move = paper_move();
  const auto law = make_controller(LawKind::mbc, model, computed_torque_gains(0.0143), move, DeflectionRate::implicit);
  const std::vector<double> state{1.2e-4, -3e-4};
  const Measurement m{0.4, {2.0, -1.2}, {1.5, 0.8}};
  const ControlOutput out = law->compute(m, state);
  ASSERT_TRUE(out.ok);
  // The unknown is Ge^ = Gm - Fs^ sign(dq) - Fv^ dq; at compute's solution the residual vanishes.
  const Vec2 friction = model.dry_friction.cwiseProduct(sign_of(m.dq_rad_per_s)) +
                        model.viscous_friction.cwiseProduct(m.dq_rad_per_s);
  const Vec2 w = out.torque_N_m - friction;
  ImplicitLawEvaluation ev;
  ASSERT_TRUE(law->implicit_form(m, state, w, ev));
  EXPECT_LT(ev.residual.norm(), 1e-9);  // round-off of torques ~100 N m
  EXPECT_LT((ev.torque_N_m - out.torque_N_m).norm(), 1e-12 * out.torque_N_m.norm());
  EXPECT_LT((ev.link_estimate_rad - out.link_estimate_rad).norm(), 1e-15);

  // Its four Jacobians against central differences, at a point off the solution.
  const Vec2 w_trial = w + Vec2{3.0, -1.0};
  ASSERT_TRUE(law->implicit_form(m, state, w_trial, ev));
  auto eval = [&](const Vec2& dq, const Vec2& unknown) {
    ImplicitLawEvaluation r;
    EXPECT_TRUE(law->implicit_form({m.t_s, m.q_rad, dq}, state, unknown, r));
    return r;
  };
  const Mat2 res_dq = speed_difference([&](const Vec2& v) { return eval(v, w_trial).residual; }, m.dq_rad_per_s);
  const Mat2 res_w = speed_difference([&](const Vec2& v) { return eval(m.dq_rad_per_s, v).residual; }, w_trial);
  const Mat2 tq_dq = speed_difference([&](const Vec2& v) { return eval(v, w_trial).torque_N_m; }, m.dq_rad_per_s);
  const Mat2 tq_w = speed_difference([&](const Vec2& v) { return eval(m.dq_rad_per_s, v).torque_N_m; }, w_trial);
  EXPECT_LT((ev.residual_speed_jacobian - res_dq).norm(), kSlopeTolerance * res_dq.norm()) << res_dq;
  EXPECT_LT((ev.residual_unknown_jacobian - res_w).norm(), kSlopeTolerance * res_w.norm()) << res_w;
  EXPECT_LT((ev.torque_speed_jacobian - tq_dq).norm(), kSlopeTolerance * tq_dq.norm()) << tq_dq;
  EXPECT_LT((ev.torque_unknown_jacobian - tq_w).norm(), kSlopeTolerance * tq_w.norm()) << tq_w;

  // Laws without an internal unknown say so.
  const auto rigid = make_controller(LawKind::rigid, model, computed_torque_gains(0.3846), move);
  EXPECT_FALSE(rigid->implicit_form(m, {}, Vec2::Zero(), ev));
  const auto sampled_mbc = make_controller(LawKind::mbc, model, computed_torque_gains(0.0143), move, DeflectionRate::previous_torque);
  const std::vector<double> sampled_state{1.2e-4, -3e-4, 25.0, -4.0};
  EXPECT_FALSE(sampled_mbc->implicit_form(m, sampled_state, Vec2::Zero(), ev));
}

}  // namespace
}  // namespace flextune
