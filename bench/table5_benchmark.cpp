// The whole Table 5 reproduction (seven smallest-settling-tr5 searches on
// presets/paper-table5.json, rows in parallel on every core), as
// `flextune reproduce` runs it. Target (issue 3): at most 2 s wall time.
#include <benchmark/benchmark.h>

#include <string>

#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_file.hpp"
#include "reproduction/reproduction.hpp"

namespace {

void BM_Table5Reproduction(benchmark::State& state) {
  const std::string presets = FLEXTUNE_PRESETS_DIR;
  const flextune::Scenario s = flextune::api::load_scenario_file(
      presets + "/paper-table5.json", flextune::api::robots_from_directory(presets + "/robots"));
  flextune::StabilitySearchSettings settings;  // the report's: [0.005, 1] s, 12 scan points, 0.1 %
  settings.tr5_min_s = 0.005;
  settings.tr5_max_s = 1.0;
  settings.scan_points = 12;
  settings.relative_tolerance = 1e-3;
  int simulations = 0;
  for (auto _ : state) {
    auto rows = flextune::reproduction::table5_defects();
    flextune::reproduction::run_table5(s, rows, settings, 0);
    simulations = 0;
    for (const auto& r : rows) simulations += r.search.simulations;
  }
  state.counters["simulations"] = simulations;
}
BENCHMARK(BM_Table5Reproduction)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
