// Sweeps and the smallest-settling-tr5 search: known answers and determinism.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "flextune/errors.hpp"
#include "flextune/stability_search.hpp"
#include "flextune/sweep.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

Scenario continuous_paper(LawKind kind, double tr5) {
  Scenario s = test::paper_scenario(kind, tr5);
  s.timing.mode = TimingMode::continuous;
  s.duration_s = 1.5;
  return s;
}

TEST(Sweep, WithParameterSetsTheValueOnTheSelectedLawOnly) {
  Scenario s = continuous_paper(LawKind::mbc, 0.0143);
  LawSettings rigid;
  rigid.kind = LawKind::rigid;
  rigid.tr5_s = 0.3846;
  s.laws.push_back(rigid);
  const Scenario d = with_parameter(s, "model_error_percent.damping", -7.5, "mbc");
  ASSERT_EQ(d.laws.size(), 1u);
  ASSERT_TRUE(d.laws[0].model_error);
  EXPECT_EQ(d.laws[0].model_error->damping, -7.5);
  EXPECT_EQ(d.laws[0].model_error->stiffness, 0);
  const Scenario kd = with_parameter(s, "gains.kd", 123.0, "rigid");
  ASSERT_TRUE(kd.laws[0].gains);
  EXPECT_EQ(kd.laws[0].gains->kd(1), 123.0);
  EXPECT_NEAR(kd.laws[0].gains->kp(0), std::pow(5 / 0.3846, 2), 1e-9);  // kept from eq. 9
  const Scenario rate = with_parameter(s, "timing.rate_Hz", 5000, "");
  EXPECT_EQ(rate.timing.mode, TimingMode::sampled);
  EXPECT_EQ(rate.laws.size(), 2u);
}

TEST(Sweep, UnknownParameterLawAndBadValuesNameTheField) {
  const Scenario s = continuous_paper(LawKind::mbc, 0.0143);
  try {
    (void)with_parameter(s, "model_error_percent.dampng", 1, "");
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.issues()[0].field, "parameter");
    EXPECT_EQ(e.issues()[0].value, "model_error_percent.dampng");
    EXPECT_NE(e.issues()[0].limit.find("model_error_percent.damping"), std::string::npos);
  }
  try {
    (void)with_parameter(s, "tr5_s", 0.1, "pid");
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.issues()[0].field, "law");
    EXPECT_NE(e.issues()[0].limit.find("mbc"), std::string::npos);
  }
  try {
    (void)with_parameter(s, "model_error_percent.damping", -95, "");
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.issues()[0].field, "laws[0].model_error_percent.damping");
    EXPECT_EQ(e.issues()[0].limit, "must be in [-90, 200]");
  }
  EXPECT_THROW((void)with_parameter(s, "timing.delay_samples", 1.5, ""), ValidationError);
}

TEST(Sweep, ALawsOwnParameterIsAnAxisForTheLawsThatHaveIt) {
  Scenario s = continuous_paper(LawKind::mbc, 0.0143);
  LawSettings composite;
  composite.kind = LawKind::composite;
  composite.tr5_s = 0.05;
  s.laws.push_back(composite);
  const Scenario zeta = with_parameter(s, "parameters.deflection_damping_ratio", 2.5, "");
  ASSERT_EQ(zeta.laws.size(), 2u);
  EXPECT_TRUE(zeta.laws[0].parameters.empty());  // MBC has no such parameter: unchanged
  EXPECT_EQ(zeta.laws[1].parameters.at("deflection_damping_ratio"), 2.5);
  // A sweep of it runs: the composite's result moves with its damping ratio.
  const auto runs = run_sweep(s, "parameters.deflection_damping_ratio", {0.5, 3.0}, {"composite", 1});
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_NE(runs[0].result.laws.at(0).metrics.max_abs_ex_m, runs[1].result.laws.at(0).metrics.max_abs_ex_m);
  try {
    (void)with_parameter(s, "parameters.deflection_damping_ratio", 1.0, "mbc");
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.issues()[0].field, "parameter");
    EXPECT_NE(e.issues()[0].limit.find("no law swept has this parameter"), std::string::npos);
  }
  try {
    (void)with_parameter(s, "parameters.deflection_damping_ratio", -1.0, "");
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.issues()[0].field, "laws[1].parameters.deflection_damping_ratio");
  }
}

TEST(Sweep, GridIncludesBothEndsAndRejectsBadSteps) {
  EXPECT_EQ(sweep_grid(-10, 10, 5), (std::vector<double>{-10, -5, 0, 5, 10}));
  EXPECT_EQ(sweep_grid(0, 0.3, 0.1).size(), 4u);  // 0.3 / 0.1 rounds below 3 in floating point
  EXPECT_THROW((void)sweep_grid(0, 1, 0), ValidationError);
  EXPECT_THROW((void)sweep_grid(1, 0, 0.1), ValidationError);
  EXPECT_THROW((void)sweep_grid(0, 1, 1e-6), ValidationError);  // 1e6 points > 10000
}

TEST(Sweep, ResultsDoNotDependOnTheNumberOfThreads) {
  const Scenario s = continuous_paper(LawKind::mbc, 0.0143);
  const std::vector<double> values = {-2, -1, 0, 1, 2, 4};
  const auto one = run_sweep(s, "model_error_percent.stiffness", values, {"", 1});
  const auto two = run_sweep(s, "model_error_percent.stiffness", values, {"", 2});
  const auto six = run_sweep(s, "model_error_percent.stiffness", values, {"", 6});
  ASSERT_EQ(one.size(), values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    for (const auto* other : {&two, &six}) {
      const auto& a = one[i].result.laws[0].metrics;
      const auto& b = (*other)[i].result.laws[0].metrics;
      EXPECT_EQ((*other)[i].value, values[i]);
      // Bit for bit: each point is the same computation wherever it runs.
      EXPECT_EQ(a.max_abs_ex_m, b.max_abs_ex_m);
      EXPECT_EQ(a.final_tip_error_m, b.final_tip_error_m);
      EXPECT_EQ(a.mean_tip_error_m, b.mean_tip_error_m);
    }
  }
  // And the sweep really varied something.
  EXPECT_NE(one[0].result.laws[0].metrics.max_abs_ex_m, one[2].result.laws[0].metrics.max_abs_ex_m);
}

TEST(Sweep, EachPointIsValidatedOnceAndTheSearchNotAtAll) {
  // Issue 14 point 1: a point's scenario is validated where its value is set,
  // and its run takes it validated; a search sets each evaluated tr5 on a
  // validated scenario (range-checked) and validates nothing.
  const Scenario s = continuous_paper(LawKind::mbc, 0.0143);
  long before = scenario_validations();
  (void)run_sweep(s, "model_error_percent.stiffness", {-2, 0, 2}, {"", 1});
  EXPECT_EQ(scenario_validations() - before, 3);
  const ValidatedScenario validated(s);
  StabilitySearchSettings settings;
  settings.tr5_min_s = 0.005;
  settings.tr5_max_s = 0.5;
  settings.scan_points = 4;
  before = scenario_validations();
  const StabilitySearchResult r = find_minimum_settling_tr5(validated, 0, settings);
  EXPECT_EQ(r.simulations, 4);
  EXPECT_EQ(scenario_validations() - before, 0);
  before = scenario_validations();
  (void)find_minimum_linearly_stable_tr5(validated, 0, settings);
  EXPECT_EQ(scenario_validations() - before, 0);
  // A tr5 outside the limits is refused where it is set, naming the law's field.
  try {
    (void)validated.with_law_tr5(0, 1e3);
    FAIL() << "a tr5 of 1000 s was accepted";
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.issues().front().field, "laws[0].tr5_s");
  }
  EXPECT_THROW((void)validated.with_only_law(1), ValidationError);
}

TEST(StabilitySearch, FindsAKnownBoundaryWithinTheTolerance) {
  std::atomic<int> calls{0};
  const double boundary = 0.0321;
  const BoundarySearchResult r = find_lowest_passing(0.005, 1.0, 12, 1e-4, 2, [&](double x) {
    ++calls;
    return x >= boundary;
  });
  ASSERT_TRUE(r.lowest_passing);
  EXPECT_GE(*r.lowest_passing, boundary);
  EXPECT_LE(*r.lowest_passing, boundary * (1 + 1e-4));
  EXPECT_LT(r.highest_failing, boundary);
  EXPECT_EQ(r.evaluations, calls.load());
  EXPECT_FALSE(r.non_monotone);
  // Nothing passes: no answer. Everything passes: the lower end.
  EXPECT_FALSE(find_lowest_passing(0.005, 1.0, 6, 1e-3, 1, [](double) { return false; }).lowest_passing);
  EXPECT_EQ(*find_lowest_passing(0.005, 1.0, 6, 1e-3, 1, [](double) { return true; }).lowest_passing, 0.005);
  // Passing only inside an interval (a slow law fails to settle in time):
  // the lower boundary of the interval, and the failure above is reported.
  const auto interval =
      find_lowest_passing(0.01, 1.0, 5, 1e-4, 1, [](double x) { return x >= 0.05 && x <= 0.4; });
  ASSERT_TRUE(interval.lowest_passing);
  EXPECT_NEAR(*interval.lowest_passing, 0.05, 0.05 * 1e-4);
  EXPECT_TRUE(interval.non_monotone);
}

TEST(StabilitySearch, ExactContinuousMbcSettlesAtAnyGain) {
  // DESIGN.md 6.1: with Jm = 0, an exact model and continuous control the
  // link error obeys e'' + kd e' + kp e = 0 exactly, so even the fastest
  // tr5 of the bracket settles.
  const Scenario s = continuous_paper(LawKind::mbc, 0.0143);
  StabilitySearchSettings settings;
  settings.tr5_min_s = 0.005;
  settings.tr5_max_s = 0.5;
  settings.scan_points = 4;
  const StabilitySearchResult r = find_minimum_settling_tr5(s, 0, settings);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.tr5_s, 0.005);
  EXPECT_EQ(r.simulations, 4);
}

TEST(StabilitySearch, DampingUnderestimateNeedsASlowerResponse) {
  // DESIGN.md 6.5: a 10 % damping underestimate destabilises MBC at the
  // paper's gains; lower gains settle again.
  Scenario s = continuous_paper(LawKind::mbc, 0.0143);
  s.model_error.damping = -10;
  StabilitySearchSettings settings;
  settings.tr5_min_s = 0.0143;
  settings.tr5_max_s = 0.5;
  settings.scan_points = 6;
  settings.relative_tolerance = 0.02;
  const StabilitySearchResult r = find_minimum_settling_tr5(s, 0, settings);
  ASSERT_TRUE(r.found);
  EXPECT_GT(r.tr5_s, 0.0143);
  EXPECT_GT(r.largest_unsettled_tr5_s, 0.0143);
  EXPECT_LT(r.tr5_s / r.largest_unsettled_tr5_s, 1.02 + 1e-12);
  EXPECT_TRUE(settles(r.at_minimum, s.duration_s, settings.tail_s));
  EXPECT_NEAR(r.at_minimum.gains.kd(0), 10 / r.tr5_s, 1e-9);  // eq. 9 at the minimum
}

}  // namespace
}  // namespace flextune
