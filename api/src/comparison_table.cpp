#include "flextune/api/comparison_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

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

/// One value when both joints agree (the usual case), else "joint 1 / joint 2".
std::string pair_text(const char* format, const Vec2& v) {
  if (v(0) == v(1)) return fmt(format, v(0));
  return fmt(format, v(0)) + " / " + fmt(format, v(1));
}

/// "1 um", "50 um", "1 mm", "0.1 m": the band in the unit that reads best.
std::string band_text(double band_m) {
  if (!std::isfinite(band_m) || band_m <= 0) return "precision";
  if (band_m < 1e-3) return fmt("%g", band_m * 1e6) + " um";
  if (band_m < 1) return fmt("%g", band_m * 1e3) + " mm";
  return fmt("%g", band_m) + " m";
}

Row header(double band_m) {
  return {"law",
          "status",
          "max |ex| (mm)",
          "max |ey| (mm)",
          "Kp",
          "Kd",
          // Table 4's "time for 1 um": the band around the goal, not the reference.
          "time to " + band_text(band_m) + " of goal (s)",
          "final tip error (m)",
          "peak deflection (mrad)",
          "5 % settling (s)"};
}

std::string optional_time(const std::optional<double>& t) { return t ? fmt("%.5g", *t) : "never"; }

Row row(const LawResult& r) {
  const LawMetrics& m = r.metrics;
  const std::string status =
      r.status == RunStatus::ok ? "ok" : "diverged at " + fmt("%.5g", r.end_time_s) + " s";
  return {r.label,
          status,
          fmt("%.4g", m.max_abs_ex_m * 1e3),
          fmt("%.4g", m.max_abs_ey_m * 1e3),
          pair_text("%.6g", r.gains.kp),
          pair_text("%.6g", r.gains.kd),
          optional_time(m.time_to_goal_precision_s),
          fmt("%.3e", m.final_tip_error_m),
          pair_text("%.4g", m.peak_deflection_rad * 1e3),
          optional_time(m.settling_time_5pct_s)};
}

std::vector<Row> rows(const SimulationResult& result, double band_m) {
  std::vector<Row> table{header(band_m)};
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
  return text;
}

}  // namespace flextune::api
