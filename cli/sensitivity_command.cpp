// flextune sensitivity SCENARIO.json --param NAME --from A --to B --step S [--law NAME] [--csv FILE]
// flextune sensitivity SCENARIO.json --min-stable-tr5 [--law NAME] [--param NAME --from A --to B --step S]
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_file.hpp"
#include "flextune/errors.hpp"
#include "flextune/stability_search.hpp"
#include "flextune/sweep.hpp"
#include "preset_paths.hpp"

namespace flextune::cli {
namespace {

struct SensitivityOptions {
  std::string scenario_path;
  std::string robots_dir;
  std::string parameter;
  std::optional<double> from, to, step;
  std::string law;
  std::string csv_path;
  unsigned threads = 0;
  bool min_stable = false;
  double tr5_min_s = 0.005;
  double tr5_max_s = 1.0;
};

std::string seconds_or_never(const std::optional<double>& t) { return t ? format_number(*t) : "never"; }

std::vector<double> grid(const SensitivityOptions& o) {
  if (o.parameter.empty()) return {};
  IssueCollector issues;
  if (!o.from) issues.add("--from", "(missing)", "is required with --param");
  if (!o.to) issues.add("--to", "(missing)", "is required with --param");
  if (!o.step) issues.add("--step", "(missing)", "is required with --param");
  issues.throw_if_any();
  return sweep_grid(*o.from, *o.to, *o.step);
}

int run_sweep_mode(const Scenario& scenario, const SensitivityOptions& o) {
  if (o.parameter.empty()) throw ValidationError("--param", "(missing)", "is required (or use --min-stable-tr5)");
  const std::vector<double> values = grid(o);
  const std::vector<SweepPoint> points = run_sweep(scenario, o.parameter, values, {o.law, o.threads});
  std::ofstream csv;
  if (!o.csv_path.empty()) {
    csv.open(o.csv_path);
    if (!csv) throw std::runtime_error("cannot open " + o.csv_path + " for writing");
    csv << o.parameter << ",law,status,end_time_s,max_abs_ex_m,max_abs_ey_m,time_to_goal_precision_s,"
        << "time_to_precision_s,final_tip_error_m";
    for (int j = 1; j <= static_cast<int>(scenario.robot.joints.size()); ++j) csv << ",peak_deflection" << j << "_rad";
    csv << '\n';
  }
  std::printf("%14s  %-28s %-10s %12s %12s %16s %14s\n", o.parameter.c_str(), "law", "status", "max|ex| (mm)",
              "max|ey| (mm)", "at goal 1um (s)", "final (m)");
  for (const auto& p : points) {
    for (const auto& law : p.result.laws) {
      const auto& m = law.metrics;
      std::printf("%14s  %-28s %-10s %12.4g %12.4g %16s %14.4g\n", format_number(p.value).c_str(), law.label.c_str(),
                  run_status_name(law.status), m.max_abs_ex_m * 1e3, m.max_abs_ey_m * 1e3,
                  seconds_or_never(m.time_to_goal_precision_s).c_str(), m.final_tip_error_m);
      if (csv.is_open()) {
        csv << format_number(p.value) << ",\"" << law.label << "\"," << run_status_name(law.status) << ','
            << format_number(law.end_time_s) << ',' << format_number(m.max_abs_ex_m) << ','
            << format_number(m.max_abs_ey_m) << ','
            << (m.time_to_goal_precision_s ? format_number(*m.time_to_goal_precision_s) : "") << ','
            << (m.time_to_precision_s ? format_number(*m.time_to_precision_s) : "") << ','
            << format_number(m.final_tip_error_m);
        for (const double d : m.peak_deflection_rad) csv << ',' << format_number(d);
        csv << '\n';
      }
    }
  }
  return 0;
}

int run_min_stable_mode(const Scenario& scenario, const SensitivityOptions& o) {
  const std::vector<double> values = grid(o);
  const bool swept = !values.empty();
  StabilitySearchSettings settings;
  settings.tr5_min_s = o.tr5_min_s;
  settings.tr5_max_s = o.tr5_max_s;
  const std::vector<StabilitySearchResult> results =
      minimum_settling_tr5_sweep(ValidatedScenario(scenario), o.parameter, values, o.law, settings, o.threads);

  std::ofstream csv;
  if (!o.csv_path.empty()) {
    csv.open(o.csv_path);
    if (!csv) throw std::runtime_error("cannot open " + o.csv_path + " for writing");
    csv << "defect,found,tr5_s,kp,kd,time_to_goal_precision_s,largest_unsettled_tr5_s,simulations,non_monotone\n";
  }
  std::printf("%-36s %10s %12s %10s %18s %6s\n", "type of defect", "tr5 (s)", "Kp", "Kd", "time to 1 um (s)",
              "runs");
  for (size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    const std::string defect = swept ? o.parameter + " = " + format_number(values[i]) : "none";
    const std::string tr5 = r.found ? format_number(r.tr5_s) : "> " + format_number(o.tr5_max_s);
    std::printf("%-36s %10s %12.6g %10.6g %18s %6d%s\n", defect.c_str(), tr5.c_str(), r.at_minimum.gains.kp(0),
                r.at_minimum.gains.kd(0), seconds_or_never(r.at_minimum.metrics.time_to_goal_precision_s).c_str(),
                r.simulations, r.non_monotone ? "  (not monotone in tr5)" : "");
    if (csv.is_open()) {
      csv << '"' << defect << "\"," << (r.found ? "true" : "false") << ',' << (r.found ? format_number(r.tr5_s) : "")
          << ',' << format_number(r.at_minimum.gains.kp(0)) << ',' << format_number(r.at_minimum.gains.kd(0)) << ','
          << (r.at_minimum.metrics.time_to_goal_precision_s ? format_number(*r.at_minimum.metrics.time_to_goal_precision_s)
                                                            : "")
          << ',' << format_number(r.largest_unsettled_tr5_s) << ',' << r.simulations << ','
          << (r.non_monotone ? "true" : "false") << '\n';
    }
  }
  return 0;
}

int run(const SensitivityOptions& o) {
  const auto robots = api::robots_from_directory(o.robots_dir.empty() ? robots_directory()
                                                                      : std::filesystem::path(o.robots_dir));
  const Scenario scenario = api::load_scenario_file(o.scenario_path, robots);
  return o.min_stable ? run_min_stable_mode(scenario, o) : run_sweep_mode(scenario, o);
}

}  // namespace

Command add_sensitivity_command(CLI::App& app) {
  auto o = std::make_shared<SensitivityOptions>();
  CLI::App* sub = app.add_subcommand("sensitivity", "Sweep a scenario setting, or search the smallest settling tr5");
  sub->add_option("scenario", o->scenario_path, "Scenario JSON file")->required();
  std::string names;
  for (const auto& n : sweep_parameter_names()) names += (names.empty() ? "" : ", ") + n;
  sub->add_option("--param", o->parameter,
                  "Setting to sweep: " + names + ", or parameters.<name> for a law's own parameter (GET /api/v1/laws, docs/model.md)");
  sub->add_option("--from", o->from, "First value");
  sub->add_option("--to", o->to, "Last value");
  sub->add_option("--step", o->step, "Step");
  sub->add_option("--law", o->law, "Only this law (label or law name)");
  sub->add_option("--csv", o->csv_path, "Also write the rows to this CSV file");
  sub->add_option("--threads", o->threads, "Worker threads (0: one per core)");
  sub->add_flag("--min-stable-tr5", o->min_stable,
                "For each value of --param (or the scenario as is), the smallest tr5 that settles (Table 5)");
  sub->add_option("--tr5-min", o->tr5_min_s, "Lower end of the tr5 bracket (s)");
  sub->add_option("--tr5-max", o->tr5_max_s, "Upper end of the tr5 bracket (s)");
  sub->add_option("--robots", o->robots_dir, "Folder of robot files (default: presets/robots)");
  return [o] { return run(*o); };
}

}  // namespace flextune::cli
