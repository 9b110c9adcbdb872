// flextune reproduce [--out DIR] [--no-plots] [--threads N]
// Runs the reproduction study and writes DIR/reproduction.md (default: docs).
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_file.hpp"
#include "preset_paths.hpp"
#include "reproduction/report.hpp"

namespace flextune::cli {
namespace {

struct ReproduceOptions {
  std::string out_dir = "docs";
  unsigned threads = 0;
  bool no_plots = false;
};

int run(const ReproduceOptions& o) {
  const auto robots = api::robots_from_directory(robots_directory());
  const Scenario paper = api::load_scenario_file(presets_directory() / "paper-table4.json", robots);
  const Scenario paper_table5 = api::load_scenario_file(presets_directory() / "paper-table5.json", robots);
  reproduction::ReportOptions options;
  options.out_dir = o.out_dir;
  options.threads = o.threads;
  options.plots = !o.no_plots;
  reproduction::write_report(paper, paper_table5, options);
  std::cout << "wrote " << (options.out_dir / "reproduction.md").string()
            << (options.plots ? " and its plots in " + (options.out_dir / "img").string() : std::string()) << '\n';
  return 0;
}

}  // namespace

Command add_reproduce_command(CLI::App& app) {
  auto o = std::make_shared<ReproduceOptions>();
  CLI::App* sub = app.add_subcommand("reproduce", "Reproduce the paper's Tables 1, 4 and 5 and write the report");
  sub->add_option("--out", o->out_dir, "Folder for reproduction.md and img/ (default: docs)");
  sub->add_option("--threads", o->threads, "Worker threads (0: one per core)");
  sub->add_flag("--no-plots", o->no_plots, "Do not run gnuplot (the markdown is the same)");
  return [o] { return run(*o); };
}

}  // namespace flextune::cli
