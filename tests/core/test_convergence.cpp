// Converged numbers only (convergence.hpp): the verdict rule on numbers made
// by hand, the tighter integrator, and real runs whose answers are known:
// MBC with an exact model tracks exactly (its tip errors are integration
// noise around 0), the rigid law's errors are real millimetres, and sampled
// MBC with dry friction has no answer that the integration does not move
// (its compensation Fs sign(dq) flips at ticks where dq sits near 0), while
// the same run without dry friction converges.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "flextune/convergence.hpp"
#include "flextune/simulation.hpp"
#include "paper_robot.hpp"

namespace flextune::test {
namespace {

constexpr double kFloor_m = 1e-7;

TEST(Convergence, AOnePercentChangeIsConverged) {
  const auto m = compare_metric("max_abs_ex_m", 2.00e-4, 2.019e-4, kFloor_m);
  EXPECT_EQ(m.verdict, Convergence::converged);
  EXPECT_NEAR(m.change, 1.9e-6, 1e-15);
  EXPECT_EQ(m.bound, 0);
}

TEST(Convergence, ALargerChangeAboveTheFloorIsNotConverged) {
  // 7.1 um against 3.1 um: the final error of sampled MBC with dry friction.
  const auto m = compare_metric("final_tip_error_m", 7.1e-6, 3.1e-6, kFloor_m);
  EXPECT_EQ(m.verdict, Convergence::not_converged);
}

TEST(Convergence, NoiseWithinTheFloorIsBelowResolutionWithAnUpperBound) {
  // MBC's max |ex| with an exact model: 7.3e-10 m, then 1.3e-10 m; the exact answer is 0.
  const auto m = compare_metric("max_abs_ex_m", 7.343e-10, 1.306e-10, kFloor_m);
  EXPECT_EQ(m.verdict, Convergence::below_resolution);
  // max(7.343e-10, 1.306e-10) + 6.037e-10 = 1.338e-9, rounded up to one digit.
  EXPECT_DOUBLE_EQ(m.bound, 2e-9);
  EXPECT_GE(m.bound, *m.value);
}

TEST(Convergence, AChangeWithinTheFloorOfAWellResolvedValueKeepsItsDigits) {
  // 1.11e-8 against 1.05e-8: 6 % but known to better than 10 % and within 0.1 um.
  EXPECT_EQ(compare_metric("mean_tip_error_m", 1.111e-8, 1.051e-8, kFloor_m).verdict, Convergence::converged);
}

TEST(Convergence, NeverAgainstATimeIsNotConvergedAndNeverTwiceIs) {
  const auto one = compare_metric("time_to_goal_precision_s", std::nullopt, 0.9, 1e-3);
  EXPECT_EQ(one.verdict, Convergence::not_converged);
  EXPECT_TRUE(std::isinf(one.change));
  EXPECT_EQ(compare_metric("time_to_goal_precision_s", std::nullopt, std::nullopt, 1e-3).verdict,
            Convergence::converged);
}

TEST(Convergence, TimesWithinOneSampleAreConvergedNotNoise) {
  LawMetrics a, b;
  a.time_to_precision_s = 0.002;
  b.time_to_precision_s = 0.003;
  ConvergenceFloors floors;
  floors.time_s = 1e-3;
  floors.angle_rad = 1e-7;
  const LawConvergence c = compare_metrics(a, b, true, floors);
  EXPECT_EQ(c.find("time_to_precision_s")->verdict, Convergence::converged);
  EXPECT_TRUE(c.converged());
}

TEST(Convergence, EveryMetricIsCheckedAndPerJointOnesByJoint) {
  const LawConvergence c = compare_metrics(LawMetrics(kJoints), LawMetrics(kJoints), true, ConvergenceFloors{});
  for (const char* name : {"max_abs_ex_m", "max_abs_ey_m", "mean_tip_error_m", "std_tip_error_m",
                           "mean_abs_joint_error_rad[0]", "mean_abs_joint_error_rad[1]", "std_joint_error_rad[0]",
                           "std_joint_error_rad[1]", "time_to_precision_s", "time_to_goal_precision_s",
                           "final_tip_error_m", "peak_deflection_rad[0]", "peak_deflection_rad[1]",
                           "settling_time_5pct_s"}) {
    ASSERT_NE(c.find(name), nullptr) << name;
  }
  EXPECT_EQ(c.metrics.size(), 14u);
}

TEST(Convergence, ADifferentStatusMakesEveryMetricNotConverged) {
  const LawConvergence c = compare_metrics(LawMetrics{}, LawMetrics{}, false, ConvergenceFloors{});
  EXPECT_FALSE(c.converged());
  for (const auto& m : c.metrics) EXPECT_EQ(m.verdict, Convergence::not_converged) << m.name;
}

TEST(Convergence, TheTighterIntegratorIsTenTimesTighter) {
  IntegratorSettings s;  // rtol 1e-8, atol 1e-10, 2e6 steps
  const IntegratorSettings cvode = tightened_integrator(s, IntegrationMethod::cvode, 0);
  EXPECT_EQ(cvode.method, IntegrationMethod::cvode);
  EXPECT_DOUBLE_EQ(cvode.relative_tolerance, 1e-9);
  EXPECT_DOUBLE_EQ(cvode.absolute_tolerance, 1e-11);
  EXPECT_EQ(cvode.max_steps, 8'000'000);
  const IntegratorSettings rk4 = tightened_integrator(s, IntegrationMethod::fixed_step, 2);
  EXPECT_EQ(rk4.method, IntegrationMethod::fixed_step);
  EXPECT_EQ(rk4.substeps_per_tick, 8);
  // Never past the scenario's limits.
  s.relative_tolerance = 1e-14;
  s.absolute_tolerance = 1e-16;
  s.max_steps = 100'000'000;
  const IntegratorSettings tightest = tightened_integrator(s, IntegrationMethod::cvode, 0);
  EXPECT_DOUBLE_EQ(tightest.relative_tolerance, 1e-14);
  EXPECT_DOUBLE_EQ(tightest.absolute_tolerance, 1e-16);
  EXPECT_EQ(tightest.max_steps, 100'000'000);
  EXPECT_EQ(tightened_integrator(s, IntegrationMethod::fixed_step, 5000).substeps_per_tick,
            ScenarioLimits::kMaxSubstepsPerTick);
}

TEST(Convergence, FloorsComeFromTheReachAndTheOutputPeriod) {
  const Scenario s = paper_scenario(LawKind::mbc, 0.0143);
  const ConvergenceFloors f = convergence_floors(s);
  EXPECT_DOUBLE_EQ(f.length_m, 1e-7);
  EXPECT_DOUBLE_EQ(f.angle_rad, 1e-7 / (kL1 + kL2));
  EXPECT_DOUBLE_EQ(f.time_s, 1e-3);
}

SimulationOptions checked() {
  SimulationOptions o;
  o.record_series = false;
  o.check_convergence = true;
  return o;
}

TEST(ConvergenceOfRuns, ExactMbcTracksWithinTheIntegrationsResolution) {
  Scenario s = paper_scenario(LawKind::mbc, 0.0143);
  s.timing.mode = TimingMode::continuous;
  const LawResult r = simulate_law(s, 0, checked());
  ASSERT_EQ(r.status, RunStatus::ok);
  ASSERT_TRUE(r.convergence);
  EXPECT_EQ(r.convergence->tightened.method, IntegrationMethod::cvode);
  EXPECT_DOUBLE_EQ(r.convergence->tightened.relative_tolerance, s.integrator.relative_tolerance / 10);
  // e'' + kd e' + kp e = 0 from e = 0: the exact tip error is 0, so whatever
  // digits the run prints are noise, and they are far below 1 um. A metric
  // that both runs find exactly 0 (the final error, since the plant's 2 x 2
  // solve is by its adjugate) is the exact answer, and converged.
  for (const char* name : {"max_abs_ex_m", "max_abs_ey_m", "final_tip_error_m"}) {
    const MetricConvergence* m = r.convergence->find(name);
    ASSERT_NE(m, nullptr);
    const bool exact = *m->value == 0 && *m->tightened == 0;
    EXPECT_EQ(m->verdict, exact ? Convergence::converged : Convergence::below_resolution)
        << name << " " << *m->value << " " << *m->tightened;
    if (!exact) {
      EXPECT_LT(m->bound, 1e-8) << name;
    }
  }
  EXPECT_NE(r.convergence->find("max_abs_ex_m")->verdict, Convergence::converged);  // noise, not 0
  EXPECT_TRUE(r.convergence->converged());
  // The check leaves the run's own result alone.
  const LawResult unchecked = simulate_law(s, 0);
  EXPECT_FALSE(unchecked.convergence);
  EXPECT_EQ(unchecked.metrics.max_abs_ex_m, r.metrics.max_abs_ex_m);
}

TEST(ConvergenceOfRuns, TheRigidLawsMillimetresAreConverged) {
  Scenario s = paper_scenario(LawKind::rigid, 0.3846);
  s.timing.mode = TimingMode::continuous;
  const LawResult r = simulate_law(s, 0, checked());
  ASSERT_TRUE(r.convergence);
  const MetricConvergence* ex = r.convergence->find("max_abs_ex_m");
  EXPECT_EQ(ex->verdict, Convergence::converged);
  EXPECT_GT(*ex->value, 1e-4);
  EXPECT_LT(ex->change, 1e-3 * *ex->value);
  EXPECT_TRUE(r.convergence->converged());
}

TEST(ConvergenceOfRuns, SampledMbcWithDryFrictionDoesNotConvergeAndWithoutItDoes) {
  Scenario s = paper_scenario(LawKind::mbc, 0.0143);  // sampled at 10 kHz, RK4
  const LawResult with_friction = simulate_law(s, 0, checked());
  ASSERT_EQ(with_friction.status, RunStatus::ok);
  ASSERT_TRUE(with_friction.convergence);
  EXPECT_EQ(with_friction.convergence->tightened.method, IntegrationMethod::fixed_step);
  EXPECT_EQ(with_friction.convergence->tightened.substeps_per_tick, 4 * with_friction.substeps_per_tick);
  EXPECT_FALSE(with_friction.convergence->converged());
  EXPECT_EQ(with_friction.convergence->find("final_tip_error_m")->verdict, Convergence::not_converged);

  s.plant.dry_friction = false;
  const LawResult without = simulate_law(s, 0, checked());
  ASSERT_TRUE(without.convergence);
  EXPECT_TRUE(without.convergence->converged());
}

}  // namespace
}  // namespace flextune::test
