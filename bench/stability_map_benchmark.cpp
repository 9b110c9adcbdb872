// A 100 x 100 stability map (issue 15 point 3): MBC of presets/paper-claim.json
// over tr5 (log, 0.005 to 0.2 s) and the damping error (-20 to +20 %), one
// linearisation per cell on every core; and one linearisation alone, both
// timings. Target: the map in at most 200 ms on this machine's two cores.
#include <benchmark/benchmark.h>

#include <string>

#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_file.hpp"
#include "flextune/stability_map.hpp"

namespace {

flextune::Scenario paper_claim(flextune::TimingMode mode) {
  const std::string presets = FLEXTUNE_PRESETS_DIR;
  flextune::Scenario s = flextune::api::load_scenario_file(
      presets + "/paper-claim.json", flextune::api::robots_from_directory(presets + "/robots"));
  s.timing.mode = mode;
  return s;
}

void BM_StabilityMap100x100(benchmark::State& state) {
  const auto mode = state.range(0) == 0 ? flextune::TimingMode::continuous : flextune::TimingMode::sampled;
  const flextune::Scenario s = paper_claim(mode);
  const flextune::MapAxis tr5{"tr5_s", 0.005, 0.2, 100, true};
  const flextune::MapAxis damping{"model_error_percent.damping", -20, 20, 100, false};
  flextune::MapOptions options;
  options.threads = 2;
  int stable = 0;
  for (auto _ : state) {
    const flextune::StabilityMap map = flextune::stability_map(s, "MBC", tr5, damping, {}, options);
    stable = 0;
    for (const auto& m : map.measure) stable += m && *m < map.boundary;
  }
  state.counters["stable_cells"] = stable;
  state.SetLabel(mode == flextune::TimingMode::continuous ? "continuous" : "sampled 10 kHz");
}
BENCHMARK(BM_StabilityMap100x100)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OneLinearisation(benchmark::State& state) {
  const auto mode = state.range(0) == 0 ? flextune::TimingMode::continuous : flextune::TimingMode::sampled;
  const flextune::Scenario s = paper_claim(mode);
  for (auto _ : state) benchmark::DoNotOptimize(flextune::linear_stability_measure(s, 0));
  state.SetLabel(mode == flextune::TimingMode::continuous ? "continuous" : "sampled 10 kHz");
}
BENCHMARK(BM_OneLinearisation)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
