// One law on the paper's 2 s scenario (presets/paper-table4.json), with
// continuous-time control and sampled at 10 kHz. The counter
// `realtime_factor` is simulated seconds per wall-clock second on one core.
// Targets (issue 2): >= 1000 continuous, >= 100 sampled at 10 kHz.
#include <benchmark/benchmark.h>

#include <string>

#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_file.hpp"
#include "flextune/simulation.hpp"

namespace {

using flextune::Scenario;

Scenario paper_scenario(flextune::TimingMode mode, size_t law_index) {
  const std::string presets = FLEXTUNE_PRESETS_DIR;
  Scenario s = flextune::api::load_scenario_file(presets + "/paper-table4.json",
                                                 flextune::api::robots_from_directory(presets + "/robots"));
  s.timing.mode = mode;
  s.timing.rate_Hz = 10000;
  s.laws = {s.laws.at(law_index)};
  return s;
}

void run(benchmark::State& state, flextune::TimingMode mode) {
  const Scenario s = paper_scenario(mode, static_cast<size_t>(state.range(0)));
  flextune::SimulationOptions options;
  options.record_series = false;  // metrics only, as a sweep would run it
  std::string status;
  for (auto _ : state) {
    const flextune::LawResult r = flextune::simulate_law(s, 0, options);
    benchmark::DoNotOptimize(r.metrics.final_tip_error_m);
    status = flextune::run_status_name(r.status);
    state.counters["steps"] = static_cast<double>(r.integrator_stats.steps);
  }
  state.SetLabel(s.laws[0].label + " " + status);
  state.counters["realtime_factor"] =
      benchmark::Counter(s.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PaperScenarioContinuous(benchmark::State& state) { run(state, flextune::TimingMode::continuous); }
void BM_PaperScenarioSampled10kHz(benchmark::State& state) { run(state, flextune::TimingMode::sampled); }

// Law index in the preset: 0 MBC, 1 rigid, 2 feedforward + PD.
BENCHMARK(BM_PaperScenarioContinuous)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperScenarioSampled10kHz)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
