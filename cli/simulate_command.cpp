// flextune simulate SCENARIO.json [--law NAME] [--csv FILE] [--json]
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "flextune/api/comparison_table.hpp"
#include "flextune/api/result_csv.hpp"
#include "flextune/api/result_json.hpp"
#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_file.hpp"
#include "flextune/errors.hpp"
#include "flextune/law_registry.hpp"
#include "flextune/simulation.hpp"
#include "law_selection.hpp"
#include "preset_paths.hpp"

namespace flextune::cli {
namespace {

struct SimulateOptions {
  std::string scenario_path;
  std::string law;
  std::string csv_path;
  std::string robots_dir;
  bool json = false;
  bool skip_convergence_check = false;
};

const char* timing_text(const Scenario& s) {
  return s.timing.mode == TimingMode::continuous ? "continuous" : "sampled";
}

int run(const SimulateOptions& o) {
  const auto robots = api::robots_from_directory(o.robots_dir.empty() ? robots_directory() : std::filesystem::path(o.robots_dir));
  Scenario scenario = api::load_scenario_file(o.scenario_path, robots);
  if (!o.law.empty()) select_law(scenario, o.law);

  SimulationOptions options;
  options.record_series = !o.csv_path.empty();
  // Converged numbers only (docs/model.md, "Converged numbers"): every law runs
  // a second time at ten times tighter integration, and the table marks what moved.
  options.check_convergence = !o.skip_convergence_check;
  const SimulationResult result = simulate(scenario, options);

  if (!o.csv_path.empty()) {
    std::ofstream csv(o.csv_path);
    if (!csv) throw std::runtime_error("cannot open " + o.csv_path + " for writing");
    api::write_series_csv(csv, result);
    if (!csv.flush()) throw std::runtime_error("cannot write " + o.csv_path);
  }
  if (o.json) {
    std::cout << api::simulation_result_to_json(result, false).dump(2) << '\n';
    return 0;
  }
  std::cout << "Scenario " << scenario.name << ": " << scenario.robot.name << ", move of "
            << format_number(result.move_duration_s) << " s, " << format_number(scenario.duration_s)
            << " s simulated, " << timing_text(scenario) << " control";
  if (scenario.timing.mode == TimingMode::sampled) {
    std::cout << " at " << format_number(scenario.timing.rate_Hz) << " Hz, delay " << scenario.timing.delay_samples
              << " samples";
  }
  std::cout << ", motor inertia ";
  for (Eigen::Index j = 0; j < scenario.plant.motor_inertia_kg_m2.size(); ++j) {
    std::cout << (j == 0 ? "" : " / ") << format_number(scenario.plant.motor_inertia_kg_m2(j));
  }
  std::cout << " kg m^2\n\n";
  std::cout << api::comparison_table_text(result, scenario.precision_band_m);
  for (const auto& law : result.laws) {
    if (law.status == RunStatus::diverged) {
      std::cout << law.label << ": diverged at t = " << format_number(law.end_time_s) << " s: " << law.diverged_reason
                << '\n';
    }
  }
  if (!o.csv_path.empty()) std::cout << "time series written to " << o.csv_path << '\n';
  return 0;
}

}  // namespace

Command add_simulate_command(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand("simulate", "Run the laws of a scenario and print the Table 4 columns");
  sub->add_option("scenario", options->scenario_path, "Scenario JSON file (see docs/scenario-format.md)")
      ->required();
  sub->add_option("--law", options->law, "Run only the law with this label or law name (" + law_name_list() + ")");
  sub->add_option("--csv", options->csv_path, "Write the time series of every law to this CSV file");
  sub->add_flag("--json", options->json, "Print the metrics as JSON instead of a table");
  sub->add_flag("--no-convergence-check", options->skip_convergence_check,
                "Skip the second run at ten times tighter integration that checks every printed number");
  sub->add_option("--robots", options->robots_dir, "Folder of robot files <id>.json (default: presets/robots)");
  return [options] { return run(*options); };
}

}  // namespace flextune::cli
