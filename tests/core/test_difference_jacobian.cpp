// The difference Jacobian of continuous-time runs (difference_jacobian.hpp)
// on right-hand sides with a domain boundary, a kink and a fold, against
// their exact derivatives.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flextune/difference_jacobian.hpp"

namespace flextune {
namespace {

constexpr double kBaseStep = 1e-6;  // the default relative increment at |y| = 1

/// Dead zone of half-width 1: slope 0 inside, 1 outside (kinks at +-1).
double dead_zone(double x) { return x > 1 ? x - 1 : (x < -1 ? x + 1 : 0.0); }

TEST(DifferenceJacobian, SmoothRightHandSideIsOneCentralDifferencePerState) {
  int evaluations = 0;
  const RightHandSide f = [&](double, std::span<const double> y, std::span<double> d) {
    ++evaluations;
    d[0] = std::exp(y[0]) * y[1];
    d[1] = std::sin(y[1]);
    return 0;
  };
  const std::vector<double> y{0.4, 1.1}, magnitude{1.0, 1.0};
  std::vector<double> jac(4);
  ASSERT_EQ(difference_jacobian(f, 0.0, y, magnitude, jac), 0);
  EXPECT_EQ(evaluations, 1 + 2 * 2);  // f(y), then y +- step per state: nothing retried
  const double expected[4] = {std::exp(y[0]) * y[1], std::exp(y[0]), 0, std::cos(y[1])};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(jac[static_cast<size_t>(i)], expected[i], 1e-8) << i;
}

/// f = (exp(x0) + x0 x1, x1^2), failing (status 1) for x0 > bound.
RightHandSide bounded_rhs(double bound) {
  return [bound](double, std::span<const double> y, std::span<double> d) {
    if (y[0] > bound) return 1;
    d[0] = std::exp(y[0]) + y[0] * y[1];
    d[1] = y[1] * y[1];
    return 0;
  };
}

TEST(DifferenceJacobian, NextToADomainBoundaryIsOneSidedAndCorrect) {
  // y0 = 1 lies 1e-10 below the boundary: y0 + step fails for every
  // increment down to 2^-6 of the base (about 1.6e-8), so the column is the
  // second-order backward difference over half the base increment, whose
  // error is step^2 f''' / 3 ~ 1e-13 plus round-off ~ 4 eps |f| / step ~ 1e-9.
  const std::vector<double> y{1.0, 0.5}, magnitude{1.0, 1.0};
  std::vector<double> jac(4);
  ASSERT_EQ(difference_jacobian(bounded_rhs(1.0 + 1e-10), 0.0, y, magnitude, jac), 0);
  for (double v : jac) EXPECT_TRUE(std::isfinite(v));
  EXPECT_NEAR(jac[0], std::exp(1.0) + 0.5, 1e-8);
  EXPECT_NEAR(jac[1], 1.0, 1e-8);
  EXPECT_NEAR(jac[2], 0.0, 1e-12);
  EXPECT_NEAR(jac[3], 1.0, 1e-8);
  // Without one-sided columns the failing side's status is returned.
  DifferenceJacobianSettings two_sided_only;
  two_sided_only.one_sided_at_boundary = false;
  EXPECT_EQ(difference_jacobian(bounded_rhs(1.0 + 1e-10), 0.0, y, magnitude, jac, two_sided_only), 1);
}

TEST(DifferenceJacobian, ABoundaryWithinTheBaseStepIsAvoidedByASmallerCentralStep) {
  // The boundary is 0.3 base increments away: a quarter increment fits on
  // both sides, and the central difference is accurate to step^2 f''' / 6.
  const std::vector<double> y{1.0, 0.5}, magnitude{1.0, 1.0};
  std::vector<double> jac(4);
  ASSERT_EQ(difference_jacobian(bounded_rhs(1.0 + 0.3 * kBaseStep), 0.0, y, magnitude, jac), 0);
  EXPECT_NEAR(jac[0], std::exp(1.0) + 0.5, 1e-8);
}

TEST(DifferenceJacobian, NoValidSideOrAnAbortIsReported) {
  // The domain is the single point y0 = 1: no increment is valid on either
  // side, so the rhs's status goes to CVODE, which cuts its step.
  const RightHandSide point = [](double, std::span<const double> y, std::span<double> d) {
    if (y[0] != 1.0) return 3;
    d[0] = y[0];
    return 0;
  };
  const std::vector<double> y{1.0}, magnitude{1.0};
  std::vector<double> jac(1);
  EXPECT_EQ(difference_jacobian(point, 0.0, y, magnitude, jac), 3);
  // A negative status (abort: the run's budget is spent) ends it at once,
  // without smaller increments.
  int evaluations = 0;
  const RightHandSide aborting = [&](double, std::span<const double> x, std::span<double> d) {
    if (++evaluations > 1) return -1;
    d[0] = x[0];
    return 0;
  };
  EXPECT_EQ(difference_jacobian(aborting, 0.0, y, magnitude, jac), -1);
  EXPECT_EQ(evaluations, 3);
}

/// f = (dz(x0) + 2 x1, x1): a dead-zone kink at x0 = 1.
const RightHandSide kinked = [](double, std::span<const double> y, std::span<double> d) {
  d[0] = dead_zone(y[0]) + 2 * y[1];
  d[1] = y[1];
  return 0;
};

TEST(DifferenceJacobian, NextToAKinkTakesTheSlopeOfItsOwnSide) {
  // 0.3 base increments from the kink, a central difference over the base
  // increment mixes the slopes 0 and 1 (it gives 0.65 or 0.35); a quarter
  // increment stays on one side and gives the exact slope.
  const std::vector<double> magnitude{1.0, 1.0};
  std::vector<double> jac(4);
  const std::vector<double> slipping{1.0 + 0.3 * kBaseStep, 0.2};
  ASSERT_EQ(difference_jacobian(kinked, 0.0, slipping, magnitude, jac), 0);
  EXPECT_NEAR(jac[0], 1.0, 1e-6);
  EXPECT_NEAR(jac[1], 2.0, 1e-8);
  const std::vector<double> sticking{1.0 - 0.3 * kBaseStep, 0.2};
  ASSERT_EQ(difference_jacobian(kinked, 0.0, sticking, magnitude, jac), 0);
  EXPECT_NEAR(jac[0], 0.0, 1e-6);
  EXPECT_NEAR(jac[1], 2.0, 1e-8);
}

TEST(DifferenceJacobian, ExactlyOnAKinkKeepsTheMeanOfTheTwoSlopes) {
  // Nothing avoids a kink at y itself: every increment gives the mean (to
  // round-off, eps / step ~ 1e-10 to 1e-7 over the increments tried).
  const std::vector<double> y{1.0, 0.2}, magnitude{1.0, 1.0};
  std::vector<double> jac(4);
  ASSERT_EQ(difference_jacobian(kinked, 0.0, y, magnitude, jac), 0);
  EXPECT_NEAR(jac[0], 0.5, 1e-6);
}

TEST(DifferenceJacobian, NextToAFoldTheCurvatureIsResolved) {
  // f = sqrt(b - x), as a solution branch ending at a fold b (the
  // torque/speed loop near a singular point), 3 base increments from it.
  // The base increment's central difference is 1.5 % off (the 25 % of
  // issue 14 was the same effect at a closer fold); smaller increments,
  // until the estimated error is 1e-3 of the entry, make it exact to 1e-5.
  const double b = 1.0 + 3 * kBaseStep;
  const RightHandSide fold = [b](double, std::span<const double> y, std::span<double> d) {
    if (y[0] > b) return 1;
    d[0] = std::sqrt(b - y[0]);
    return 0;
  };
  const std::vector<double> y{1.0}, magnitude{1.0};
  std::vector<double> jac(1);
  ASSERT_EQ(difference_jacobian(fold, 0.0, y, magnitude, jac), 0);
  const double exact = -0.5 / std::sqrt(b - y[0]);
  EXPECT_NEAR(jac[0] / exact, 1.0, 1e-5);
}

}  // namespace
}  // namespace flextune
