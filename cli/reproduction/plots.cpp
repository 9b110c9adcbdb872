#include "plots.hpp"

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include "flextune/errors.hpp"

namespace flextune::reproduction {
namespace {

namespace fs = std::filesystem;

/// Runs gnuplot on `script` (written next to the data in `work`).
void run_gnuplot(const fs::path& work, const std::string& script) {
  const fs::path file = work / "plot.gp";
  std::ofstream(file) << script;
  const std::string command = "gnuplot " + file.string() + " 2>&1";
  if (std::system(command.c_str()) != 0) {
    throw std::runtime_error("gnuplot failed on " + file.string() + " (is gnuplot-nox installed? scripts/setup)");
  }
}

fs::path work_dir(const fs::path& png) {
  fs::create_directories(png.parent_path());
  const fs::path work = fs::temp_directory_path() / ("flextune-plot-" + png.stem().string());
  fs::create_directories(work);
  return work;
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

}  // namespace

void plot_tip_errors(const Findings& runs, const fs::path& png) {
  const fs::path work = work_dir(png);
  const LawResult* laws[] = {&runs.mbc, &runs.rigid, &runs.feedforward};
  const char* names[] = {"mbc", "rigid", "feedforward"};
  std::string plots;
  for (int i = 0; i < 3; ++i) {
    const fs::path data = work / (std::string(names[i]) + ".dat");
    std::ofstream out(data);
    for (const auto& s : laws[i]->series) {
      // A log axis cannot show zero: errors below 1e-12 m are drawn at 1e-12 m.
      out << s.t_s << ' ' << std::max(s.tip_error().norm(), 1e-12) << '\n';
    }
    plots += (plots.empty() ? "" : ", ") + quoted(data) + " using 1:2 with lines lw 2 title '" + laws[i]->label + "'";
  }
  run_gnuplot(work, "set terminal png size 960,540\nset output " + quoted(png) +
                        "\nset logscale y\nset format y '10^{%L}'\nset yrange [1e-12:1e-2]\n"
                        "set xlabel 'time (s)'\nset ylabel 'tip error |p - p_d| (m)'\nset grid\n"
                        "set key top right\nplot " + plots + ", 1e-6 with lines dt 2 lc rgb 'black' title '1 um band'\n");
}

void plot_min_tr5(const std::vector<SensitivityCurve>& curves, const fs::path& png) {
  const fs::path work = work_dir(png);
  std::string plots;
  for (const auto& c : curves) {
    const std::string name = c.parameter.substr(c.parameter.find('.') + 1);
    const fs::path data = work / (name + ".dat");
    std::ofstream out(data);
    for (size_t i = 0; i < c.error_percent.size(); ++i) {
      if (c.tr5_s[i]) out << c.error_percent[i] << ' ' << *c.tr5_s[i] << '\n';
    }
    plots += (plots.empty() ? "" : ", ") + quoted(data) + " using 1:2 with linespoints lw 2 pt 7 title '" + name + "'";
  }
  run_gnuplot(work, "set terminal png size 960,540\nset output " + quoted(png) +
                        "\nset logscale y\nset xlabel 'model error (%)'\nset ylabel 'smallest settling t_{r5%} (s)'\n"
                        "set grid\nset key top right\nplot " + plots + "\n");
}

}  // namespace flextune::reproduction
