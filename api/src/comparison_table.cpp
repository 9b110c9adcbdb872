#include "flextune/api/comparison_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "flextune/errors.hpp"

namespace flextune::api {
namespace {

using Row = std::vector<std::string>;

/// printf-style formatting of one finite number; "-" when not finite.
std::string fmt(const char* format, double value) {
  if (!std::isfinite(value)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

/// One cell when every joint has the same value and reads the same (the
/// usual case), else "joint 1 / joint 2 / ..".
std::string joint_cells_text(const JointVector& v, const std::vector<std::string>& cells) {
  if (cells.empty()) return "-";
  const bool same = (v.array() == v(0)).all() &&
                    std::all_of(cells.begin(), cells.end(), [&](const std::string& c) { return c == cells.front(); });
  if (same) return cells.front();
  std::string text;
  for (const std::string& c : cells) text += (text.empty() ? "" : " / ") + c;
  return text;
}

/// A per-joint value, as joint_cells_text.
std::string joint_text(const char* format, const JointVector& v) {
  std::vector<std::string> cells;
  for (const double x : v) cells.push_back(fmt(format, x));
  return joint_cells_text(v, cells);
}

/// "1 um", "50 um", "1 mm", "0.1 m": the band in the unit that reads best.
std::string band_text(double band_m) {
  if (!std::isfinite(band_m) || band_m <= 0) return "precision";
  if (band_m < 1e-3) return fmt("%g", band_m * 1e6) + " um";
  if (band_m < 1) return fmt("%g", band_m * 1e3) + " mm";
  return fmt("%g", band_m) + " m";
}

/// A spatial robot's (ArmModel::spatial) table has max |ez| after max |ey|.
Row header(double band_m, bool spatial) {
  Row h{"law", "status", "max |ex| (mm)", "max |ey| (mm)"};
  if (spatial) h.push_back("max |ez| (mm)");
  Row rest{"Kp",
          "Kd",
          // Table 4's "time for 1 um": the band around the goal, not the reference.
          "time to " + band_text(band_m) + " of goal (s)",
          "final tip error (m)",
          "peak deflection (mrad)",
          "5 % settling (s)"};
  h.insert(h.end(), rest.begin(), rest.end());
  return h;
}

// Marks on a cell whose digits the convergence check does not back (footnotes below the table).
constexpr const char* kNotConvergedMark = "*";
constexpr const char* kBelowResolutionMark = "< ";

/// `value` in the table's unit (times `scale`): digits when converged or not
/// checked, "< bound" below the integration's resolution, digits and "*" when
/// not converged.
std::string metric_text(const char* format, double value, double scale, const MetricConvergence* check) {
  if (check && check->verdict == Convergence::below_resolution) {
    return kBelowResolutionMark + fmt("%.0e", check->bound * scale);
  }
  const std::string digits = fmt(format, value * scale);
  return check && check->verdict == Convergence::not_converged ? digits + kNotConvergedMark : digits;
}

std::string optional_time(const std::optional<double>& t, const MetricConvergence* check) {
  const std::string text = t ? fmt("%.5g", *t) : "never";
  return check && check->verdict == Convergence::not_converged ? text + kNotConvergedMark : text;
}

/// A per-joint metric with its convergence marks, as joint_cells_text.
std::string joint_metric_text(const char* format, const JointVector& v, double scale, const LawResult& r,
                              const std::string& name) {
  std::vector<std::string> cells;
  for (int j = 0; j < v.size(); ++j) cells.push_back(metric_text(format, v(j), scale, r.check_of(index_field(name, j))));
  return joint_cells_text(v, cells);
}

Row row(const LawResult& r) {
  const LawMetrics& m = r.metrics;
  std::string status = r.status == RunStatus::ok ? "ok" : "diverged at " + fmt("%.5g", r.end_time_s) + " s";
  if (r.convergence && !r.convergence->status_agrees) status += kNotConvergedMark;
  Row cells{r.label, status, metric_text("%.4g", m.max_abs_ex_m, 1e3, r.check_of("max_abs_ex_m")),
            metric_text("%.4g", m.max_abs_ey_m, 1e3, r.check_of("max_abs_ey_m"))};
  if (r.spatial) cells.push_back(metric_text("%.4g", m.max_abs_ez_m, 1e3, r.check_of("max_abs_ez_m")));
  Row rest{joint_text("%.6g", r.gains.kp),
          joint_text("%.6g", r.gains.kd),
          optional_time(m.time_to_goal_precision_s, r.check_of("time_to_goal_precision_s")),
          metric_text("%.3e", m.final_tip_error_m, 1, r.check_of("final_tip_error_m")),
          joint_metric_text("%.4g", m.peak_deflection_rad, 1e3, r, "peak_deflection_rad"),
          optional_time(m.settling_time_5pct_s, r.check_of("settling_time_5pct_s"))};
  cells.insert(cells.end(), rest.begin(), rest.end());
  return cells;
}

/// What the marks in `table` mean, one line each, plus one sentence per law
/// that did not converge; empty when no law was checked.
std::vector<std::string> footnotes(const SimulationResult& result, const std::vector<Row>& table) {
  const bool checked = std::any_of(result.laws.begin(), result.laws.end(),
                                   [](const LawResult& law) { return law.convergence.has_value(); });
  if (!checked) return {};
  bool below = false, unconverged = false;
  for (std::size_t i = 1; i < table.size(); ++i) {
    for (std::size_t c = 1; c < table[i].size(); ++c) {  // not the label: a user's text
      below = below || table[i][c].find(kBelowResolutionMark) != std::string::npos;
      unconverged = unconverged || table[i][c].find(kNotConvergedMark) != std::string::npos;
    }
  }
  std::vector<std::string> notes{
      "Every number was checked against a run at ten times tighter integration (CVODE tolerances / 10, or 4 x the "
      "RK4 sub-steps); unmarked numbers change by at most 1 % or 0.1 um."};
  if (below) {
    notes.push_back("< x: below the integration's resolution: integration noise no larger than x, whose digits "
                    "change with the tolerance.");
  }
  if (unconverged) {
    notes.push_back("*: not converged: changes by more than 1 % and more than 0.1 um (or one output period) with "
                    "the tighter integration, or the tighter run's status differs; its digits depend on the "
                    "integration.");
  }
  for (const auto& law : result.laws) {
    const std::string sentence = convergence_sentence(law);
    if (!sentence.empty()) notes.push_back(law.label + ": " + sentence);
  }
  return notes;
}

std::vector<Row> rows(const SimulationResult& result, double band_m) {
  std::vector<Row> table{header(band_m, result.spatial)};
  for (const auto& law : result.laws) table.push_back(row(law));
  return table;
}

/// Markdown cells: a '|' in a label would end the cell; a line break the row.
std::string markdown_cell(const std::string& text) {
  std::string cell;
  for (const char c : text) {
    if (c == '|') {
      cell += "\\|";
    } else if (c == '\n' || c == '\r') {
      cell += ' ';
    } else {
      cell += c;
    }
  }
  return cell;
}

}  // namespace

std::string convergence_sentence(const LawResult& law) {
  if (!law.convergence || law.convergence->converged()) return "";
  const LawConvergence& c = *law.convergence;
  const IntegratorSettings& t = c.tightened;
  const std::string tighter = t.method == IntegrationMethod::fixed_step
                                  ? std::to_string(t.substeps_per_tick) + " RK4 sub-steps per tick instead of " +
                                        std::to_string(law.substeps_per_tick)
                                  : "CVODE tolerances " + fmt("%g", t.relative_tolerance) + " (relative) and " +
                                        fmt("%g", t.absolute_tolerance) + " (absolute)";
  if (!c.status_agrees) {
    return "not converged: with " + tighter + " the run " +
           (c.tightened_divergence.empty() ? std::string("stays ok") : "diverges: " + c.tightened_divergence);
  }
  // The metric that moved most for its size names the problem.
  const MetricConvergence* worst = nullptr;
  double worst_ratio = 0;
  for (const auto& m : c.metrics) {
    if (m.verdict != Convergence::not_converged) continue;
    const double scale = std::max(std::abs(m.value.value_or(0)), std::abs(m.tightened.value_or(0)));
    const double ratio = scale > 0 ? m.change / scale : m.change;
    if (!worst || ratio > worst_ratio) {
      worst = &m;
      worst_ratio = ratio;
    }
  }
  if (!worst) return "";
  auto value_text = [](const std::optional<double>& v) { return v ? fmt("%.4g", *v) : std::string("never"); };
  return "not converged: " + worst->name + " is " + value_text(worst->value) + " and " +
         value_text(worst->tightened) + " with " + tighter + ": its numbers depend on the integration.";
}

std::string comparison_table_markdown(const SimulationResult& result, double precision_band_m) {
  const auto table = rows(result, precision_band_m);
  std::string text;
  for (std::size_t i = 0; i < table.size(); ++i) {
    text += "|";
    for (const auto& cell : table[i]) text += " " + markdown_cell(cell) + " |";
    text += "\n";
    if (i == 0) {
      text += "|";
      for (std::size_t c = 0; c < table[0].size(); ++c) text += c == 0 ? " --- |" : " ---: |";
      text += "\n";
    }
  }
  const auto notes = footnotes(result, table);
  if (!notes.empty()) text += "\n";
  for (const auto& note : notes) text += note + "\n";
  return text;
}

std::string comparison_table_text(const SimulationResult& result, double precision_band_m) {
  auto table = rows(result, precision_band_m);
  for (auto& r : table) {
    for (auto& cell : r) std::replace_if(cell.begin(), cell.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  }
  std::vector<std::size_t> width(table[0].size(), 0);
  for (const auto& r : table) {
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  auto line = [&](const Row& r) {
    std::string text;
    for (std::size_t c = 0; c < r.size(); ++c) {
      const std::string pad(width[c] - r[c].size(), ' ');
      if (c > 0) text += "  ";
      // The label and status read left to right; numbers line up on the right.
      text += c < 2 ? r[c] + pad : pad + r[c];
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text + "\n";
  };
  std::string text = line(table[0]);
  std::size_t total = 0;
  for (const auto w : width) total += w;
  text += std::string(total + 2 * (width.size() - 1), '-') + "\n";
  for (std::size_t i = 1; i < table.size(); ++i) text += line(table[i]);
  const auto notes = footnotes(result, table);
  if (!notes.empty()) text += "\n";
  for (const auto& note : notes) text += note + "\n";
  return text;
}

}  // namespace flextune::api
