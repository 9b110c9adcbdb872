// The CVODE wrapper on problems with known solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "flextune/cvode_integrator.hpp"
#include "flextune/difference_jacobian.hpp"

namespace flextune {
namespace {

OdeSystem exponential_decay() {
  OdeSystem system;
  system.size = 1;
  system.rhs = [](double, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = -y[0];
    return 0;
  };
  return system;
}

double max_error_against_exp(double rtol, double atol) {
  CvodeSettings settings;
  settings.relative_tolerance = rtol;
  settings.absolute_tolerance = atol;
  const std::vector<double> y0{1.0};
  CvodeIntegrator ode(exponential_decay(), y0, 0.0, settings);
  double worst = 0;
  for (int k = 1; k <= 100; ++k) {
    const double t = 0.05 * k;
    EXPECT_TRUE(ode.advance(t, 5.0)) << ode.error();
    EXPECT_DOUBLE_EQ(ode.time(), t);  // CV_NORMAL interpolates to t_out exactly
    worst = std::max(worst, std::abs(ode.state()[0] - std::exp(-t)));
  }
  return worst;
}

TEST(Cvode, ExponentialDecayWithinTolerance) {
  // BDF's global error is a small multiple of the local tolerance over 5 time
  // constants: 100 x rtol is generous, yet 1e-8 rules out a wrong solution.
  const double tight = max_error_against_exp(1e-10, 1e-12);
  EXPECT_LT(tight, 1e-8);
  const double loose = max_error_against_exp(1e-5, 1e-8);
  EXPECT_LT(loose, 1e-3);
  // Tightening the tolerance reduces the error.
  EXPECT_LT(tight, loose);
}

TEST(Cvode, NeverStepsPastTheStopTime) {
  // A right-hand side that records every time it is evaluated at: with a stop
  // time at every tick, no evaluation (and no returned time) may lie beyond it.
  double latest_evaluation = -1;
  OdeSystem system;
  system.size = 2;
  system.rhs = [&](double t, std::span<const double> y, std::span<double> dydt) {
    latest_evaluation = std::max(latest_evaluation, t);
    dydt[0] = y[1];
    dydt[1] = -y[0];
    return 0;
  };
  const std::vector<double> y0{1.0, 0.0};
  CvodeIntegrator ode(system, y0, 0.0, {});
  const double h = 1e-3;
  for (int k = 1; k <= 500; ++k) {
    const double t_stop = k * h;
    ASSERT_TRUE(ode.advance(t_stop, t_stop)) << ode.error();
    EXPECT_LE(ode.time(), t_stop);
    EXPECT_NEAR(ode.time(), t_stop, 1e-14);
    // Round-off in CVODE's t_n + h may overshoot by an ulp or so.
    EXPECT_LE(latest_evaluation, t_stop * (1 + 1e-12)) << "tick " << k;
  }
  // Harmonic oscillator: y = cos t; default tolerances 1e-8 / 1e-10.
  EXPECT_NEAR(ode.state()[0], std::cos(0.5), 1e-6);
  // t_out before t_stop: returns at t_out.
  ASSERT_TRUE(ode.advance(0.6, 0.75));
  EXPECT_DOUBLE_EQ(ode.time(), 0.6);
  EXPECT_LE(latest_evaluation, 0.75 * (1 + 1e-12));
}

TEST(Cvode, AnalyticJacobianIsUsed) {
  // Stiff linear problem y' = -1000 (y - cos t): the solution relaxes to
  // cos t + 1000 sin t ... use the known exact solution with y(0) = 0:
  // y = (1e6 cos t + 1e3 sin t - 1e6 e^{-1000 t}) / (1e6 + 1).
  OdeSystem system;
  system.size = 1;
  system.rhs = [](double t, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = -1000.0 * (y[0] - std::cos(t));
    return 0;
  };
  int jacobian_calls = 0;
  system.jacobian = [&](double, std::span<const double>, std::span<double> jac) {
    ++jacobian_calls;
    jac[0] = -1000.0;
    return 0;
  };
  CvodeSettings settings;
  settings.relative_tolerance = 1e-10;
  settings.absolute_tolerance = 1e-12;
  const std::vector<double> y0{0.0};
  CvodeIntegrator ode(system, y0, 0.0, settings);
  ASSERT_TRUE(ode.advance(2.0, 2.0)) << ode.error();
  const double t = 2.0;
  const double exact = (1e6 * std::cos(t) + 1e3 * std::sin(t) - 1e6 * std::exp(-1000 * t)) / (1e6 + 1);
  EXPECT_NEAR(ode.state()[0], exact, 1e-8);
  EXPECT_GT(jacobian_calls, 0);
  EXPECT_EQ(ode.stats().jacobian_evaluations, jacobian_calls);
  EXPECT_GT(ode.stats().steps, 0);
}

TEST(Cvode, FailingRightHandSideIsReported) {
  OdeSystem system;
  system.size = 1;
  system.rhs = [](double t, std::span<const double> y, std::span<double> dydt) {
    if (t > 0.5) return -1;  // unrecoverable
    dydt[0] = -y[0];
    return 0;
  };
  const std::vector<double> y0{1.0};
  CvodeIntegrator ode(system, y0, 0.0, {});
  EXPECT_TRUE(ode.advance(0.25, 0.25)) << ode.error();
  EXPECT_TRUE(ode.error().empty());
  EXPECT_FALSE(ode.advance(1.0, 1.0));
  EXPECT_FALSE(ode.error().empty());
  EXPECT_LE(ode.time(), 0.5 + 1e-12);
}

TEST(Cvode, FailingFromTheStartAndThrowingRightHandSides) {
  {
    OdeSystem system;
    system.size = 1;
    system.rhs = [](double, std::span<const double>, std::span<double>) { return -1; };
    const std::vector<double> y0{1.0};
    CvodeIntegrator ode(system, y0, 0.0, {});
    EXPECT_FALSE(ode.advance(1.0, 1.0));
    EXPECT_FALSE(ode.error().empty());
  }
  {
    // An exception must not cross the C boundary: it becomes a failure.
    OdeSystem system;
    system.size = 1;
    system.rhs = [](double t, std::span<const double>, std::span<double> dydt) -> int {
      if (t > 0.1) throw std::runtime_error("boom");
      dydt[0] = 0;
      return 0;
    };
    const std::vector<double> y0{1.0};
    CvodeIntegrator ode(system, y0, 0.0, {});
    EXPECT_FALSE(ode.advance(1.0, 1.0));
    EXPECT_FALSE(ode.error().empty());
  }
  {
    // Always "recoverable" failures: CVODE gives up after its retry limit.
    OdeSystem system;
    system.size = 1;
    system.rhs = [](double t, std::span<const double> y, std::span<double> dydt) {
      if (t > 0.1) return 1;
      dydt[0] = -y[0];
      return 0;
    };
    const std::vector<double> y0{1.0};
    CvodeIntegrator ode(system, y0, 0.0, {});
    EXPECT_FALSE(ode.advance(1.0, 1.0));
    EXPECT_FALSE(ode.error().empty());
  }
}

TEST(Cvode, ReinitialiseFromNewState) {
  const std::vector<double> y0{1.0};
  CvodeIntegrator ode(exponential_decay(), y0, 0.0, {});
  ASSERT_TRUE(ode.advance(1.0, 1.0));
  const std::vector<double> y1{2.0};
  ode.reinitialise(y1);
  ASSERT_TRUE(ode.advance(2.0, 2.0));
  EXPECT_NEAR(ode.state()[0], 2.0 * std::exp(-1.0), 1e-6);  // default tolerances 1e-8 / 1e-10
}

TEST(Cvode, SwitchingFunctionRestartsAtTheKink) {
  // y' = -y while y > 1/2, y' = -2 y below: a kink at y = 1/2, reached at
  // t1 = ln 2. Exact: y(2) = exp(-2 (2 - ln 2)) / 2.
  OdeSystem system;
  system.size = 1;
  system.rhs = [](double, std::span<const double> y, std::span<double> dydt) {
    dydt[0] = y[0] > 0.5 ? -y[0] : -2 * y[0];
    return 0;
  };
  system.switching_functions = 1;
  system.switching = [](double, std::span<const double> y, std::span<double> g) {
    g[0] = y[0] - 0.5;
    return 0;
  };
  CvodeSettings settings;
  settings.relative_tolerance = 1e-10;
  settings.absolute_tolerance = 1e-12;
  const std::vector<double> y0{1.0};
  CvodeIntegrator ode(system, y0, 0.0, settings);
  ASSERT_TRUE(ode.advance(0.5, 2.0)) << ode.error();
  EXPECT_EQ(ode.stats().restarts, 0);  // before the kink
  ASSERT_TRUE(ode.advance(2.0, 2.0)) << ode.error();
  EXPECT_DOUBLE_EQ(ode.time(), 2.0);  // the kink ends a call early; advance goes on to t_out
  EXPECT_GE(ode.stats().restarts, 1);
  const double exact = 0.5 * std::exp(-2 * (2 - std::log(2.0)));
  // The root is located to round-off; BDF's global error after two decay
  // phases and a restart at order 1 is ~100 rtol (measured 1.2e-8 relative at
  // rtol 1e-10; 1.0e-7 at rtol 1e-8): 1e-7 relative. A missed or misplaced
  // kink changes the decay rate of the second phase and the result at order 1.
  EXPECT_NEAR(ode.state()[0], exact, 1e-7 * exact);
}

TEST(Cvode, StatisticsSurviveRestarts) {
  const std::vector<double> y0{1.0};
  CvodeIntegrator ode(exponential_decay(), y0, 0.0, {});
  ASSERT_TRUE(ode.advance(1.0, 1.0));
  const IntegratorStats before = ode.stats();
  ode.reinitialise();
  ASSERT_TRUE(ode.advance(2.0, 2.0));
  const IntegratorStats after = ode.stats();
  EXPECT_GT(after.steps, before.steps);  // totals, not counters zeroed by CVodeReInit
  EXPECT_GE(after.rhs_evaluations, before.rhs_evaluations);
  EXPECT_EQ(after.restarts, before.restarts + 1);
}

TEST(Cvode, CentralDifferenceJacobian) {
  // f(y) = (y0^2 y1, sin y1, 1e-5 y2 / y0): the third state is tiny (like
  // MBC's deflection estimate), so its increment comes from its typical magnitude.
  const RightHandSide f = [](double, std::span<const double> y, std::span<double> d) {
    d[0] = y[0] * y[0] * y[1];
    d[1] = std::sin(y[1]);
    d[2] = 1e-5 * y[2] / y[0];
    return 0;
  };
  const std::vector<double> y{1.5, 0.7, 2e-12}, magnitude{1.0, 1.0, 1e-5};
  std::vector<double> jac(9);
  ASSERT_EQ(difference_jacobian(f, 0.0, y, magnitude, jac), 0);
  const double expected[9] = {2 * y[0] * y[1], y[0] * y[0], 0,
                              0, std::cos(y[1]), 0,
                              -1e-5 * y[2] / (y[0] * y[0]), 0, 1e-5 / y[0]};
  // Step 1e-6 max(|y|, magnitude): truncation ~1e-12, round-off ~eps |f| / step ~1e-10.
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(jac[static_cast<size_t>(i)], expected[i], 1e-8 * (1 + std::abs(expected[i]))) << i;
  EXPECT_NEAR(jac[8], 1e-5 / 1.5, 1e-12);  // the small column is accurate too (relative 1e-7)
  // A failing right-hand side is passed through.
  const RightHandSide failing = [](double, std::span<const double>, std::span<double>) { return 7; };
  EXPECT_EQ(difference_jacobian(failing, 0.0, y, magnitude, jac), 7);
}

}  // namespace
}  // namespace flextune
