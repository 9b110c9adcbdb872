// The loop broken at one joint's motor torque (loop_response.hpp) against
// known answers: feedforward + PD's loop gain written out by hand, and the
// gain margin checked by closing the loop with that gain (a pole then sits
// on the stability boundary at the phase crossover).
#include <gtest/gtest.h>

#include <complex>
#include <iostream>

#include "feedforward_pd_by_hand.hpp"
#include "flextune/errors.hpp"
#include "flextune/loop_response.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

TEST(LoopResponse, FeedforwardPdLoopGainMatchesItsClosedForm) {
  // With Jm > 0 the loop broken at joint j's torque is the closed loop with
  // joint j's PD removed, driven at joint j's motor, read at its PD:
  // L(s) = -c (sI - A_open)^-1 b, b = e_dq_j / Jm, c = [-Kp_j at q_j, -Kd_j at dq_j].
  const Vec2 kp{20000, 2000}, kd{30, 5};
  const double jm = 1e-3;
  const Scenario s = test::feedforward_pd(kp, kd, jm, TimingMode::continuous);
  for (int j = 0; j < 2; ++j) {
    Vec2 kp_open = kp, kd_open = kd;
    kp_open(j) = 0;
    kd_open(j) = 0;
    const Eigen::MatrixXd a_open = test::feedforward_pd_by_hand(s, kp_open, kd_open);
    Eigen::VectorXcd b = Eigen::VectorXcd::Zero(8);
    b(6 + j) = 1 / jm;
    Eigen::RowVectorXcd c = Eigen::RowVectorXcd::Zero(8);
    c(4 + j) = -kp(j);
    c(6 + j) = -kd(j);
    const TorqueLoop loop = linearize_torque_loop(s, 0, j);
    for (double f : {0.3, 3.0, 20.0, 80.0, 500.0, 4000.0}) {
      const std::complex<double> jw(0, 2 * kPi * f);
      const Eigen::MatrixXcd shifted = jw * Eigen::MatrixXcd::Identity(8, 8) - a_open.cast<std::complex<double>>();
      const std::complex<double> expected = -(c * shifted.partialPivLu().solve(b))(0);
      const std::complex<double> got = loop_gain_at(loop, f);
      EXPECT_LT(std::abs(got - expected), 1e-5 * std::abs(expected)) << "joint " << j + 1 << " at " << f << " Hz: "
                                                                      << got << " against " << expected;
    }
  }
}

/// The closed loop with joint j's delivered torque scaled by k: d = (k - 1) z.
Eigen::MatrixXd closed_with_gain(const TorqueLoop& loop, double k) {
  const double g = (k - 1) / (1 - (k - 1) * loop.feedthrough);
  return loop.model.matrix + g * loop.input * loop.output;
}

TEST(LoopResponse, TheGainMarginPutsAPoleOnTheBoundaryAtThePhaseCrossover) {
  // Sampled rigid law at 10 kHz, Jm = 0, no dry friction: stable at
  // tr5 = 0.3846 s, and its held-torque pole is what a larger gain destabilises.
  struct Case {
    LawKind kind;
    double tr5;
    TimingMode mode;
  };
  int checked = 0;
  for (const Case c : {Case{LawKind::rigid, 0.3846, TimingMode::sampled}, Case{LawKind::mbc, 0.0143, TimingMode::sampled},
                       Case{LawKind::mbc, 0.05, TimingMode::continuous}}) {
    Scenario s = test::paper_scenario(c.kind, c.tr5);
    s.plant.dry_friction = false;
    s.timing.mode = c.mode;
    for (int j = 0; j < 2; ++j) {
      const LoopResponse r = loop_response(ValidatedScenario(s), 0, j);
      ASSERT_TRUE(r.margins.closed_loop_stable);
      std::cout << law_name(c.kind) << " tr5 " << c.tr5 << (r.sampled ? " sampled" : " continuous") << ", joint "
                << j + 1 << ": GM " << r.margins.gain_margin_dB.value_or(NAN) << " dB at "
                << r.margins.phase_crossover_Hz.value_or(NAN) << " Hz, PM " << r.margins.phase_margin_deg.value_or(NAN)
                << " deg at " << r.margins.gain_crossover_Hz.value_or(NAN) << " Hz, disk alpha "
                << r.margins.disk_margin.value_or(NAN) << "\n";
      if (!r.margins.gain_margin_dB) continue;
      const TorqueLoop loop = linearize_torque_loop(s, 0, j);
      const double k = std::pow(10.0, *r.margins.gain_margin_dB / 20);
      const Eigen::VectorXcd poles = closed_with_gain(loop, k).eigenvalues();
      // The pole nearest the boundary, and its frequency.
      double nearest = std::numeric_limits<double>::infinity();
      double frequency = 0;
      for (const auto& p : poles) {
        const double distance = r.sampled ? std::abs(std::abs(p) - 1) : std::abs(p.real()) / std::max(1.0, std::abs(p));
        if (distance < nearest) {
          nearest = distance;
          frequency = r.sampled ? std::abs(std::arg(p)) / (2 * kPi * r.tick_s) : std::abs(p.imag()) / (2 * kPi);
        }
      }
      // The entries are central differences, good to about 1e-6 relative.
      EXPECT_LT(nearest, 1e-4) << law_name(c.kind) << " joint " << j + 1;
      EXPECT_NEAR(frequency, *r.margins.phase_crossover_Hz, 1e-4 * *r.margins.phase_crossover_Hz + 1e-9);
      // And the disk margin is never looser than the gain margin it implies.
      ASSERT_TRUE(r.margins.disk_gain_margin_dB || r.margins.disk_margin.value_or(0) >= 2);
      if (r.margins.disk_gain_margin_dB) {
        EXPECT_LE(*r.margins.disk_gain_margin_dB, std::abs(*r.margins.gain_margin_dB) + 1e-6);
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 3);
}

TEST(LoopResponse, MbcsLoopBrokenAtJointOneIsItselfUnstable) {
  // Why MBC's margins are negative on a stable closed loop (docs/analysis.md):
  // the broken loop, u = d, has the state matrix A - B C / (1 + D).
  for (TimingMode mode : {TimingMode::continuous, TimingMode::sampled}) {
    Scenario s = test::paper_scenario(LawKind::mbc, 0.0143);
    s.plant.dry_friction = false;
    s.timing.mode = mode;
    const TorqueLoop loop = linearize_torque_loop(s, 0, 0);
    ASSERT_TRUE(loop.model.stable);
    const Eigen::MatrixXd open = loop.model.matrix - loop.input * loop.output / (1 + loop.feedthrough);
    double worst = -std::numeric_limits<double>::infinity();
    for (const auto& e : open.eigenvalues()) worst = std::max(worst, mode == TimingMode::sampled ? std::abs(e) : e.real());
    std::cout << (mode == TimingMode::sampled ? "sampled, largest open-loop |z| " : "continuous, largest open-loop Re(s) ")
              << worst << "\n";
    EXPECT_GT(worst, mode == TimingMode::sampled ? 1.5 : 1.0);
  }
}

TEST(LoopResponse, AnUnstableLoopHasNoMarginsAndABadGridIsRefused) {
  Scenario s = test::paper_scenario(LawKind::rigid, 0.0143);
  s.plant.dry_friction = false;
  const LoopResponse r = loop_response(ValidatedScenario(s), 0, 0);
  EXPECT_FALSE(r.margins.closed_loop_stable);
  EXPECT_FALSE(r.margins.gain_margin_dB.has_value());
  EXPECT_FALSE(r.margins.disk_margin.has_value());
  EXPECT_NEAR(r.frequencies_Hz.back(), 5000.0, 1e-9);  // the Nyquist frequency at 10 kHz
  FrequencyGrid above_nyquist;
  above_nyquist.to_Hz = 6000;
  try {
    (void)loop_response(ValidatedScenario(s), 0, 0, {}, above_nyquist);
    FAIL() << "a grid above the Nyquist frequency was accepted";
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.issues().front().field, "frequency_response.to_Hz");
  }
  EXPECT_THROW((void)loop_response(ValidatedScenario(s), 0, 2), ValidationError);
  FrequencyGrid few;
  few.points = 3;
  EXPECT_THROW((void)loop_response(ValidatedScenario(s), 0, 0, {}, few), ValidationError);
}

}  // namespace
}  // namespace flextune
