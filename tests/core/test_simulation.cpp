// Whole runs of simulate_law on the paper's robot and move: known answers
// (exact tracking, convergence in Jm, sampling limits) and the divergence
// and stability findings of DESIGN.md section 6.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <vector>

#include "flextune/simulation.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

double max_tip_error(const LawResult& r) { return std::max(r.metrics.max_abs_ex_m, r.metrics.max_abs_ey_m); }

// ---- DESIGN.md 6.1: MBC with an exact model and continuous timing ----

/// MBC at the paper's tr5 = 0.0143 s, Jm = 0, continuous timing, exact model.
/// Dry friction is set to zero: the robot starts at rest, where the real
/// plant sticks until |r| > Fs, which the law's sign(0) = 0 compensation does
/// not describe, so the error equation e'' + kd e' + kp e = 0 would not hold
/// in the first instants. Viscous friction is kept (the law compensates it exactly).
Scenario exact_mbc_scenario(double rtol, double atol) {
  Scenario s = test::paper_scenario(LawKind::mbc, 0.0143);
  for (auto& j : s.robot.joints) j.dry_friction_N_m = 0;
  s.timing.mode = TimingMode::continuous;
  s.duration_s = 1.2;
  s.integrator.relative_tolerance = rtol;
  s.integrator.absolute_tolerance = atol;
  return s;
}

TEST(Simulation, ExactMbcContinuousTracksToIntegratorTolerance) {
  const SimulationOptions no_series{false, {}};
  const LawResult tight = simulate_law(exact_mbc_scenario(1e-10, 1e-12), 0, no_series);
  const LawResult loose = simulate_law(exact_mbc_scenario(1e-7, 1e-9), 0, no_series);
  std::cout << "exact MBC max tip error: tight " << max_tip_error(tight) << " m, loose " << max_tip_error(loose)
            << " m\n";
  ASSERT_EQ(tight.status, RunStatus::ok) << tight.diverged_reason;
  ASSERT_EQ(loose.status, RunStatus::ok) << loose.diverged_reason;
  // The error equation is homogeneous with zero initial conditions, so the
  // only error is the integrator's: with rtol 1e-10 on angles ~2 rad and
  // atol 1e-12, a global error of ~1e-9 rad gives ~1e-9 m at the tip
  // (|J| ~ 0.6 m/rad). The paper's millimetre errors would fail this by 1e5.
  EXPECT_LT(max_tip_error(tight), 1e-8);
  EXPECT_LT(max_tip_error(tight), max_tip_error(loose));  // tightening the tolerance helps
  EXPECT_LT(tight.metrics.final_tip_error_m, 1e-8);
  ASSERT_TRUE(tight.metrics.time_to_precision_s.has_value());
  EXPECT_EQ(*tight.metrics.time_to_precision_s, 0.0);  // inside the 1 um band throughout
}

TEST(Simulation, ContinuousMbcDampingErrorSide) {
  // DESIGN.md 6.5: underestimating the damping by 10 % puts a real pole in the
  // right half plane (a kd eps / (xi (1 + eps)) ~ 28 * 0.1 / 0.9 > 1 for joint 2);
  // overestimating is benign.
  const SimulationOptions no_series{false, {}};
  Scenario under = exact_mbc_scenario(1e-8, 1e-10);
  under.model_error.damping = -10;
  under.wall_clock_budget_s = 30;
  const LawResult diverged = simulate_law(under, 0, no_series);
  std::cout << "MBC -10 % damping: " << run_status_name(diverged.status) << " at " << diverged.end_time_s << " s ("
            << diverged.diverged_reason << ")\n";
  EXPECT_EQ(diverged.status, RunStatus::diverged);
  EXPECT_LT(diverged.end_time_s, 0.5);

  Scenario over = exact_mbc_scenario(1e-8, 1e-10);
  over.model_error.damping = 10;
  const LawResult stable = simulate_law(over, 0, no_series);
  std::cout << "MBC +10 % damping: max tip error " << max_tip_error(stable) << " m, final "
            << stable.metrics.final_tip_error_m << " m\n";
  ASSERT_EQ(stable.status, RunStatus::ok) << stable.diverged_reason;
  // Stable and settled: the 1 um band is reached before the end of the run.
  EXPECT_TRUE(stable.metrics.time_to_precision_s.has_value());
  EXPECT_LT(stable.metrics.final_tip_error_m, 1e-6);
}

// ---- DESIGN.md 6.2: the rigid law at the paper's gains with sampled control ----

TEST(Simulation, RigidLawAtPaperGainsDivergesAndReturns) {
  Scenario s = test::paper_scenario(LawKind::rigid, 0.0143);
  s.timing.mode = TimingMode::sampled;
  s.timing.rate_Hz = 10000;
  s.wall_clock_budget_s = 30;
  const auto started = std::chrono::steady_clock::now();
  const LawResult r = simulate_law(s, 0, {false, {}});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cout << "rigid at tr5 = 0.0143 s: " << run_status_name(r.status) << " at " << r.end_time_s << " s ("
            << r.diverged_reason << "), wall " << wall << " s\n";
  EXPECT_EQ(r.status, RunStatus::diverged);
  EXPECT_FALSE(r.diverged_reason.empty());
  // kd a ~ 700 * 2 N m s/rad against xi + Fv = 80.6 (joint 1): the instability
  // grows by a factor of ~kd a / (xi + Fv) per sample and takes well under the move.
  EXPECT_LT(r.end_time_s, 0.5);
  EXPECT_LT(wall, 30.0);  // returned, within its budget
}

// ---- Sampled control converges to continuous control ----

/// The rigid law at tr5 = 0.3846 s (kp = 169, kd = 26): kd a22 = 13.7 < xi2 + Fv2
/// = 21.9 and kd a11 < xi1 + Fv1, so it is stable with sampled control (DESIGN 6.2).
Scenario rigid_scenario() {
  Scenario s = test::paper_scenario(LawKind::rigid, 0.3846);
  s.duration_s = 1.2;
  s.integrator.relative_tolerance = 1e-10;
  s.integrator.absolute_tolerance = 1e-12;
  return s;
}

/// Same, without dry friction. With Jm = 0 the plant sticks whenever the motor
/// is at rest and |r| <= Fs, and the law's Fs^ sign(dq) is then 0: sampled
/// control takes that branch (the motor sticks at the start of the move), while
/// continuous control solves the torque/speed loop on the non-sticking branch
/// (algebraic_loop.hpp folds Fs^ into the dead zone). The two runs then differ
/// by ~2.6 mm at the tip at any sample rate, so convergence in the sample time
/// (or in Jm, whose full order uses tanh friction) can only be checked with Fs = 0.
Scenario rigid_scenario_without_dry_friction() {
  Scenario s = rigid_scenario();
  for (auto& j : s.robot.joints) j.dry_friction_N_m = 0;
  return s;
}

TEST(Simulation, SampledConvergesToContinuousAsTheRateGrows) {
  Scenario continuous = rigid_scenario_without_dry_friction();
  continuous.timing.mode = TimingMode::continuous;
  Scenario fast = rigid_scenario_without_dry_friction();
  fast.timing.rate_Hz = 100000;
  Scenario slow = rigid_scenario_without_dry_friction();
  slow.timing.rate_Hz = 10000;
  const LawResult c = simulate_law(continuous, 0);
  const LawResult f = simulate_law(fast, 0);
  const LawResult d = simulate_law(slow, 0);
  ASSERT_EQ(c.status, RunStatus::ok) << c.diverged_reason;
  ASSERT_EQ(f.status, RunStatus::ok) << f.diverged_reason;
  ASSERT_EQ(d.status, RunStatus::ok) << d.diverged_reason;
  ASSERT_EQ(c.series.size(), f.series.size());
  const double diff_fast = test::max_tip_difference(c.series, f.series);
  const double diff_slow = test::max_tip_difference(c.series, d.series);
  std::cout << "continuous vs 100 kHz: " << diff_fast << " m, vs 10 kHz: " << diff_slow << " m; max tip error "
            << max_tip_error(c) << " m\n";
  // A zero-order hold delays the torque by h/2 on average: a first-order error
  // in h. Measured 1.0e-6 m at 100 kHz (so not the 1e-7 m first expected: that
  // needs ~1 MHz) and 9.6e-6 m at 10 kHz, against a tracking error of 0.27 mm.
  EXPECT_LT(diff_fast, 2e-6);
  EXPECT_LT(diff_fast, 0.01 * max_tip_error(c));
  // First order: 10x the rate, ~10x smaller difference (5..20 accepted).
  EXPECT_GT(diff_slow / diff_fast, 5.0);
  EXPECT_LT(diff_slow / diff_fast, 20.0);
  EXPECT_GT(max_tip_error(c), 1e-4);  // the compared signal is not itself negligible
}

TEST(Simulation, DelayChangesTheRunAndReinitialisationDoesNot) {
  // The paper's friction, sampled at 10 kHz. rtol 1e-12: the reinitialisation
  // changes only the integration error, which over 12000 torque jumps is
  // ~5e-8 m at rtol 1e-10 and ~4e-9 m at rtol 1e-12.
  // CVODE explicitly: the fixed step has no history to restart, so with it
  // reinit_at_ticks would change nothing and this could not fail.
  Scenario base = rigid_scenario();
  base.integrator.method = IntegrationMethod::cvode;
  base.integrator.relative_tolerance = 1e-12;
  base.integrator.absolute_tolerance = 1e-14;
  Scenario delayed = base;
  delayed.timing.delay_samples = 1;
  Scenario reinit = base;
  reinit.integrator.reinit_at_ticks = true;
  const LawResult r0 = simulate_law(base, 0);
  const LawResult r1 = simulate_law(delayed, 0);
  const LawResult r2 = simulate_law(reinit, 0);
  ASSERT_EQ(r0.status, RunStatus::ok) << r0.diverged_reason;
  ASSERT_EQ(r1.status, RunStatus::ok) << r1.diverged_reason;
  ASSERT_EQ(r2.status, RunStatus::ok) << r2.diverged_reason;
  const double delay_effect = test::max_tip_difference(r0.series, r1.series);
  const double reinit_effect = test::max_tip_difference(r0.series, r2.series);
  std::cout << "delay 1 sample: " << delay_effect << " m; reinit: " << reinit_effect << " m\n";
  // One sample of delay (100 us) is a real change (measured 2.7e-5 m) ...
  EXPECT_GT(delay_effect, 1e-6);
  // ... restarting BDF at the ticks is not.
  EXPECT_LT(reinit_effect, 1e-8);
}

// ---- The full order converges to the reduced order as Jm -> 0 ----

TEST(Simulation, FullOrderConvergesToReducedOrderAsJmVanishes) {
  // Sampled at 2 kHz (the rigid law at tr5 = 0.3846 s is stable in both
  // orders; 10 kHz works too but costs 5x the steps: after every torque jump
  // BDF resolves the motor transient Jm / (xi + Fv), 0.1 us at Jm = 1e-5).
  // Fs = 0: see rigid_scenario_without_dry_friction.
  Scenario base = rigid_scenario_without_dry_friction();
  base.timing.rate_Hz = 2000;
  base.duration_s = 1.0;
  const LawResult reduced = simulate_law(base, 0);
  ASSERT_EQ(reduced.status, RunStatus::ok) << reduced.diverged_reason;
  std::vector<double> diffs;
  for (double jm : {1e-3, 1e-4, 1e-5}) {
    Scenario s = base;
    s.plant.motor_inertia_kg_m2 = {jm, jm};
    const LawResult full = simulate_law(s, 0);
    ASSERT_EQ(full.status, RunStatus::ok) << "Jm = " << jm << ": " << full.diverged_reason;
    diffs.push_back(test::max_tip_difference(full.series, reduced.series));
    std::cout << "Jm = " << jm << ": max tip difference " << diffs.back() << " m, steps "
              << full.integrator_stats.steps << ", wall " << full.wall_time_s << " s\n";
  }
  // Measured 1.4e-5, 1.4e-6, 1.2e-7 m: proportional to Jm.
  for (size_t i = 1; i < diffs.size(); ++i) {
    EXPECT_LT(diffs[i], diffs[i - 1]);
    // A factor ~10 per decade of Jm (5..20 accepted).
    EXPECT_GT(diffs[i - 1] / diffs[i], 5.0);
    EXPECT_LT(diffs[i - 1] / diffs[i], 20.0);
  }
  EXPECT_LT(diffs.back(), 1e-3 * max_tip_error(reduced));
}

TEST(Simulation, FullOrderConvergesToReducedOrderContinuous) {
  // The same limit with continuous timing (cheap: ~1400 steps per run).
  Scenario base = rigid_scenario_without_dry_friction();
  base.timing.mode = TimingMode::continuous;
  const LawResult reduced = simulate_law(base, 0);
  ASSERT_EQ(reduced.status, RunStatus::ok) << reduced.diverged_reason;
  std::vector<double> diffs;
  for (double jm : {1e-3, 1e-4, 1e-5}) {
    Scenario s = base;
    s.plant.motor_inertia_kg_m2 = {jm, jm};
    const LawResult full = simulate_law(s, 0);
    ASSERT_EQ(full.status, RunStatus::ok) << "Jm = " << jm << ": " << full.diverged_reason;
    diffs.push_back(test::max_tip_difference(full.series, reduced.series));
  }
  std::cout << "continuous: " << diffs[0] << " " << diffs[1] << " " << diffs[2] << " m\n";
  for (size_t i = 1; i < diffs.size(); ++i) {
    EXPECT_GT(diffs[i - 1] / diffs[i], 5.0);
    EXPECT_LT(diffs[i - 1] / diffs[i], 20.0);
  }
}

}  // namespace
}  // namespace flextune
