// The fixed-step RK4 integrator on problems with known answers (its order,
// its sub-step grid, a kink located so the order holds, its failures), and
// its use by sampled runs (the automatic choice, the budget, divergence).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "flextune/errors.hpp"
#include "flextune/fixed_step_integrator.hpp"
#include "flextune/sampled_integration.hpp"
#include "flextune/simulation.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

/// y'' = -y as y = (x, v): x = cos t, v = -sin t from (1, 0).
OdeSystem oscillator() {
  OdeSystem s;
  s.size = 2;
  s.rhs = [](double, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = y[1];
    dydt[1] = -y[0];
    return 0;
  };
  return s;
}

double oscillator_error_at_1s(int substeps) {
  const std::vector<double> y0{1.0, 0.0};
  FixedStepIntegrator rk(oscillator(), y0, 0.0, {1.0 / substeps});
  EXPECT_TRUE(rk.advance(1.0, 1.0)) << rk.error();
  return std::hypot(rk.state()[0] - std::cos(1.0), rk.state()[1] + std::sin(1.0));
}

TEST(FixedStep, IsFourthOrder) {
  const double coarse = oscillator_error_at_1s(10);
  const double fine = oscillator_error_at_1s(20);
  // Global error C h^4: halving h divides it by 16 (14..18 accepted).
  EXPECT_GT(coarse / fine, 14.0);
  EXPECT_LT(coarse / fine, 18.0);
  EXPECT_LT(fine, 1e-6);
}

TEST(FixedStep, TakesEqualSubStepsEndingExactlyAtTheOutputInstant) {
  const std::vector<double> y0{1.0, 0.0};
  const double tick = 1e-4;
  FixedStepIntegrator rk(oscillator(), y0, 0.0, {tick / 4});
  ASSERT_TRUE(rk.advance(tick, tick));
  EXPECT_EQ(rk.time(), tick);
  EXPECT_EQ(rk.stats().steps, 4);
  EXPECT_EQ(rk.stats().rhs_evaluations, 16);
  // An output instant inside the next tick: the sub-step before it ends
  // there, and the rest of the tick is split again.
  ASSERT_TRUE(rk.advance(1.5 * tick, 2 * tick));
  EXPECT_EQ(rk.time(), 1.5 * tick);
  EXPECT_EQ(rk.stats().steps, 6);
  ASSERT_TRUE(rk.advance(2 * tick, 2 * tick));
  EXPECT_EQ(rk.time(), 2 * tick);
  EXPECT_EQ(rk.stats().steps, 8);
  EXPECT_NEAR(rk.state()[0], std::cos(2 * tick), 1e-15);
  // One step(): a whole sub-step, or what is left before t_stop.
  ASSERT_TRUE(rk.step(1.0));
  EXPECT_DOUBLE_EQ(rk.time(), 2.25 * tick);
  ASSERT_TRUE(rk.step(2.3 * tick));
  EXPECT_DOUBLE_EQ(rk.time(), 2.3 * tick);
}

TEST(FixedStep, RefusesToGoBackOrPastTheStopTime) {
  const std::vector<double> y0{1.0, 0.0};
  FixedStepIntegrator rk(oscillator(), y0, 0.0, {0.1});
  ASSERT_TRUE(rk.advance(0.5, 0.5));
  EXPECT_FALSE(rk.advance(0.4, 0.5));
  EXPECT_NE(rk.error().find("behind the integrator"), std::string::npos) << rk.error();
  EXPECT_FALSE(rk.advance(0.7, 0.6));
  EXPECT_NE(rk.error().find("past the stop time"), std::string::npos) << rk.error();
}

// A kink: y' = 1 below y = kKink, y' = 1 + (y - kKink) above (continuous,
// its slope jumps). From y(0) = 0: y = t until t = kKink, then
// y = kKink + exp(t - kKink) - 1.
constexpr double kKink = 0.33;

OdeSystem kinked(bool with_switching) {
  OdeSystem s;
  s.size = 1;
  s.rhs = [](double, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = 1 + std::max(0.0, y[0] - kKink);
    return 0;
  };
  if (with_switching) {
    s.switching_functions = 1;
    s.switching = [](double, std::span<const double> y, std::span<double> g) {
      g[0] = y[0] - kKink;
      return 0;
    };
  }
  return s;
}

struct KinkRun {
  double error = 0;
  long kinks = 0;
};

KinkRun kinked_error_at_1s(int substeps, bool with_switching) {
  const std::vector<double> y0{0.0};
  FixedStepIntegrator rk(kinked(with_switching), y0, 0.0, {1.0 / substeps});
  EXPECT_TRUE(rk.advance(1.0, 1.0)) << rk.error();
  return {std::abs(rk.state()[0] - (kKink + std::exp(1.0 - kKink) - 1)), rk.stats().kinks};
}

TEST(FixedStep, SplittingTheStepAtAKinkKeepsTheFourthOrder) {
  const KinkRun coarse = kinked_error_at_1s(10, true);
  const KinkRun fine = kinked_error_at_1s(20, true);
  EXPECT_EQ(coarse.kinks, 1);
  EXPECT_EQ(fine.kinks, 1);
  EXPECT_GT(coarse.error / fine.error, 12.0);  // C h^4
  EXPECT_LT(fine.error, 1e-7);
  // Stepping across it blindly loses the order: errors 100 times larger.
  const KinkRun blind = kinked_error_at_1s(20, false);
  EXPECT_EQ(blind.kinks, 0);
  EXPECT_GT(blind.error, 100 * fine.error);
}

TEST(FixedStep, ANonFiniteRightHandSideEndsTheCallSayingWhere) {
  OdeSystem s = oscillator();
  s.rhs = [](double t, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = y[1];
    dydt[1] = -y[0];
    return t > 0.25 ? 1 : 0;  // as run_sampled's right-hand side does for a non-finite derivative
  };
  const std::vector<double> y0{1.0, 0.0};
  FixedStepIntegrator rk(s, y0, 0.0, {0.1});
  EXPECT_FALSE(rk.advance(1.0, 1.0));
  EXPECT_EQ(rk.time(), 0.2);  // the last sub-step that was whole
  EXPECT_NE(rk.error().find("no finite right-hand side at t = 0.3 s"), std::string::npos) << rk.error();
  EXPECT_TRUE(std::isfinite(rk.state()[0]));
}

TEST(FixedStep, AnAbortingRightHandSideEndsTheCall) {
  OdeSystem s = oscillator();
  s.rhs = [](double, std::span<const double>, std::span<double>) { return -1; };
  const std::vector<double> y0{1.0, 0.0};
  FixedStepIntegrator rk(s, y0, 0.0, {0.1});
  EXPECT_FALSE(rk.advance(1.0, 1.0));
  EXPECT_NE(rk.error().find("stopped the integration"), std::string::npos) << rk.error();
}

// ---- the exponential stages (OdeSystem::decay_rates) ----

/// x' = v0 + a t (the anchor), d(y)/dt = -lambda (y - x) + b: y relaxes
/// towards x at the rate lambda. From x = y = 0 the answer is
/// x = v0 t + a t^2 / 2 and, with u = y - x, u' = -lambda u + (b - v0 - a t):
/// u = (b - v0 + a / lambda)(1 - e^(-lambda t)) / lambda - a t / lambda.
struct Relaxation {
  double lambda, v0 = 0.3, a = 2.0, b = 5.0;
  OdeSystem system(bool exponential) const {
    OdeSystem s;
    s.size = 2;
    s.rhs = [*this](double t, std::span<const double> y, std::span<double> dydt) {
      dydt[0] = v0 + a * t;
      dydt[1] = -lambda * (y[1] - y[0]) + b;
      return 0;
    };
    if (exponential) {
      s.decay_rates = [*this](double, std::span<const double>, std::span<double> rates) {
        rates[0] = 0;
        rates[1] = lambda;
      };
      s.decay_anchors = {-1, 0};
    }
    return s;
  }
  double y_at(double t) const {
    const double x = v0 * t + 0.5 * a * t * t;
    return x + (b - v0 + a / lambda) * -std::expm1(-lambda * t) / lambda - a * t / lambda;
  }
};

TEST(FixedStepExponential, IntegratesADecayWithAPolynomialForcingExactlyAtAnyStep) {
  // N is linear in t, which ETDRK4 integrates exactly: the answer to
  // round-off whether lambda h is 1e-3 or 1e3 (plain RK4 is unstable past
  // lambda h = 2.785).
  for (const double lambda : {1.0, 1547.0, 1e6}) {
    const Relaxation r{lambda};
    const std::vector<double> y0{0.0, 0.0};
    FixedStepIntegrator etd(r.system(true), y0, 0.0, {1e-3});
    ASSERT_TRUE(etd.advance(0.1, 0.1)) << etd.error();
    EXPECT_NEAR(etd.state()[1], r.y_at(0.1), 1e-14) << "lambda " << lambda;
    EXPECT_NEAR(etd.state()[0], 0.3 * 0.1 + 0.01, 1e-15);
  }
}

TEST(FixedStepExponential, AtRateZeroIsRk4BitForBit) {
  OdeSystem with = oscillator();
  with.decay_rates = [](double, std::span<const double>, std::span<double> rates) {
    rates[0] = 0;
    rates[1] = 0;
  };
  const std::vector<double> y0{1.0, 0.0};
  FixedStepIntegrator exponential(with, y0, 0.0, {0.1});
  FixedStepIntegrator rk4(oscillator(), y0, 0.0, {0.1});
  ASSERT_TRUE(exponential.advance(1.0, 1.0));
  ASSERT_TRUE(rk4.advance(1.0, 1.0));
  EXPECT_EQ(exponential.state()[0], rk4.state()[0]);
  EXPECT_EQ(exponential.state()[1], rk4.state()[1]);
}

TEST(FixedStepExponential, IsFourthOrderWhereTheSlowPartDependsOnTheDecayingState) {
  // y0'' = -y0 + 50 (y1 - y0) (the link, pulled by the deflection),
  // y1' = -lambda (y1 - y0) + sin t (the motor): the order-reduction case of
  // exponential integrators. Reference: the same method at h / 16.
  const double lambda = 1547;
  OdeSystem s;
  s.size = 3;
  s.rhs = [&](double t, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = y[1];
    dydt[1] = -y[0] + 50 * (y[2] - y[0]);
    dydt[2] = -lambda * (y[2] - y[0]) + std::sin(t);
    return 0;
  };
  s.decay_rates = [&](double, std::span<const double>, std::span<double> rates) {
    rates[0] = rates[1] = 0;
    rates[2] = lambda;
  };
  s.decay_anchors = {-1, -1, 0};
  const std::vector<double> y0{0.1, 0.0, 0.0};
  const auto at_1s = [&](double h) {
    FixedStepIntegrator etd(s, y0, 0.0, {h});
    EXPECT_TRUE(etd.advance(1.0, 1.0)) << etd.error();
    return std::vector<double>(etd.state().begin(), etd.state().end());
  };
  const std::vector<double> reference = at_1s(1e-3 / 16);
  const auto error = [&](double h) { return std::abs(at_1s(h)[0] - reference[0]); };
  const double coarse = error(2e-3), fine = error(1e-3);
  std::printf("lambda h = %.2f: %.3g, lambda h = %.2f: %.3g (ratio %.1f)\n", lambda * 2e-3, coarse,
              lambda * 1e-3, fine, coarse / fine);
  EXPECT_GT(coarse / fine, 12.0);  // 16 for fourth order
}

TEST(FixedStepExponential, TakesTheRatesAgainOnlyWhereASwitchingFunctionChangesSide) {
  // y' = 1 - 10 y below y = 0.05 and 0.5 - 100 (y - 0.05) above it (the
  // same slope 0.5 at the switch, a kink as the dead zone's): the rate
  // changes where g = y - 0.05 crosses zero, and only there. The answer:
  // y = (1 - e^(-10 t)) / 10 up to t* = ln(2) / 10 (y = 0.05), then
  // y = 0.055 - 0.005 e^(-100 (t - t*)).
  int asked = 0;
  OdeSystem s;
  s.size = 1;
  const auto rate = [](double y) { return y < 0.05 ? 10.0 : 100.0; };
  s.rhs = [&](double, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = y[0] < 0.05 ? 1 - 10 * y[0] : 0.5 - 100 * (y[0] - 0.05);
    return 0;
  };
  s.switching_functions = 1;
  s.switching = [](double, std::span<const double> y, std::span<double> g) {
    g[0] = y[0] - 0.05;
    return 0;
  };
  s.decay_rates = [&](double, std::span<const double> y, std::span<double> rates) {
    ++asked;
    rates[0] = rate(y[0]);
  };
  const std::vector<double> y0{0.0};
  FixedStepIntegrator etd(s, y0, 0.0, {1e-2});
  ASSERT_TRUE(etd.advance(0.2, 0.2)) << etd.error();
  const double t_star = std::log(2.0) / 10;
  EXPECT_NEAR(etd.state()[0], 0.055 - 0.005 * std::exp(-100 * (0.2 - t_star)), 1e-12);
  EXPECT_EQ(etd.stats().kinks, 1);
  EXPECT_EQ(asked, 2);  // at the start and just past the kink
}

TEST(FixedStepExponential, RefusesAnAnchorAfterItsStateAndANegativeRate) {
  OdeSystem s = Relaxation{10}.system(true);
  const std::vector<double> y0{0.0, 0.0};
  s.decay_anchors = {1, -1};
  EXPECT_THROW(FixedStepIntegrator(s, y0, 0.0, {1e-3}), std::invalid_argument);
  s.decay_anchors = {-1};
  EXPECT_THROW(FixedStepIntegrator(s, y0, 0.0, {1e-3}), std::invalid_argument);
  s.decay_anchors = {-1, 0};
  s.decay_rates = [](double, std::span<const double>, std::span<double> rates) {
    rates[0] = 0;
    rates[1] = -1;
  };
  FixedStepIntegrator etd(s, y0, 0.0, {1e-3});
  EXPECT_FALSE(etd.advance(0.01, 0.01));
  EXPECT_NE(etd.error().find("must be finite and >= 0"), std::string::npos) << etd.error();
}

// ---- in sampled runs ----

TEST(FixedStepRuns, TheDefaultForTheReducedOrderIsTheFixedStepWithTheRuleSubSteps) {
  Scenario s = test::paper_scenario(LawKind::rigid, 0.3846);
  s.duration_s = 0.2;
  const FlexibleJointPlant plant(RobotModel(s.robot), s.plant);
  const double rho = plant_spectral_radius(plant);
  // The paper's robot, motors slipping. The stiffest mode, joint 1's motor
  // deflection at about k1 / (xi1 + Fv1) = 1547 1/s, is the exponential
  // stages' to integrate exactly; what is left for the stages is the link
  // modes, 186.5 1/s.
  EXPECT_GT(rho, 180);
  EXPECT_LT(rho, 190);
  const LawResult at_10kHz = simulate_law(s, 0);
  ASSERT_EQ(at_10kHz.status, RunStatus::ok) << at_10kHz.diverged_reason;
  EXPECT_EQ(at_10kHz.integrator_method, IntegrationMethod::fixed_step);
  EXPECT_EQ(at_10kHz.substeps_per_tick, 1);  // ceil(1e-4 x 186.5 / 0.05)
  // Every tick's sub-steps, plus one more step per located kink.
  EXPECT_EQ(at_10kHz.integrator_stats.steps,
            2000L * at_10kHz.substeps_per_tick + at_10kHz.integrator_stats.kinks);
  s.timing.rate_Hz = 1000;
  const LawResult at_1kHz = simulate_law(s, 0);
  EXPECT_EQ(at_1kHz.substeps_per_tick, 4);  // ceil(1e-3 x 186.5 / 0.05)
  s.integrator.substeps_per_tick = 3;
  EXPECT_EQ(simulate_law(s, 0).substeps_per_tick, 3);
  s.integrator.max_step_s = 1e-4;  // at least tick / max_step_s
  EXPECT_EQ(simulate_law(s, 0).substeps_per_tick, 10);
}

TEST(FixedStepRuns, AStiffPlantStaysOnCvodeUnlessAskedAndThenIsRefused) {
  Scenario s = test::paper_scenario(LawKind::rigid, 0.3846);
  s.duration_s = 0.05;
  // tanh friction: rho = Fs2 / (v_s Jm) = 3.61 / (1e-4 x 1e-4) = 3.6e8 1/s,
  // so the rule asks for 1e-4 x 3.6e8 / 0.1 = 360000 sub-steps per tick.
  s.plant.motor_inertia_kg_m2 = {1e-4, 1e-4};
  const LawResult automatic = simulate_law(s, 0);
  EXPECT_EQ(automatic.integrator_method, IntegrationMethod::cvode);
  EXPECT_EQ(automatic.substeps_per_tick, 0);
  s.integrator.method = IntegrationMethod::fixed_step;
  try {
    (void)simulate_law(s, 0);
    FAIL() << "fixed_step accepted 360000 sub-steps per tick";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].field, "integrator.substeps_per_tick");
    EXPECT_NE(e.issues()[0].limit.find("at most 10000 sub-steps per tick"), std::string::npos)
        << e.issues()[0].limit;
  }
  s.timing.mode = TimingMode::continuous;
  s.integrator.method = IntegrationMethod::automatic;
  EXPECT_EQ(simulate_law(s, 0).integrator_method, IntegrationMethod::cvode);  // no tick: CVODE
}

TEST(FixedStepRuns, ARunOverItsBudgetEndsAsBudget) {
  // 19 s at output_period 1e-5 s takes seconds; a 50 ms budget stops it,
  // through the right-hand side's out_of_time() or the sample check.
  Scenario s = test::paper_scenario(LawKind::mbc, 0.0143);
  s.duration_s = 19;
  s.output_period_s = 1e-5;
  s.wall_clock_budget_s = 0.05;
  const LawResult r = simulate_law(s, 0, {false, {}});
  EXPECT_EQ(r.integrator_method, IntegrationMethod::fixed_step);
  EXPECT_EQ(r.status, RunStatus::diverged);
  EXPECT_EQ(r.divergence_kind, DivergenceKind::budget) << r.divergence_summary;
  EXPECT_LT(r.wall_time_s, 0.5);
}

TEST(FixedStepRuns, AnUnstableLawDivergesAsUnderCvode) {
  // DESIGN.md 6.2: the rigid law at tr5 = 0.0143 s (kd = 700) sampled with
  // Jm = 0 is unstable at any rate.
  Scenario s = test::paper_scenario(LawKind::rigid, 0.0143);
  s.duration_s = 0.1;
  const LawResult fixed = simulate_law(s, 0);
  s.integrator.method = IntegrationMethod::cvode;
  const LawResult cvode = simulate_law(s, 0);
  ASSERT_EQ(cvode.status, RunStatus::diverged);
  ASSERT_EQ(fixed.status, RunStatus::diverged);
  EXPECT_EQ(fixed.divergence_kind, DivergenceKind::unstable) << fixed.divergence_summary;
  EXPECT_NEAR(fixed.end_time_s, cvode.end_time_s, 3e-4) << fixed.diverged_reason << " / " << cvode.diverged_reason;
}

}  // namespace
}  // namespace flextune
