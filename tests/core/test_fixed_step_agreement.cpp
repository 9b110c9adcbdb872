// The fixed-step RK4 integrator against CVODE at the tightest tolerances the
// scenario allows, on every law of every shipped preset with sampled timing
// (the default timing is sampled: every file is read and its parsed timing
// checked), each preset as its own test.
//
// The rule: where the CVODE run stays stable, the preset's own (default)
// run must agree with it to kAgreement_rad on the link and the motor angles
// at every output sample; where CVODE diverges, the default run must diverge
// too, of the same kind, within kDivergenceWindowTicks control ticks.
//
// Ill-conditioned runs: a law with a discontinuity in it (the dry-friction
// compensation Fs sign(dq) of MBC) turns a difference of 1e-13 rad into a
// different torque at a tick where dq sits near 0, and from there the runs
// part: such a run has no answer to 1e-9 rad. CVODE at rtol 1e-13 and at
// 1e-14 part by 1.7e-3 rad on the sampled MBC with dry friction, their
// difference growing about 200 times per millisecond from the start. When
// the default run misses the bound, the test runs CVODE at rtol 1e-13 too.
// If the two CVODE runs part by more than kIllConditioned_rad the run is
// ill-conditioned, its *horizon* is the first output sample where they
// differ by more than kConditioning_rad (before it, errors of 1e-10 rad have
// not yet been amplified past the bound), and the bound must hold before the
// horizon. A run whose CVODE runs agree better than kIllConditioned_rad gets
// no excuse: the bound holds over the whole run.
//
// The printed rows are the table of docs/benchmarks.md ("Fixed step against
// CVODE").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_file.hpp"
#include "flextune/simulation.hpp"

namespace flextune {
namespace {

/// The reference: CVODE at the validation's tightest relative tolerance.
/// At rtol 1e-12 CVODE itself is off by 8e-9 rad on the paper's rigid law
/// (against 1e-14), so it could not show 1e-9 rad.
constexpr double kReferenceRelativeTolerance = 1e-14;
constexpr double kReferenceAbsoluteTolerance = 1e-15;  ///< rad, rad/s
/// The second CVODE run that finds an ill-conditioned run's horizon.
constexpr double kHorizonRelativeTolerance = 1e-13;
constexpr double kHorizonAbsoluteTolerance = 1e-14;  ///< rad, rad/s
/// Largest |difference| of qe and of q allowed at an output sample (rad).
constexpr double kAgreement_rad = 1e-9;
/// Where the speed target needs it (1 kHz, issue 14 point 2).
constexpr double kFastAgreement_rad = 1e-8;
/// The two CVODE runs parting by more than this over the run: ill-conditioned (rad).
constexpr double kIllConditioned_rad = 1e-6;
/// ... and past this at a sample: the horizon (rad).
constexpr double kConditioning_rad = 1e-11;
/// Control ticks by which the two divergence times may differ.
constexpr double kDivergenceWindowTicks = 3;

/// Per output sample that both runs recorded at the same instant, the larger
/// of max |qe_a - qe_b| and max |q_a - q_b| (rad). A diverged run's series
/// ends with an extra sample at its divergence time, which is left out.
std::vector<double> sample_differences(const LawResult& a, const LawResult& b) {
  std::vector<double> d;
  const size_t n = std::min(a.series.size(), b.series.size());
  for (size_t i = 0; i < n && std::abs(a.series[i].t_s - b.series[i].t_s) < 1e-12; ++i) {
    d.push_back(std::max((a.series[i].qe - b.series[i].qe).cwiseAbs().maxCoeff(),
                         (a.series[i].q - b.series[i].q).cwiseAbs().maxCoeff()));
  }
  return d;
}

double largest(const std::vector<double>& v, size_t end = std::numeric_limits<size_t>::max()) {
  double m = 0;
  for (size_t i = 0; i < std::min(end, v.size()); ++i) m = std::max(m, v[i]);
  return m;
}

std::string outcome(const LawResult& r) {
  char buffer[64];
  if (r.status == RunStatus::ok) return "ok";
  std::snprintf(buffer, sizeof buffer, "diverged at %.4g ms (%s)", r.end_time_s * 1e3,
                divergence_kind_name(r.divergence_kind));
  return buffer;
}

Scenario with_cvode(Scenario s, double rtol, double atol) {
  s.integrator.method = IntegrationMethod::cvode;
  s.integrator.relative_tolerance = rtol;
  s.integrator.absolute_tolerance = atol;
  return s;
}

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(FLEXTUNE_PRESET_DIR)) {
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class FixedStepAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(FixedStepAgreement, EveryLawAgreesWithCvode) {
  const auto robots = api::robots_from_directory(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "robots");
  const std::string name = GetParam();
  const Scenario preset =
      api::load_scenario_file(std::filesystem::path(FLEXTUNE_PRESET_DIR) / (name + ".json"), robots);
  if (preset.timing.mode != TimingMode::sampled) GTEST_SKIP() << name << " has continuous timing";
  const double tick_s = 1.0 / preset.timing.rate_Hz;
  for (size_t law = 0; law < preset.laws.size(); ++law) {
    const LawResult fixed = simulate_law(preset, law);  // the preset's own (default) integrator
    const std::string label = name + " / " + fixed.label;
    if (fixed.integrator_method != IntegrationMethod::fixed_step) {
      // Only a stiff plant may stay on CVODE (Jm > 0 with tanh friction:
      // sampled_integration.hpp).
      EXPECT_GT(preset.plant.motor_inertia_kg_m2.minCoeff(), 0) << label << " did not get the fixed step";
      std::printf("| %s | %s | automatic chose CVODE (Jm > 0): not compared | | | |\n", name.c_str(),
                  fixed.label.c_str());
      continue;
    }
    const LawResult exact =
        simulate_law(with_cvode(preset, kReferenceRelativeTolerance, kReferenceAbsoluteTolerance), law);
    const std::vector<double> d = sample_differences(exact, fixed);
    const std::string fixed_text = outcome(fixed) + ", " + std::to_string(fixed.substeps_per_tick) + " sub-steps, " +
                                   std::to_string(fixed.integrator_stats.kinks) + " kinks";
    std::string horizon_text = "whole run";
    if (exact.status == RunStatus::ok) {
      ASSERT_EQ(fixed.status, RunStatus::ok) << label << ": " << fixed.diverged_reason;
      if (largest(d) > kAgreement_rad) {
        const LawResult looser =
            simulate_law(with_cvode(preset, kHorizonRelativeTolerance, kHorizonAbsoluteTolerance), law);
        const std::vector<double> spread = sample_differences(exact, looser);
        ASSERT_GT(largest(spread), kIllConditioned_rad)
            << label << ": well-conditioned (CVODE at rtol 1e-13 and 1e-14 part by " << largest(spread)
            << " rad only) and yet the default run is " << largest(d) << " rad from CVODE";
        const auto past = std::find_if(spread.begin(), spread.end(), [](double v) { return v > kConditioning_rad; });
        const auto horizon = static_cast<size_t>(past - spread.begin());
        char buffer[96];
        std::snprintf(buffer, sizeof buffer, "to %.4g s (CVODE 1e-13 vs 1e-14: %.2g rad over the run)",
                      exact.series[horizon].t_s, largest(spread));
        horizon_text = buffer;
        EXPECT_LE(largest(d, horizon), kAgreement_rad) << label << " before its horizon";
        std::printf("| %s | %s | %s | %s | %.2g before the horizon, %.2g over the run | %s |\n", name.c_str(),
                    fixed.label.c_str(), outcome(exact).c_str(), fixed_text.c_str(), largest(d, horizon),
                    largest(d), horizon_text.c_str());
        continue;
      }
    } else {
      ASSERT_EQ(fixed.status, RunStatus::diverged) << label;
      EXPECT_NEAR(fixed.end_time_s, exact.end_time_s, kDivergenceWindowTicks * tick_s)
          << label << ": CVODE " << exact.diverged_reason << "; fixed step " << fixed.diverged_reason;
      EXPECT_EQ(fixed.divergence_kind, exact.divergence_kind) << label;
      horizon_text = "until the divergence";
    }
    std::printf("| %s | %s | %s | %s | %.2g | %s |\n", name.c_str(), fixed.label.c_str(), outcome(exact).c_str(),
                fixed_text.c_str(), largest(d), horizon_text.c_str());
  }
}

Scenario preset_scenario(const std::string& name) {
  const auto robots = api::robots_from_directory(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "robots");
  return api::load_scenario_file(std::filesystem::path(FLEXTUNE_PRESET_DIR) / (name + ".json"), robots);
}

/// The default run with `substeps` sub-steps per tick against the reference (rad).
double error_with_substeps(const Scenario& s, const LawResult& reference, int substeps) {
  Scenario fixed = s;
  fixed.integrator.method = IntegrationMethod::fixed_step;
  fixed.integrator.substeps_per_tick = substeps;
  const LawResult r = simulate_law(fixed, 0);
  EXPECT_EQ(r.status, RunStatus::ok) << r.diverged_reason;
  return largest(sample_differences(reference, r));
}

TEST(FixedStepSubSteps, TheRulesCountIsTheFewestThatMeetTheBound) {
  // The paper's rigid law (tr5 = 0.3846 s), Jm = 0, no dry friction, 2 s
  // (presets/paper-table4.json sampled): the numbers behind kExponentialStepRadius.
  Scenario s = preset_scenario("paper-table4");
  s.laws = {s.laws.at(1)};
  s.timing.mode = TimingMode::sampled;
  for (const double rate_Hz : {10000.0, 1000.0}) {
    s.timing.rate_Hz = rate_Hz;
    const LawResult reference =
        simulate_law(with_cvode(s, kReferenceRelativeTolerance, kReferenceAbsoluteTolerance), 0);
    ASSERT_EQ(reference.status, RunStatus::ok);
    if (rate_Hz == 10000.0) {
      // Why the reference is not at rtol 1e-12: CVODE there is this far off.
      const LawResult at_1e12 = simulate_law(with_cvode(s, 1e-12, 1e-13), 0);
      std::printf("rigid law at %g Hz, CVODE rtol 1e-12: %.2g rad\n", rate_Hz,
                  largest(sample_differences(reference, at_1e12)));
    }
    // The rule aims at 1e-9 rad where one sub-step per tick meets it, and at
    // 1e-8 rad at 1 kHz, where 1e-9 would halve the speed (issue 14 point 2).
    const double bound_rad = rate_Hz == 1000.0 ? kFastAgreement_rad : kAgreement_rad;
    const int rule = simulate_law(s, 0).substeps_per_tick;
    EXPECT_EQ(rule, rate_Hz == 1000.0 ? 4 : 1);
    for (int n = 1; n <= 2 * rule; n += (n < 4 ? 1 : n)) {
      std::printf("rigid law at %g Hz, %d sub-steps: %.2g rad\n", rate_Hz, n, error_with_substeps(s, reference, n));
    }
    EXPECT_LE(error_with_substeps(s, reference, rule), bound_rad) << rate_Hz << " Hz";
    if (rule > 1) {
      EXPECT_GT(error_with_substeps(s, reference, rule - 1), bound_rad) << rate_Hz << " Hz";
    }
  }
}

TEST(FixedStepSubSteps, TheIllConditionedRunMatchesCvodeToItsOwnSpreadBeforeItsHorizon) {
  // presets/paper-table4-sampled.json's MBC (dry friction compensated with
  // Fs sign(dq)) at 1 ms, before its ill-conditioning has amplified much.
  // With RK4 alone halving the sub-step divided the error here by about 16;
  // with the exponential stages 2 to 8 sub-steps are already within the
  // spread of CVODE itself between rtol 1e-13 and 1e-14 (4.5e-13 rad), and
  // the rule's one sub-step (3.1e-12 rad) within kConditioning_rad, the
  // level the horizon is drawn at.
  // (The order is test_fixed_step.cpp's, on known answers, across a kink too.)
  Scenario s = preset_scenario("paper-table4-sampled");
  s.laws = {s.laws.at(0)};
  s.duration_s = 0.002;
  const LawResult reference =
      simulate_law(with_cvode(s, kReferenceRelativeTolerance, kReferenceAbsoluteTolerance), 0);
  const LawResult looser = simulate_law(with_cvode(s, kHorizonRelativeTolerance, kHorizonAbsoluteTolerance), 0);
  const auto at_1ms = [&](const LawResult& r) { return sample_differences(reference, r).at(1); };
  const double spread = at_1ms(looser);
  std::printf("MBC with dry friction at 1 ms: CVODE rtol 1e-13 vs 1e-14 %.2g rad", spread);
  EXPECT_GT(spread, 0.0);
  for (int n : {1, 2, 4, 8}) {
    Scenario fixed = s;
    fixed.integrator.method = IntegrationMethod::fixed_step;
    fixed.integrator.substeps_per_tick = n;
    const double error = at_1ms(simulate_law(fixed, 0));
    std::printf("; %d sub-steps %.2g rad", n, error);
    EXPECT_LE(error, n == 1 ? kConditioning_rad : spread) << n << " sub-steps";
  }
  std::printf("\n");
}

INSTANTIATE_TEST_SUITE_P(Presets, FixedStepAgreement, ::testing::ValuesIn(preset_names()),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace flextune
