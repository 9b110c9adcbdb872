#include "flextune/api/result_csv.hpp"

#include <cmath>
#include <cstdio>

#include "flextune/api/series_columns.hpp"

namespace flextune::api {
namespace {

/// RFC 4180: a field holding a comma, a quote or a line break is quoted,
/// with quotes doubled. Labels are free text.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

/// %.17g reads back to the same double; non-finite is an empty field, which
/// plotting tools read as missing.
void write_number(std::ostream& out, double value) {
  if (!std::isfinite(value)) return;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  out << buffer;
}

}  // namespace

std::string series_csv_header(int joint_count, bool spatial) {
  std::string header;
  for (const auto& column : series_columns(joint_count, spatial)) {
    if (!header.empty()) header += ",";
    header += column.name;
    if (column.name == "t_s") header += ",law";
  }
  return header;
}

void write_series_csv(std::ostream& out, const SimulationResult& result) {
  // Every law of a run has the one robot's joints.
  const int joints = result.laws.empty() ? kJoints : recorded_joint_count(result.laws.front());
  const std::span<const SeriesColumn> columns = series_columns(joints, result.spatial);
  out << series_csv_header(joints, result.spatial) << '\n';
  for (const auto& law : result.laws) {
    const std::string label = csv_field(law.label);
    for (const auto& sample : law.series) {
      bool first = true;
      for (const auto& column : columns) {
        if (!first) out << ',';
        first = false;
        write_number(out, column.value(sample));
        if (column.name == "t_s") out << ',' << label;
      }
      out << '\n';
    }
  }
}

}  // namespace flextune::api
