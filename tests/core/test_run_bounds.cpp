// What bounds a run from outside: the series thinned while it records
// (memory follows the points asked for), the request's deadline and cancel
// flag (RunControl), and parallel_for on a pool that outlives it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>

#include "flextune/run_control.hpp"
#include "flextune/series_decimation.hpp"
#include "flextune/simulation.hpp"
#include "flextune/stability_search.hpp"
#include "flextune/sweep.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

std::vector<Sample> numbered(std::size_t n) {
  std::vector<Sample> samples(n, Sample(kJoints));
  for (std::size_t i = 0; i < n; ++i) samples[i].t_s = static_cast<double>(i);
  return samples;
}

std::vector<double> times(const std::vector<Sample>& samples) {
  std::vector<double> t;
  for (const auto& s : samples) t.push_back(s.t_s);
  return t;
}

TEST(SeriesDecimator, KeepsWhatDecimatingTheWholeSeriesWouldKeep) {
  // Every length around the expected one, for points below, at and above it:
  // a run that hands what it was expected to, fewer (diverged early, within
  // 2 N) or one more (its final state) gets exactly decimate_series' answer.
  for (const std::size_t expected : {1u, 2u, 7u, 100u, 1001u}) {
    for (const std::size_t points : {1u, 2u, 3u, 10u, 100u, 2000u}) {
      for (const std::size_t handed : {expected, expected + 1, expected / 2, std::min<std::size_t>(expected, 2 * points)}) {
        if (handed == 0) continue;
        SeriesDecimator decimator(expected, points);
        const std::vector<Sample> all = numbered(handed);
        std::size_t most_held = 0;
        for (const auto& s : all) {
          decimator.add(s);
          most_held = std::max(most_held, decimator.held());
        }
        const bool exact = handed == expected || handed <= 2 * points;
        if (exact) {
          EXPECT_EQ(times(decimator.finish()), times(decimate_series(all, points)))
              << "expected " << expected << ", handed " << handed << ", points " << points;
        }
        EXPECT_LE(most_held, 3 * points + 1) << expected << " " << handed << " " << points;
      }
    }
  }
}

TEST(SeriesDecimator, AnEarlyEndOfALongRunKeepsAnEvenSpreadWithItsLastSample) {
  // 1 million expected, 300001 handed (diverged), 500 points.
  SeriesDecimator decimator(1'000'000, 500);
  std::size_t most_held = 0;
  for (std::size_t i = 0; i <= 300'000; ++i) {
    Sample s(kJoints);
    s.t_s = static_cast<double>(i);
    decimator.add(s);
    most_held = std::max(most_held, decimator.held());
  }
  const std::vector<Sample> kept = decimator.finish();
  EXPECT_LE(most_held, 1501u);
  ASSERT_EQ(kept.size(), 500u);
  EXPECT_EQ(kept.front().t_s, 0.0);
  EXPECT_EQ(kept.back().t_s, 300'000.0);
  // Evenly spread: no gap more than twice the mean.
  for (std::size_t i = 1; i < kept.size(); ++i) EXPECT_LE(kept[i].t_s - kept[i - 1].t_s, 2.0 * 300'000 / 499);
}

TEST(SeriesDecimator, ASimulationThinnedWhileItRunsEqualsOneThinnedAfter) {
  for (const bool sampled : {false, true}) {
    Scenario s = test::paper_scenario(LawKind::mbc, 0.0143);
    s.duration_s = 0.3;
    s.output_period_s = 1e-4;
    if (sampled) {
      s.timing.mode = TimingMode::sampled;
      s.timing.rate_Hz = 10000;
    }
    SimulationOptions every;
    SimulationOptions thinned;
    thinned.max_series_points = 333;
    const LawResult all = simulate_law(s, 0, every);
    const LawResult kept = simulate_law(s, 0, thinned);
    ASSERT_EQ(all.series.size(), 3001u);
    const std::vector<Sample> after = decimate_series(all.series, 333);
    ASSERT_EQ(kept.series.size(), after.size());
    for (std::size_t i = 0; i < after.size(); ++i) {
      EXPECT_EQ(kept.series[i].t_s, after[i].t_s);
      EXPECT_EQ(kept.series[i].qe, after[i].qe);
    }
    EXPECT_EQ(kept.metrics.max_abs_ex_m, all.metrics.max_abs_ex_m);  // the metrics still see every sample
  }
}

/// A run that would take far longer than the test: 19 s of simulated time at
/// output_period_s 1e-5 (1.9 million samples), its own budget an hour.
Scenario endless_scenario() {
  Scenario s = test::paper_scenario(LawKind::mbc, 0.0143);
  s.duration_s = 19;
  s.output_period_s = 1e-5;
  s.wall_clock_budget_s = 3600;
  return s;
}

TEST(RunControl, ACancelEndsARunInProgressWithinMilliseconds) {
  RunControl control;
  SimulationOptions options;
  options.record_series = false;
  options.control = &control;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    control.cancel();
  });
  const auto started = std::chrono::steady_clock::now();
  const LawResult r = simulate_law(endless_scenario(), 0, options);
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  canceller.join();
  EXPECT_EQ(r.status, RunStatus::diverged);
  EXPECT_EQ(r.divergence_kind, DivergenceKind::budget);
  EXPECT_NE(r.divergence_summary.find("cancelled"), std::string::npos) << r.divergence_summary;
  EXPECT_LT(took_s, 0.5);
}

TEST(RunControl, TheRequestsDeadlineIsSharedByEveryLaw) {
  Scenario s = endless_scenario();
  s.laws.push_back(s.laws[0]);
  s.laws.push_back(s.laws[0]);
  const RunControl control(0.3);
  SimulationOptions options;
  options.record_series = false;
  options.control = &control;
  const auto started = std::chrono::steady_clock::now();
  const SimulationResult r = simulate(s, options);
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_LT(took_s, 0.8);  // not 3 x 0.3 s
  for (const auto& law : r.laws) {
    EXPECT_EQ(law.divergence_kind, DivergenceKind::budget);
    EXPECT_NE(law.divergence_summary.find("request's wall-clock budget of 0.3 s"), std::string::npos)
        << law.divergence_summary;
  }
}

TEST(RunControl, AStoppedSweepThrowsInsteadOfAnsweringInPart) {
  Scenario s = test::paper_scenario(LawKind::mbc, 0.0143);
  s.duration_s = 2;
  // CVODE: its runs take about 0.1 s each, so the 20 outlast the deadline
  // (the fixed step's take about a tenth of that and could all finish).
  s.integrator.method = IntegrationMethod::cvode;
  const RunControl control(0.2);
  SweepOptions options;
  options.control = &control;
  options.threads = 2;
  const std::vector<double> values = sweep_grid(0.02, 0.4, 0.02);  // 20 runs of about 0.1 s each
  try {
    run_sweep(s, "tr5_s", values, options);
    FAIL() << "the sweep answered past its deadline";
  } catch (const RunsStopped& e) {
    EXPECT_FALSE(e.cancelled());
    EXPECT_NE(std::string(e.what()).find("the sweep stopped after"), std::string::npos) << e.what();
  }
  StabilitySearchSettings search;
  search.control = &control;
  EXPECT_THROW(find_minimum_settling_tr5(s, 0, search), RunsStopped);
}

TEST(ParallelFor, OnAPoolWhoseEveryThreadIsACallerItStillFinishes) {
  // Two threads, each running a parallel_for that hands its extra jobs to the
  // same two threads: waiting for a helper that cannot start would deadlock.
  boost::asio::thread_pool pool(2);
  const TaskPoster post = [&pool](std::function<void()> task) { boost::asio::post(pool, std::move(task)); };
  std::atomic<int> done{0};
  std::atomic<int> callers_finished{0};
  for (int caller = 0; caller < 2; ++caller) {
    boost::asio::post(pool, [&] {
      parallel_for(
          50, 4,
          [&](size_t) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            ++done;
          },
          post);
      ++callers_finished;
    });
  }
  pool.join();
  EXPECT_EQ(done.load(), 100);
  EXPECT_EQ(callers_finished.load(), 2);
}

TEST(ParallelFor, OnAPoolRethrowsTheFirstErrorAfterEveryJobEnded) {
  boost::asio::thread_pool pool(2);
  const TaskPoster post = [&pool](std::function<void()> task) { boost::asio::post(pool, std::move(task)); };
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel_for(
                   20, 3,
                   [&](size_t i) {
                     ++ran;
                     if (i == 5) throw std::runtime_error("job 5");
                   },
                   post),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 20);
  pool.join();
}

}  // namespace
}  // namespace flextune
