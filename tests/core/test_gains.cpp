// Gain rules of the paper: eq. 9 and eq. 10.
#include <gtest/gtest.h>

#include <cmath>

#include "flextune/errors.hpp"
#include "flextune/gains.hpp"
#include "flextune/scenario.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

TEST(Gains, Equation9AtPaperResponseTime) {
  // tr5 = 1/70 s: wd = 350 rad/s, kp = 350^2 = 122500, kd = 700 (paper section 4).
  const Gains g = computed_torque_gains(1.0 / 70.0);
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(g.kp(j), 122500.0, 1e-9);
    EXPECT_NEAR(g.kd(j), 700.0, 1e-12);
  }
  // The paper's rigid law at tr5 = 0.3846 s: kp = 169, kd = 26 (to the digits printed).
  const Gains rigid = computed_torque_gains(0.3846);
  EXPECT_NEAR(rigid.kp(0), 169.0, 0.05);
  EXPECT_NEAR(rigid.kd(0), 26.0, 0.01);
}

TEST(Gains, Equation10WithPaperInputs) {
  // wd = 5 / 0.103 = 48.5437 rad/s; Kp = a11 wd^2 = 1.9117 * 2356.49 = 4504.9;
  // Kd = 2 a11 wd - c11 = 185.60 - 1.14 = 184.46.
  FeedforwardGainInputs in;
  in.a11_kg_m2 = 1.9117;
  in.c11_N_m_s = 1.14;
  const Gains g = feedforward_gains(0.103, in);
  const double wd = 5.0 / 0.103;
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(g.kp(j), 1.9117 * wd * wd, 1e-9);
    EXPECT_NEAR(g.kp(j), 4504.9, 0.05);
    EXPECT_NEAR(g.kd(j), 2 * 1.9117 * wd - 1.14, 1e-12);
    EXPECT_NEAR(g.kd(j), 184.45, 0.02);
  }
  // Kd scales with zeta.
  EXPECT_NEAR(feedforward_gains(0.103, in, 0.5).kd(0), 1.9117 * wd - 1.14, 1e-12);
}

TEST(Gains, FeedforwardInputsOnPaperMove) {
  const InertialConstants inertia = inertial_constants(test::paper_robot_parameters());
  const PointToPointMove move(test::paper_start(), test::paper_goal(), {test::kVmax1, test::kVmax2},
                         {test::kAmax1, test::kAmax2});
  const FeedforwardGainInputs in = feedforward_gain_inputs(inertia, move);

  // a11 is largest where cos q2 is: q2 runs from -pi/2 to -1, so at the goal, q2 = -1.
  using namespace test;
  const double a11_goal =
      kM1 * kLc1 * kLc1 + kI1 + kM2 * (kL1 * kL1 + kLc2 * kLc2 + 2 * kL1 * kLc2 * std::cos(-1.0)) + kI2;
  EXPECT_NEAR(in.a11_kg_m2, a11_goal, 1e-12);
  EXPECT_NEAR(in.a11_kg_m2, 1.92499, 1e-5);  // the paper's 1.9117 differs (its Lc typo, DESIGN.md 1)

  // c11 = max_t 2 |h(q2) dq2|, scanned here with the quintic written out again
  // and 100 times finer sampling. The library's 2001 samples miss the peak by
  // at most ~(T/2000)^2 |f''| / 2, about 1e-6 relative: 1e-5 relative tolerance.
  const double t_move = move.duration_s();
  const double d2 = paper_goal()(1) - paper_start()(1);
  double c11 = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double tau = i / 200000.0;
    const double q2 = paper_start()(1) + d2 * (10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5));
    const double dq2 = d2 * 30 * tau * tau * (1 - tau) * (1 - tau) / t_move;
    c11 = std::max(c11, std::abs(2 * kM2 * kL1 * kLc2 * std::sin(q2) * dq2));
  }
  EXPECT_NEAR(in.c11_N_m_s, c11, 1e-5 * c11);
  EXPECT_LE(in.c11_N_m_s, c11 * (1 + 1e-12));  // a sampled maximum cannot exceed the true one
  EXPECT_GT(c11, 0.5);  // a real, non-trivial number (about 1 N m s/rad)
}

TEST(Gains, Equation10RefusesANegativeDerivativeGain) {
  // Kd = 2 a11 wd - c11 < 0 once tr5 > 10 a11 / c11 (about 16.8 s here).
  Scenario s = test::paper_scenario(LawKind::feedforward_pd, 100.0);
  const RobotModel robot(s.robot);
  const PointToPointMove move = resolve_move(s, robot);
  const ControllerModel model = make_controller_model(robot, {});
  try {
    (void)resolve_gains(s.laws[0], model, move, "laws[0]");
    FAIL() << "a negative Kd must be refused";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].field, "laws[0].tr5_s");
    EXPECT_EQ(e.issues()[0].value, "100");
    EXPECT_NE(e.issues()[0].limit.find("must be < 10 a11 / c11 = 16.9"), std::string::npos) << e.issues()[0].limit;
  }
  s.laws[0].tr5_s = 1.0;
  EXPECT_GT(resolve_gains(s.laws[0], model, move, "laws[0]").kd.minCoeff(), 0);
}

}  // namespace
}  // namespace flextune
