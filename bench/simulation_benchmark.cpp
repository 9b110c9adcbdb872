// One law on the paper's 2 s scenario (presets/paper-table4.json), with
// continuous-time control, and sampled: at 10 kHz and at 1 kHz with the
// default integrator (the fixed-step RK4, sub-steps from the plant rule:
// 2 and 16 per tick), at 1 kHz with 4 sub-steps, and at 10 kHz with CVODE
// for comparison. The counter
// `realtime_factor` is simulated seconds per CPU second on one core.
// Targets: >= 1000 continuous (issue 2); sampled, >= 100 at 10 kHz and
// >= 1000 at 1 kHz (issue 14). And one law of presets/puma560.json, the
// six-axis arm's 2 s run under gravity (links by KDL), continuous: >= 200
// (issue 17 point 6).
#include <benchmark/benchmark.h>

#include <string>

#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_file.hpp"
#include "flextune/simulation.hpp"

namespace {

using flextune::IntegrationMethod;
using flextune::Scenario;
using flextune::TimingMode;

Scenario preset_scenario(const std::string& name, TimingMode mode, double rate_Hz, IntegrationMethod method,
                         int substeps, size_t law_index) {
  const std::string presets = FLEXTUNE_PRESETS_DIR;
  Scenario s = flextune::api::load_scenario_file(presets + "/" + name + ".json",
                                                 flextune::api::robots_from_directory(presets + "/robots"));
  s.timing.mode = mode;
  s.timing.rate_Hz = rate_Hz;
  s.integrator.method = method;
  s.integrator.substeps_per_tick = substeps;
  s.laws = {s.laws.at(law_index)};
  return s;
}

void run(benchmark::State& state, TimingMode mode, double rate_Hz,
         IntegrationMethod method = IntegrationMethod::automatic, int substeps = 0,
         const std::string& preset = "paper-table4") {
  const Scenario s = preset_scenario(preset, mode, rate_Hz, method, substeps, static_cast<size_t>(state.range(0)));
  flextune::SimulationOptions options;
  options.record_series = false;  // metrics only, as a sweep would run it
  std::string status;
  for (auto _ : state) {
    const flextune::LawResult r = flextune::simulate_law(s, 0, options);
    benchmark::DoNotOptimize(r.metrics.final_tip_error_m);
    status = flextune::run_status_name(r.status);
    state.counters["steps"] = static_cast<double>(r.integrator_stats.steps);
    state.counters["rhs"] = static_cast<double>(r.integrator_stats.rhs_evaluations);
    state.counters["jacobians"] = static_cast<double>(r.integrator_stats.jacobian_evaluations);
    state.counters["substeps"] = r.substeps_per_tick;
    state.counters["error_test_failures"] = static_cast<double>(r.integrator_stats.error_test_failures);
    state.counters["convergence_failures"] = static_cast<double>(r.integrator_stats.nonlinear_convergence_failures);
  }
  state.SetLabel(s.laws[0].label + " " + status);
  state.counters["realtime_factor"] =
      benchmark::Counter(s.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PaperScenarioContinuous(benchmark::State& state) { run(state, TimingMode::continuous, 10000); }
void BM_PaperScenarioSampled10kHz(benchmark::State& state) { run(state, TimingMode::sampled, 10000); }
void BM_PaperScenarioSampled1kHz(benchmark::State& state) { run(state, TimingMode::sampled, 1000); }
// Four sub-steps instead of the rule's 16: what the 1000x target at 1 kHz
// would cost in accuracy (7.2e-8 rad on the rigid law instead of 2.2e-10).
void BM_PaperScenarioSampled1kHzFourSubsteps(benchmark::State& state) {
  run(state, TimingMode::sampled, 1000, IntegrationMethod::fixed_step, 4);
}
void BM_PaperScenarioSampled10kHzCvode(benchmark::State& state) {
  run(state, TimingMode::sampled, 10000, IntegrationMethod::cvode);
}
void BM_SixAxisArmContinuous(benchmark::State& state) {
  run(state, TimingMode::continuous, 10000, IntegrationMethod::automatic, 0, "puma560");
}

// Law index in the preset: 0 MBC, 1 rigid, 2 feedforward + PD.
BENCHMARK(BM_PaperScenarioContinuous)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperScenarioSampled10kHz)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperScenarioSampled1kHz)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperScenarioSampled1kHzFourSubsteps)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperScenarioSampled10kHzCvode)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SixAxisArmContinuous)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
