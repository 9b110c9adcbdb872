// How a diverged run is classified (DivergenceKind, docs/model.md "Unstable,
// solver failure or budget") and how its series ends: the runs of DESIGN.md
// 6.2 that are unstable whatever stops them, a solver failure with the motion
// in its normal range, the two budgets, and the final sample at the last
// state the integrator reached.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "flextune/simulation.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

void print(const char* name, const LawResult& r) {
  std::cout << name << ": " << run_status_name(r.status) << " at " << r.end_time_s << " s, "
            << divergence_kind_name(r.divergence_kind) << ": " << r.divergence_summary << " [" << r.diverged_reason
            << "]\n";
}

bool finite(const Sample& s) {
  return std::isfinite(s.t_s) && s.q.allFinite() && s.qe.allFinite() && s.qd.allFinite() && s.tip.allFinite() &&
         s.tip_desired.allFinite();
}

/// The rigid law at MBC's response time, sampled at 10 kHz with Jm = 0: as
/// presets/rigid-at-mbc-gains.json's first law. kd a ~ 700 * 2 N m s/rad
/// against xi1 + Fv1 = 80.6 N m s/rad: the held torque grows ~17 times per
/// sample (DESIGN.md 6.2), and CVODE, not the tip-error bound, stops the run.
Scenario rigid_at_mbc_gains() {
  Scenario s = test::paper_scenario(LawKind::rigid, 0.0143);
  s.timing.mode = TimingMode::sampled;
  s.timing.rate_Hz = 10000;
  s.wall_clock_budget_s = 30;
  return s;
}

/// Feedforward + PD at the paper's gains, sampled at 10 kHz, Jm = 0: as
/// presets/paper-table4-sampled.json's third law. Kd a22 against xi2 + Fv2 =
/// 21.9 N m s/rad: unstable at any sample rate (DESIGN.md 6.2).
Scenario feedforward_sampled() {
  Scenario s = test::paper_scenario(LawKind::feedforward_pd, 0.103);
  s.laws[0].gains = Gains{{4441, 4441}, {184, 184}};
  s.timing.mode = TimingMode::sampled;
  s.timing.rate_Hz = 10000;
  s.wall_clock_budget_s = 30;
  return s;
}

TEST(Divergence, AnOkRunHasNoDivergenceAndNoExtraSample) {
  Scenario s = test::paper_scenario(LawKind::rigid, 0.3846);
  s.duration_s = 0.2;
  const LawResult r = simulate_law(s, 0);
  ASSERT_EQ(r.status, RunStatus::ok) << r.diverged_reason;
  EXPECT_EQ(r.divergence_kind, DivergenceKind::none);
  EXPECT_EQ(r.divergence_summary, "");
  EXPECT_EQ(r.diverged_reason, "");
  EXPECT_EQ(static_cast<long>(r.series.size()), r.metrics.samples);
  EXPECT_DOUBLE_EQ(r.series.back().t_s, 0.2);
  EXPECT_STREQ(divergence_kind_name(DivergenceKind::none), "none");
}

TEST(Divergence, RigidAtMbcGainsIsUnstableThoughTheSolverStopsIt) {
  // CVODE explicitly: this is about a solver failure classified from the
  // state (the fixed step's own divergence: test_fixed_step.cpp).
  Scenario s = rigid_at_mbc_gains();
  s.integrator.method = IntegrationMethod::cvode;
  const LawResult r = simulate_law(s, 0);
  print("rigid tr5 0.0143 s, 10 kHz", r);
  ASSERT_EQ(r.status, RunStatus::diverged);
  EXPECT_EQ(r.divergence_kind, DivergenceKind::unstable);
  // The raw reason stays CVODE's; the summary says what it means.
  EXPECT_NE(r.diverged_reason.find("CVODE"), std::string::npos) << r.diverged_reason;
  EXPECT_NE(r.divergence_summary.find("The solver gave up at"), std::string::npos) << r.divergence_summary;
  EXPECT_NE(r.divergence_summary.find("unstable at these settings"), std::string::npos) << r.divergence_summary;
  EXPECT_LT(r.end_time_s, 0.01);

  // Without dry friction it runs away sooner (docs/reproduction.md, C6).
  Scenario frictionless = rigid_at_mbc_gains();
  frictionless.plant.dry_friction = false;
  const LawResult f = simulate_law(frictionless, 0);
  print("the same without dry friction", f);
  ASSERT_EQ(f.status, RunStatus::diverged);
  EXPECT_EQ(f.divergence_kind, DivergenceKind::unstable);
  EXPECT_LT(f.end_time_s, 0.002);
}

TEST(Divergence, FeedforwardSampledIsUnstable) {
  const LawResult r = simulate_law(feedforward_sampled(), 0);
  print("feedforward + PD, 10 kHz", r);
  ASSERT_EQ(r.status, RunStatus::diverged);
  EXPECT_EQ(r.divergence_kind, DivergenceKind::unstable);
  EXPECT_LT(r.end_time_s, 0.05);
}

TEST(Divergence, MbcWithMotorInertiaInContinuousTimeIsUnstable) {
  // DESIGN.md 6.3: with Jm > 0 MBC's estimated deflection rate closes a loop
  // of gain about a kd / xi with the wrong sign; the motor runs away within
  // a millisecond and CVODE fails on it (docs/reproduction.md, C4).
  // At t_r5% = 0.1 s with Jm = 1e-3 kg m^2 the motor speeds' own loop grows
  // so fast (e-fold in nanoseconds) that CVODE stops before any speed passes
  // the runaway bound: the loop linearised at the last state shows it
  // (motor_speed_feedback.hpp), not the state's size.
  struct Case {
    double tr5_s, jm_kg_m2;
    const char* says;
  };
  for (const Case c : {Case{0.0143, 1e-4, "times the move's peak joint speed"},
                       Case{0.1, 1e-3, "so with motor inertia the motor speeds run away, e-fold every "}}) {
    Scenario s = test::paper_scenario(LawKind::mbc, c.tr5_s);
    s.timing.mode = TimingMode::continuous;
    s.plant.motor_inertia_kg_m2 = {c.jm_kg_m2, c.jm_kg_m2};
    s.wall_clock_budget_s = 30;
    s.duration_s = 0.05;
    const LawResult r = simulate_law(s, 0);
    print("MBC continuous with motor inertia", r);
    ASSERT_EQ(r.status, RunStatus::diverged);
    EXPECT_EQ(r.divergence_kind, DivergenceKind::unstable);
    EXPECT_NE(r.divergence_summary.find(c.says), std::string::npos) << r.divergence_summary;
    if (c.tr5_s == 0.1) {
      EXPECT_EQ(r.divergence_summary.rfind("Unstable: the law's torque rises with the motor speed faster than the "
                                           "drive damps it (joint ",
                                           0),
                0u)
          << r.divergence_summary;
      // Feedforward + PD's speed feedback damps: at the same inertia no such words.
      s.laws[0].kind = LawKind::feedforward_pd;
      s.laws[0].tr5_s = 0.103;
      const LawResult ff = simulate_law(s, 0);
      print("feedforward + PD tr5 0.103 s, Jm = 1e-3, continuous", ff);
      EXPECT_EQ(ff.divergence_summary.find("motor speeds run away"), std::string::npos) << ff.divergence_summary;
    }
  }
}

TEST(Divergence, TheClassificationAndMetricsDoNotDependOnRecordingTheSeries) {
  // The final sample goes to the series only: the metrics, the kind and
  // the summary are the same with and without it.
  const LawResult with = simulate_law(rigid_at_mbc_gains(), 0, {true, {}});
  const LawResult without = simulate_law(rigid_at_mbc_gains(), 0, {false, {}});
  EXPECT_EQ(with.divergence_kind, without.divergence_kind);
  EXPECT_EQ(with.divergence_summary, without.divergence_summary);
  EXPECT_EQ(with.end_time_s, without.end_time_s);
  EXPECT_EQ(with.metrics.samples, without.metrics.samples);
  EXPECT_EQ(with.metrics.max_abs_ex_m, without.metrics.max_abs_ex_m);
  EXPECT_EQ(with.metrics.final_tip_error_m, without.metrics.final_tip_error_m);
  EXPECT_EQ(with.metrics.peak_deflection_rad, without.metrics.peak_deflection_rad);
  EXPECT_EQ(static_cast<long>(with.series.size()), with.metrics.samples + 1);
}

TEST(Divergence, TipErrorPastTheBoundIsUnstable) {
  // Sampled at 50 Hz, far too slow for feedforward + PD's gains: the tip
  // error grows past divergence_tip_error_m at an output sample.
  Scenario s = feedforward_sampled();
  s.timing.rate_Hz = 50;
  const LawResult r = simulate_law(s, 0);
  print("feedforward + PD, 50 Hz", r);
  ASSERT_EQ(r.status, RunStatus::diverged);
  EXPECT_EQ(r.divergence_kind, DivergenceKind::unstable);
  EXPECT_NE(r.diverged_reason.find("exceeds divergence_tip_error_m"), std::string::npos) << r.diverged_reason;
  EXPECT_EQ(r.divergence_summary.rfind("Unstable: the tip error grew past 0.05 m at ", 0), 0u) << r.divergence_summary;
  // Stopped at an output sample: the series ends there, with no extra sample.
  EXPECT_EQ(static_cast<long>(r.series.size()), r.metrics.samples);
  EXPECT_DOUBLE_EQ(r.series.back().t_s, r.end_time_s);
}

TEST(Divergence, AnIntegratorFailureWithTheMotionInRangeIsASolverFailure) {
  // A stable law (rigid at tr5 = 0.3846 s) with a step cap CVODE cannot
  // meet: at most 1e-7 s per step and 500 steps per call, against 0.1 ms
  // control ticks (1000 steps). The motion is at rest: a numerical failure.
  Scenario s = test::paper_scenario(LawKind::rigid, 0.3846);
  s.integrator.max_step_s = 1e-7;
  s.integrator.max_steps = 500;
  const LawResult r = simulate_law(s, 0);
  print("rigid tr5 0.3846 s, 500 steps of 0.1 us", r);
  ASSERT_EQ(r.status, RunStatus::diverged);
  EXPECT_EQ(r.divergence_kind, DivergenceKind::solver);
  EXPECT_EQ(r.divergence_summary.rfind("Solver failure: ", 0), 0u) << r.divergence_summary;
  EXPECT_NE(r.diverged_reason.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.diverged_reason;

  // Continuous timing: the cap between two samples, counted by the run.
  s.timing.mode = TimingMode::continuous;
  const LawResult c = simulate_law(s, 0);
  print("continuous, the same cap", c);
  ASSERT_EQ(c.status, RunStatus::diverged);
  EXPECT_EQ(c.divergence_kind, DivergenceKind::solver);
}

TEST(Divergence, OverCompensatedDryFrictionWithoutMotorInertiaSaysWhy) {
  // The paper's robot with its Coulomb friction (the default plant), the
  // law's friction model +20 %: with Jm = 0 and continuous timing the net
  // dead zone is negative and a motor at rest could turn either way. The
  // rigid law and MBC stop at t = 0 (as before this diagnosis); the summary
  // names the joint and the remedy. With the model exact, or with sampled
  // timing, no such words.
  for (const LawKind kind : {LawKind::rigid, LawKind::mbc}) {
    Scenario s = test::paper_scenario(kind, 0.05);
    s.timing.mode = TimingMode::continuous;
    s.duration_s = 0.2;
    s.model_error.friction = 20;
    const LawResult r = simulate_law(s, 0);
    print("friction model +20 %, Jm = 0, continuous", r);
    ASSERT_EQ(r.status, RunStatus::diverged);
    EXPECT_EQ(r.divergence_kind, DivergenceKind::solver);
    EXPECT_EQ(r.divergence_summary.rfind("The solver stopped at 0 ms: the law compensates more dry friction than the "
                                         "plant has (joint 1: Fs^ = 3.28 N m against Fs = 2.73 N m)",
                                         0),
              0u)
        << r.divergence_summary;
    // The rigid law's -A^ kd damps the motor: motor inertia is a remedy. MBC's
    // speed feedback outweighs the drive's damping: with motor inertia it runs away.
    if (kind == LawKind::rigid) {
      EXPECT_NE(r.divergence_summary.find("plant.motor_inertia_kg_m2"), std::string::npos) << r.divergence_summary;
    } else {
      EXPECT_NE(r.divergence_summary.find("Sampled timing resolves it; with motor inertia this law's speed feedback "
                                          "is unstable (joint 1: d Gm/d dq = "),
                std::string::npos)
          << r.divergence_summary;
    }

    s.model_error.friction = 0;
    const LawResult exact = simulate_law(s, 0);
    EXPECT_EQ(exact.status, RunStatus::ok) << exact.divergence_summary;
    // Sampled at 10 kHz the torque is held and sign(0) = 0: the run goes on.
    s.model_error.friction = 20;
    s.timing.mode = TimingMode::sampled;
    s.timing.rate_Hz = 10000;
    const LawResult sampled = simulate_law(s, 0);
    EXPECT_EQ(sampled.divergence_summary.find("compensates more dry friction"), std::string::npos)
        << sampled.divergence_summary;
  }
  // A solver failure without over-compensation keeps the plain summary.
  Scenario capped = test::paper_scenario(LawKind::rigid, 0.3846);
  capped.timing.mode = TimingMode::continuous;
  capped.integrator.max_step_s = 1e-7;
  capped.integrator.max_steps = 500;
  const LawResult c = simulate_law(capped, 0);
  ASSERT_EQ(c.divergence_kind, DivergenceKind::solver);
  EXPECT_EQ(c.divergence_summary.find("compensates more dry friction"), std::string::npos) << c.divergence_summary;
}

TEST(Divergence, MbcWithUnderCompensatedDryFrictionWithoutMotorInertiaSaysWhy) {
  // The plant's Coulomb friction above MBC's model (-20 % and -1 %), Jm = 0,
  // continuous: MBC's torque rises with the motor speed faster than xi + Fv
  // (motor_speed_feedback.hpp), so a motor at the edge of sticking has three
  // consistent speeds and the run stops within milliseconds. The summary says
  // so instead of "a numerical failure"; the rigid law runs.
  for (const double error : {-20.0, -1.0}) {
    Scenario s = test::paper_scenario(LawKind::mbc, 0.0143);
    s.timing.mode = TimingMode::continuous;
    s.duration_s = 0.05;
    s.model_error.friction = error;
    const LawResult r = simulate_law(s, 0);
    print("MBC, friction model -20 % / -1 %, Jm = 0, continuous", r);
    ASSERT_EQ(r.status, RunStatus::diverged);
    EXPECT_EQ(r.divergence_kind, DivergenceKind::solver);
    EXPECT_EQ(r.divergence_summary.rfind("The solver stopped at ", 0), 0u) << r.divergence_summary;
    EXPECT_NE(r.divergence_summary.find(": with no motor inertia a motor about to stick has three consistent speeds: "
                                        "the plant has more dry friction than the law compensates (joint 1: Fs = 2.73 "
                                        "against Fs^ = "),
              std::string::npos)
        << r.divergence_summary;
    EXPECT_NE(r.divergence_summary.find("N m), and the law's torque rises with the motor speed faster than the drive "
                                        "damps it (d Gm/d dq = "),
              std::string::npos)
        << r.divergence_summary;
    EXPECT_NE(r.divergence_summary.find(" against xi + Fv = 80.6 N m s/rad). An exact friction model runs."),
              std::string::npos)
        << r.divergence_summary;
    EXPECT_EQ(r.divergence_summary.find("nan"), std::string::npos) << r.divergence_summary;

    s.laws[0].kind = LawKind::rigid;
    s.laws[0].tr5_s = 0.3846;
    const LawResult rigid = simulate_law(s, 0);
    EXPECT_EQ(rigid.status, RunStatus::ok) << rigid.divergence_summary;
  }
}

TEST(Divergence, AStopWithTheStateInRangeButAPoleFarRightIsUnstable) {
  // MBC with a -10 % damping error and no dry friction (presets/
  // composite-damping-error.json's first law): DESIGN.md 6.5's real pole in
  // the right half plane, +1444 1/s by `flextune analyze` at rest at the
  // goal. Over the preset's 2 s CVODE stops at 7.63 ms with every speed
  // still in range (a 0.05 s run is stopped by the creeping check, with
  // runaway evidence); the closed loop linearised there shows the pole.
  Scenario s = test::paper_scenario(LawKind::mbc, 0.0143);
  s.timing.mode = TimingMode::continuous;
  s.plant.dry_friction = false;
  s.model_error.damping = -10;
  const LawResult r = simulate_law(s, 0);
  print("MBC -10 % damping, no dry friction, continuous", r);
  ASSERT_EQ(r.status, RunStatus::diverged);
  EXPECT_EQ(r.divergence_kind, DivergenceKind::unstable);
  const std::string lead = "Unstable: the closed loop linearised at ";
  ASSERT_EQ(r.divergence_summary.rfind(lead, 0), 0u) << r.divergence_summary;
  const auto at = r.divergence_summary.find("a real pole at +");
  ASSERT_NE(at, std::string::npos) << r.divergence_summary;
  const double rate = std::stod(r.divergence_summary.substr(at + 16));
  EXPECT_GT(rate, 1000) << r.divergence_summary;
  EXPECT_LT(rate, 2500) << r.divergence_summary;
  // The same law with its model exact runs: no such pole.
  s.model_error.damping = 0;
  EXPECT_EQ(simulate_law(s, 0).status, RunStatus::ok);
}

TEST(Divergence, TheStepBudgetWithTheMotionInRangeIsABudget) {
  // 2e-5 s steps at most: 5 per tick, 10000 for the 0.2 s run, against 5000.
  Scenario s = test::paper_scenario(LawKind::rigid, 0.3846);
  s.duration_s = 0.2;
  s.integrator.max_step_s = 2e-5;
  s.integrator.max_steps = 5000;
  const LawResult r = simulate_law(s, 0);
  print("rigid tr5 0.3846 s, 5000 steps", r);
  ASSERT_EQ(r.status, RunStatus::diverged);
  EXPECT_EQ(r.divergence_kind, DivergenceKind::budget);
  EXPECT_EQ(r.divergence_summary.rfind("Stopped: the run's step budget of integrator.max_steps = 5000 was spent at ",
                                       0),
            0u)
      << r.divergence_summary;
}

TEST(Divergence, TheWallClockBudgetIsABudget) {
  // 1 ns: spent by the first time the clock is read (64 samples in).
  Scenario s = test::paper_scenario(LawKind::mbc, 0.0143);
  s.timing.mode = TimingMode::continuous;
  s.wall_clock_budget_s = 1e-9;
  const LawResult r = simulate_law(s, 0);
  print("MBC continuous, 1 ns budget", r);
  ASSERT_EQ(r.status, RunStatus::diverged);
  EXPECT_EQ(r.divergence_kind, DivergenceKind::budget);
  EXPECT_EQ(r.divergence_summary.rfind("Stopped: the run's wall-clock budget of 1e-09 s was spent at ", 0), 0u)
      << r.divergence_summary;
  EXPECT_NE(r.diverged_reason.find("wall-clock budget"), std::string::npos);

  // Even a run that is running away: the budget is what stopped it.
  Scenario rigid = rigid_at_mbc_gains();
  rigid.wall_clock_budget_s = 1e-9;
  const LawResult b = simulate_law(rigid, 0);
  print("rigid tr5 0.0143 s, 1 ns budget", b);
  ASSERT_EQ(b.status, RunStatus::diverged);
  EXPECT_EQ(b.divergence_kind, DivergenceKind::budget);
}

TEST(Divergence, TheSeriesEndsAtTheLastStateReached) {
  std::vector<Sample> streamed;
  SimulationOptions options;
  options.on_sample = [&](const Sample& sample) { streamed.push_back(sample); };
  const LawResult r = simulate_law(rigid_at_mbc_gains(), 0, options);
  ASSERT_EQ(r.status, RunStatus::diverged);
  ASSERT_GE(r.series.size(), 2u);
  // One sample more than the metrics: at the divergence time, between two
  // output samples (1 ms apart), and finite.
  EXPECT_EQ(static_cast<long>(r.series.size()), r.metrics.samples + 1);
  const Sample& last = r.series.back();
  const Sample& before = r.series[r.series.size() - 2];
  EXPECT_DOUBLE_EQ(last.t_s, r.end_time_s);
  EXPECT_GT(last.t_s, before.t_s);
  EXPECT_LT(last.t_s, before.t_s + 1e-3);
  EXPECT_TRUE(finite(last));
  EXPECT_TRUE(last.torque.allFinite());
  // The callback gets the same samples, the final one included.
  ASSERT_EQ(streamed.size(), r.series.size());
  EXPECT_DOUBLE_EQ(streamed.back().t_s, last.t_s);
  EXPECT_EQ(streamed.back().qe, last.qe);
}

}  // namespace
}  // namespace flextune
