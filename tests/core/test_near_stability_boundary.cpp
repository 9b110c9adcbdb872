// Continuous-timing MBC with a -10 % damping error just above its stability
// boundary (Table 5's damping row, presets/paper-table5.json): the
// torque/speed loop is nearly singular at rest, and the difference Jacobian
// must stay inside its domain (issue 14, point 7; difference_jacobian.hpp).
// Before the fix the run at tr5 = 0.0729 s stopped at 0.726 s with
// CV_CONV_FAILURE and the one at 0.0731 s took about 300 times the steps.
#include <gtest/gtest.h>

#include <iostream>

#include "flextune/simulation.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

/// presets/paper-table5.json's damping -10 % row at one tr5: MBC alone, Jm = 0,
/// no dry friction, continuous timing, 2 s, the default integrator settings.
Scenario damping_row(double tr5_s) {
  Scenario s = test::paper_scenario(LawKind::mbc, tr5_s);
  s.plant.dry_friction = false;
  s.timing.mode = TimingMode::continuous;
  s.laws[0].model_error = ModelErrorPercent{};
  s.laws[0].model_error->damping = -10;
  s.wall_clock_budget_s = 60;  // before the fix 0.0731 s took 9 to 19 s; a regression ends here, diverged
  return s;
}

TEST(NearStabilityBoundary, MbcDampingErrorSettlesInANormalNumberOfSteps) {
  const SimulationOptions metrics_only{false, {}};
  const LawResult inside = simulate_law(damping_row(0.08), 0, metrics_only);
  ASSERT_EQ(inside.status, RunStatus::ok) << inside.diverged_reason;
  for (double tr5 : {0.0729, 0.0731}) {
    const LawResult r = simulate_law(damping_row(tr5), 0, metrics_only);
    std::cout << "tr5 " << tr5 << " s: " << run_status_name(r.status) << ", " << r.integrator_stats.steps
              << " steps (tr5 0.08 s: " << inside.integrator_stats.steps << "), " << r.wall_time_s << " s\n";
    ASSERT_EQ(r.status, RunStatus::ok) << tr5 << ": " << r.diverged_reason;
    // Settled as Table 5 counts it: within 1 um of the goal for the last 0.2 s.
    ASSERT_TRUE(r.metrics.time_to_goal_precision_s.has_value()) << tr5;
    EXPECT_LE(*r.metrics.time_to_goal_precision_s, 1.8) << tr5;
    // The same order of steps as well inside the stable region (before: 300 times).
    EXPECT_LT(r.integrator_stats.steps, 3 * inside.integrator_stats.steps) << tr5;
  }
}

TEST(NearStabilityBoundary, AnUnstableRunCreepingTowardsTheLoopsFoldEndsPromptly) {
  // Stiffness -10 % at tr5 = 0.005 s runs away within 3 ms and then
  // approaches the fold of its torque/speed loop with ever smaller steps
  // (72,177 of them in 5 s before the creeping check); it must end as
  // unstable, as it did when the Jacobian failed there (4,964 steps).
  Scenario s = damping_row(0.005);
  s.laws[0].model_error = ModelErrorPercent{};
  s.laws[0].model_error->stiffness = -10;
  const LawResult r = simulate_law(s, 0, SimulationOptions{false, {}});
  std::cout << "stiffness -10 %, tr5 0.005 s: " << run_status_name(r.status) << " at " << r.end_time_s << " s, "
            << r.integrator_stats.steps << " steps: " << r.divergence_summary << "\n";
  ASSERT_EQ(r.status, RunStatus::diverged);
  EXPECT_EQ(r.divergence_kind, DivergenceKind::unstable);
  EXPECT_LT(r.end_time_s, 0.003);
  EXPECT_LT(r.integrator_stats.steps, 10000);
}

}  // namespace
}  // namespace flextune
