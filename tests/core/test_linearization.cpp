// The closed loop linearised about a pose at rest (linearization.hpp)
// against known answers (issue 15 point 6): a closed-form state matrix for
// feedforward + PD, the error poles MBC places with an exact model, the
// sampled Jm = 0 motor-speed loop's pole, the zero-order-hold loop tending
// to the continuous one as the rate grows, and the stability the simulation
// finds on the paper's first screen.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <iostream>

#include "flextune/dynamics.hpp"
#include "flextune/errors.hpp"
#include "flextune/linearization.hpp"
#include "flextune/simulation.hpp"
#include "feedforward_pd_by_hand.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

/// The distance from `s` to the nearest pole of `model` (1/s).
double nearest(const LinearModel& model, std::complex<double> s) {
  double best = std::numeric_limits<double>::infinity();
  for (const Pole& p : model.poles) best = std::min(best, std::abs(p.s - s));
  return best;
}

TEST(Linearization, FeedforwardPdMatchesItsClosedFormWithAndWithoutMotorInertia) {
  const Vec2 kp{20000, 2000}, kd{30, 5};
  for (double jm : {0.0, 1e-3}) {
    const Scenario s = test::feedforward_pd(kp, kd, jm, TimingMode::continuous);
    const LinearModel model = linearize_law(s, 0);
    const Eigen::MatrixXd expected = test::feedforward_pd_by_hand(s, kp, kd);
    ASSERT_EQ(model.matrix.rows(), expected.rows()) << jm;
    const double scale = expected.cwiseAbs().maxCoeff();
    EXPECT_LT((model.matrix - expected).cwiseAbs().maxCoeff(), 1e-6 * scale) << "Jm " << jm << "\n"
                                                                               << model.matrix << "\n\n"
                                                                               << expected;
    EXPECT_LT(model.equilibrium_residual, 1e-12);
    EXPECT_FALSE(model.sampled);
  }
}

TEST(Linearization, MbcWithAnExactModelHasTheErrorPolesOfItsGains) {
  // With an exact model the link error obeys e'' + kd e' + kp e = 0 on each
  // joint (eq. 7): those roots are among the closed loop's poles.
  for (double tr5 : {0.0143, 0.05, 0.2}) {
    Scenario s = test::paper_scenario(LawKind::mbc, tr5);
    s.plant.dry_friction = false;
    s.timing.mode = TimingMode::continuous;
    const Gains g = resolve_law_gains(s, 0);
    const LinearModel model = linearize_law(s, 0);
    ASSERT_TRUE(model.stable) << tr5;
    for (int i = 0; i < 2; ++i) {
      const std::complex<double> disc = std::sqrt(std::complex<double>(g.kd(i) * g.kd(i) - 4 * g.kp(i)));
      for (const std::complex<double> root : {(-g.kd(i) + disc) / 2.0, (-g.kd(i) - disc) / 2.0}) {
        // A double root splits by about sqrt(round-off) under perturbation.
        EXPECT_LT(nearest(model, root), 1e-3 * std::abs(root)) << "tr5 " << tr5 << " joint " << i << " root " << root;
      }
    }
  }
}

TEST(Linearization, SampledFeedforwardPdWithoutMotorInertiaHasTheSpeedLoopPole) {
  // Sampled with Jm = 0, the measured speed follows the torque held over the
  // previous tick, dq = (G_prev - k (q - qe) + xi dqe) / (xi + Fv), and the
  // PD answers G = -Kd dq: a pole at z -> -Kd / (xi + Fv) on each joint as
  // the rate grows, unstable at any rate once Kd > xi + Fv (DESIGN.md 6.2).
  const RobotModel robot(test::paper_robot_parameters());
  const Vec2 kd{184, 30};
  const Vec2 expected = -kd.cwiseQuotient(robot.damping() + robot.viscous_friction());
  Vec2 previous = Vec2::Constant(std::numeric_limits<double>::infinity());
  for (double rate : {1e4, 1e5, 1e6}) {
    Scenario s = test::feedforward_pd({20000, 2000}, kd, 0.0, TimingMode::sampled);
    s.timing.rate_Hz = rate;
    const LinearModel model = linearize_law(s, 0);
    EXPECT_FALSE(model.stable) << rate;
    for (int i = 0; i < 2; ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (const Pole& p : model.poles) best = std::min(best, std::abs(p.z - expected(i)));
      std::cout << rate << " Hz, joint " << i + 1 << ": the nearest pole is " << best << " from " << expected(i) << "\n";
      // The slow dynamics move it by O(h): about ten times closer per decade.
      EXPECT_LT(best, previous(i) / 5) << rate << " joint " << i;
      if (rate == 1e6) {
        EXPECT_LT(best, 2e-3 * std::abs(expected(i))) << "joint " << i;
      }
      previous(i) = best;
    }
  }
  // Simulated, the same law diverges at once.
  Scenario s = test::feedforward_pd({20000, 2000}, kd, 0.0, TimingMode::sampled);
  EXPECT_EQ(simulate_law(s, 0, SimulationOptions{false, {}}).status, RunStatus::diverged);
}

TEST(Linearization, TheZeroOrderHoldLoopTendsToTheContinuousOneAsTheRateGrows) {
  // With motor inertia there is no algebraic loop: each continuous pole has
  // a sampled counterpart log(z) / h that converges at first order in h.
  const Vec2 kp{20000, 2000}, kd{30, 5};
  // Jm = 1e-2 kg m^2 puts the motor modes near (xi + Fv + Kd) / Jm = 1e4 1/s.
  const LinearModel continuous = linearize_law(test::feedforward_pd(kp, kd, 1e-2, TimingMode::continuous), 0);
  std::vector<double> worst;
  for (double rate : {1e4, 1e5, 1e6}) {
    Scenario s = test::feedforward_pd(kp, kd, 1e-2, TimingMode::sampled);
    s.timing.rate_Hz = rate;
    const LinearModel sampled = linearize_law(s, 0);
    double w = 0;
    for (const Pole& p : continuous.poles) {
      if (std::abs(p.s) > 2000) continue;  // the motor modes need faster rates still
      w = std::max(w, nearest(sampled, p.s) / std::abs(p.s));
    }
    worst.push_back(w);
  }
  std::cout << "slow poles' relative distance at 10 kHz, 100 kHz and 1 MHz: " << worst[0] << ", " << worst[1] << ", "
            << worst[2] << "\n";
  EXPECT_LT(worst[2], 1e-3);
  EXPECT_LT(worst[1], worst[0] / 5);
  EXPECT_LT(worst[2], worst[1] / 5);
}

TEST(Linearization, AgreesWithTheSimulationOnThePapersFirstScreen) {
  // presets/paper-claim.json's modelling: Jm = 0, no dry friction, exact model.
  // The rigid law at 0.0143 s is stable in continuous time and unstable
  // sampled at 10 kHz, where MBC at the same tr5 is stable.
  for (const auto& [kind, tr5] : std::vector<std::pair<LawKind, double>>{
           {LawKind::rigid, 0.0143}, {LawKind::rigid, 0.1}, {LawKind::rigid, 0.3846}, {LawKind::mbc, 0.0143}}) {
    for (TimingMode mode : {TimingMode::continuous, TimingMode::sampled}) {
      Scenario s = test::paper_scenario(kind, tr5);
      s.plant.dry_friction = false;
      s.timing.mode = mode;
      const LinearModel model = linearize_law(s, 0);
      const LawResult run = simulate_law(s, 0, SimulationOptions{false, {}});
      EXPECT_EQ(model.stable, run.status == RunStatus::ok)
          << law_name(kind) << " tr5 " << tr5 << (model.sampled ? " sampled" : " continuous") << ": linear measure "
          << model.stability_measure << ", simulation " << run_status_name(run.status) << " " << run.divergence_summary;
    }
  }
  Scenario rigid = test::paper_scenario(LawKind::rigid, 0.0143);
  rigid.plant.dry_friction = false;
  EXPECT_FALSE(linearize_law(rigid, 0).stable);
  rigid.timing.mode = TimingMode::continuous;
  EXPECT_TRUE(linearize_law(rigid, 0).stable);
}

TEST(Linearization, FindsTable5sDampingBoundaryWhereAPolePassesThroughInfinity) {
  // MBC with -10 % damping, continuous, Jm = 0, no dry friction: the
  // simulation's minimum settling tr5 is 0.072745 s (Table 5, issue 14
  // point 7). Below it the torque/speed loop's determinant has changed sign
  // and a real pole has gone from about -1e6 1/s through infinity to +1e6.
  const auto model_at = [](double tr5) {
    Scenario s = test::paper_scenario(LawKind::mbc, tr5);
    s.plant.dry_friction = false;
    s.timing.mode = TimingMode::continuous;
    s.laws[0].model_error = ModelErrorPercent{};
    s.laws[0].model_error->damping = -10;
    return linearize_law(s, 0);
  };
  const LinearModel above = model_at(0.07275), below = model_at(0.07274);
  EXPECT_TRUE(above.stable) << above.stability_measure;
  EXPECT_FALSE(below.stable);
  EXPECT_GT(below.stability_measure, 1e6);  // 1/s
  EXPECT_LT(above.poles.back().s.real(), -1e6);
}

TEST(Linearization, NamesTheStatesAPoleLivesIn) {
  Scenario s = test::paper_scenario(LawKind::rigid, 0.0143);
  s.plant.dry_friction = false;
  const LinearModel model = linearize_law(s, 0);
  ASSERT_EQ(model.state_names.size(), static_cast<size_t>(model.matrix.rows()));
  ASSERT_FALSE(model.poles.empty());
  // The unstable pole of the sampled rigid law is the held torques' alternation (z < -1).
  const Pole& worst = model.poles.front();
  EXPECT_LT(worst.z.real(), -1);
  ASSERT_FALSE(worst.dominant_states.empty());
  EXPECT_NE(model.state_names[static_cast<size_t>(worst.dominant_states.front().state)].find("held"), std::string::npos);
  for (const Pole& p : model.poles) {
    double total = 0;
    for (const StateShare& d : p.dominant_states) total += d.share;
    EXPECT_LE(total, 1 + 1e-9);
  }
}

TEST(Linearization, RefusesAPointOutsideTheMoveOrTwoPointsAtOnce) {
  Scenario s = test::paper_scenario(LawKind::mbc, 0.05);
  LinearizationPoint late;
  late.move_time_s = 100;
  try {
    (void)linearize_law(s, 0, late);
    FAIL() << "a time after the move was accepted";
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.issues().front().field, "point.move_time_s");
    EXPECT_NE(e.issues().front().limit.find("within the move"), std::string::npos);
  }
  LinearizationPoint two;
  two.q2_rad = 0.5;
  two.move_time_s = 0.1;
  EXPECT_THROW((void)linearize_law(s, 0, two), ValidationError);
  EXPECT_THROW((void)linearize_law(s, 3), ValidationError);
  LinearizationPoint elbow;
  elbow.q2_rad = 0.5;
  EXPECT_DOUBLE_EQ(linearize_law(s, 0, elbow).pose_rad(1), 0.5);
}

}  // namespace
}  // namespace flextune
