// Writes the reproduction report (docs/reproduction.md and its plots).
#pragma once

#include <filesystem>
#include <string>

#include "flextune/scenario.hpp"

namespace flextune::reproduction {

struct ReportOptions {
  std::filesystem::path out_dir;    ///< reproduction.md goes here, plots in out_dir/img
  unsigned threads = 0;             ///< 0: one per core
  bool plots = true;                ///< false: skip gnuplot (the markdown is unchanged)
};

/// Runs the whole study on `paper` (presets/paper-table4.json with the
/// identified robot) and writes the report. Returns the markdown text.
std::string write_report(const Scenario& paper, const Scenario& paper_table5, const ReportOptions& options);

}  // namespace flextune::reproduction
