#include "flextune/api/identification_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "degrees.hpp"
#include "flextune/api/value_text.hpp"
#include "flextune/errors.hpp"

namespace flextune::api {
namespace {

/// One data row: its line number (1-based) and its fields.
struct CsvRow {
  std::size_t line = 0;
  std::vector<std::string_view> fields;
};

/// A CSV field as shown in an error: quoted, cut on a UTF-8 boundary.
std::string quoted(std::string_view s) { return "\"" + truncate_text(std::string(s)) + "\""; }

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

/// The data rows of a CSV with exactly the header `header`.
std::vector<CsvRow> read_rows(std::string_view text, std::string_view header) {
  using Limits = IdentificationCsvLimits;
  if (text.size() > Limits::kMaxBytes) {
    throw ValidationError("csv", std::to_string(text.size()) + " bytes",
                          "must be at most " + std::to_string(Limits::kMaxBytes) + " bytes");
  }
  // A BOM is invisible in an editor and in an error message: the header
  // line would print exactly as the expected one, so name it instead.
  constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
  if (text.starts_with(kUtf8Bom)) {
    throw ValidationError("line 1 (header)", "a UTF-8 byte order mark (bytes EF BB BF) before the header",
                          "the file must start with the header " + std::string(header) +
                              ": save it as UTF-8 without BOM (or ASCII)");
  }
  const auto expected = split(header);
  std::vector<CsvRow> rows;
  bool have_header = false;
  std::size_t line_number = 0, start = 0;
  while (start < text.size()) {
    const auto end = text.find('\n', start);
    std::string_view line = text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
    start = end == std::string_view::npos ? text.size() : end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string where = "line " + std::to_string(line_number);
    if (line.size() > Limits::kMaxLineBytes) {
      throw ValidationError(where, std::to_string(line.size()) + " bytes",
                            "a line must be at most " + std::to_string(Limits::kMaxLineBytes) + " bytes");
    }
    if (line.empty() || line.front() == '#') continue;
    if (!have_header) {
      if (line != header) {
        throw ValidationError(where + " (header)", quoted(line), "must be exactly " + std::string(header));
      }
      have_header = true;
      continue;
    }
    CsvRow row{line_number, split(line)};
    if (row.fields.size() != expected.size()) {
      throw ValidationError(where, std::to_string(row.fields.size()) + " fields",
                            "must have " + std::to_string(expected.size()) + " fields: " + std::string(header));
    }
    if (rows.size() == Limits::kMaxRows) {
      throw ValidationError(where, "more than " + std::to_string(Limits::kMaxRows) + " rows",
                            "must have at most " + std::to_string(Limits::kMaxRows) + " data rows");
    }
    rows.push_back(std::move(row));
  }
  if (!have_header) throw ValidationError("csv", "no header", "the first line must be " + std::string(header));
  if (rows.empty()) throw ValidationError("csv", "no data rows", "needs at least one row after the header");
  return rows;
}

std::string column(const CsvRow& row, std::string_view header, std::size_t i) {
  return "line " + std::to_string(row.line) + ", column " + std::string(split(header)[i]);
}

/// A finite number; `empty_ok` makes an empty field NaN.
double number(const CsvRow& row, std::string_view header, std::size_t i, bool empty_ok = false) {
  const std::string_view s = row.fields[i];
  if (s.empty() && empty_ok) return std::numeric_limits<double>::quiet_NaN();
  double v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) {
    throw ValidationError(column(row, header, i), quoted(s), empty_ok ? "must be a number or empty" : "must be a number");
  }
  if (!std::isfinite(v)) throw ValidationError(column(row, header, i), quoted(s), "must be finite");
  return v;
}

double number_in(const CsvRow& row, std::string_view header, std::size_t i, double lo, double hi) {
  const double v = number(row, header, i);
  if (v < lo || v > hi) {
    throw ValidationError(column(row, header, i), quoted(row.fields[i]),
                          "must be in [" + format_number(lo) + ", " + format_number(hi) + "]");
  }
  return v;
}

// Physical plausibility limits: far beyond a SCARA's, they catch unit mistakes.
constexpr double kMaxAbsAngle_rad = 100.0;   ///< encoder angles (rad): ~16 turns
constexpr double kMaxAbsPosition_m = 1000.0; ///< tracker coordinates (m)
constexpr double kMaxAbsCurrent_A = 1e4;
constexpr double kMaxAbsTime_s = 1e7;
constexpr int kMaxMotionId = 1000000;

std::string format_g(double v, int digits) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

void write_comment(std::ostringstream& out, const std::vector<std::string>& comment) {
  for (const auto& c : comment) out << "# " << c << '\n';
}

}  // namespace

identification::GeometricMeasurements geometric_from_csv(std::string_view text) {
  const std::string_view h = kGeometricCsvHeader;
  identification::GeometricMeasurements m;
  for (const auto& row : read_rows(text, h)) {
    identification::TrackerPoint p;
    p.q_rad = {number_in(row, h, 1, -kMaxAbsAngle_rad, kMaxAbsAngle_rad),
               number_in(row, h, 2, -kMaxAbsAngle_rad, kMaxAbsAngle_rad)};
    for (std::size_t k = 0; k < 3; ++k) {
      p.p_m(static_cast<Eigen::Index>(k)) = number_in(row, h, 3 + k, -kMaxAbsPosition_m, kMaxAbsPosition_m);
    }
    const std::string_view set = row.fields[0];
    if (set == "q1_circle") m.q1_circle.push_back(p);
    else if (set == "q2_circle") m.q2_circle.push_back(p);
    else if (set == "validation") m.validation.push_back(p);
    else throw ValidationError(column(row, h, 0), quoted(set), "must be q1_circle, q2_circle or validation");
  }
  return m;
}

identification::DynamicMeasurements dynamic_from_csv(std::string_view text, const Vec2& torque_constant) {
  const std::string_view h = kDynamicCsvHeader;
  identification::DynamicMeasurements m;
  m.torque_constant_N_m_per_A = torque_constant;
  std::vector<int> seen;
  for (const auto& row : read_rows(text, h)) {
    const double id = number_in(row, h, 0, 0, kMaxMotionId);
    if (id != std::floor(id)) throw ValidationError(column(row, h, 0), quoted(row.fields[0]), "must be a whole number");
    const int motion = static_cast<int>(id);
    const std::string_view kind = row.fields[1];
    if (kind != "low_speed" && kind != "fast") {
      throw ValidationError(column(row, h, 1), quoted(kind), "must be low_speed or fast");
    }
    if (m.motions.empty() || m.motions.back().id != motion) {
      for (const int s : seen) {
        if (s == motion) {
          throw ValidationError(column(row, h, 0), quoted(row.fields[0]),
                                "the rows of a motion must be consecutive (motion " + std::to_string(motion) +
                                    " appeared earlier)");
        }
      }
      seen.push_back(motion);
      identification::MotionRecord r;
      r.id = motion;
      r.low_speed = kind == "low_speed";
      m.motions.push_back(std::move(r));
    }
    auto& r = m.motions.back();
    if (r.low_speed != (kind == "low_speed")) {
      throw ValidationError(column(row, h, 1), quoted(kind),
                            "must be the same on every row of motion " + std::to_string(motion) + " (" +
                                (r.low_speed ? "low_speed" : "fast") + ")");
    }
    const double t = number_in(row, h, 2, -kMaxAbsTime_s, kMaxAbsTime_s);
    if (!r.t_s.empty() && !(t > r.t_s.back())) {
      throw ValidationError(column(row, h, 2), quoted(row.fields[2]),
                            "must be > the previous time of the motion, " + format_number(r.t_s.back()) + " s");
    }
    r.t_s.push_back(t);
    r.line.push_back(row.line);
    r.q_rad.emplace_back(number_in(row, h, 3, -kMaxAbsAngle_rad, kMaxAbsAngle_rad),
                         number_in(row, h, 4, -kMaxAbsAngle_rad, kMaxAbsAngle_rad));
    r.current_A.emplace_back(number_in(row, h, 5, -kMaxAbsCurrent_A, kMaxAbsCurrent_A),
                             number_in(row, h, 6, -kMaxAbsCurrent_A, kMaxAbsCurrent_A));
  }
  return m;
}

std::vector<MeasuredModes> modal_from_csv(std::string_view text) {
  const std::string_view h = kModalCsvHeader;
  std::vector<MeasuredModes> modes;
  for (const auto& row : read_rows(text, h)) {
    MeasuredModes mode;
    mode.q2_rad = detail::degrees_to_radians(number_in(row, h, 0, -360, 360));
    mode.frequencies_Hz = {number_in(row, h, 1, 1e-6, 1e5), number_in(row, h, 2, 1e-6, 1e5)};
    for (std::size_t k = 0; k < 2; ++k) {
      const double z = number(row, h, 3 + k, true);
      if (!std::isnan(z) && (z < 0 || z > 1)) {
        throw ValidationError(column(row, h, 3 + k), quoted(row.fields[3 + k]),
                              "must be in [0, 1] (a ratio, not a percentage) or empty");
      }
      mode.damping_ratios[k] = z;
    }
    if (!(mode.frequencies_Hz[1] > mode.frequencies_Hz[0])) {
      throw ValidationError(column(row, h, 2), quoted(row.fields[2]),
                            "must be > f1_Hz = " + format_number(mode.frequencies_Hz[0]) + " (modes in ascending order)");
    }
    modes.push_back(mode);
  }
  return modes;
}

std::string geometric_to_csv(const identification::GeometricMeasurements& m, const std::vector<std::string>& comment) {
  std::ostringstream out;
  write_comment(out, comment);
  out << kGeometricCsvHeader << '\n';
  const auto rows = [&](const char* set, const std::vector<identification::TrackerPoint>& points) {
    for (const auto& p : points) {
      // 1e-8 m and 1e-9 rad: below the tracker's and the encoders' resolution.
      out << set << ',' << format_g(p.q_rad(0), 10) << ',' << format_g(p.q_rad(1), 10) << ',' << format_g(p.p_m(0), 10)
          << ',' << format_g(p.p_m(1), 10) << ',' << format_g(p.p_m(2), 10) << '\n';
    }
  };
  rows("q1_circle", m.q1_circle);
  rows("q2_circle", m.q2_circle);
  rows("validation", m.validation);
  return out.str();
}

std::string dynamic_to_csv(const identification::DynamicMeasurements& m, const std::vector<std::string>& comment) {
  std::ostringstream out;
  write_comment(out, comment);
  out << kDynamicCsvHeader << '\n';
  for (const auto& r : m.motions) {
    const char* kind = r.low_speed ? "low_speed" : "fast";
    for (size_t i = 0; i < r.t_s.size(); ++i) {
      // Angles to 1e-9 rad (the encoder step is 6e-6 rad), currents to 1e-5 A.
      char b[160];
      std::snprintf(b, sizeof b, "%d,%s,%.6f,%.9f,%.9f,%.5f,%.5f\n", r.id, kind, r.t_s[i], r.q_rad[i](0),
                    r.q_rad[i](1), r.current_A[i](0), r.current_A[i](1));
      out << b;
    }
  }
  return out.str();
}

std::string modal_to_csv(const std::vector<MeasuredModes>& modes, const std::vector<std::string>& comment) {
  std::ostringstream out;
  write_comment(out, comment);
  out << kModalCsvHeader << '\n';
  for (const auto& mode : modes) {
    out << format_g(detail::radians_to_degrees(mode.q2_rad), 10) << ',' << format_g(mode.frequencies_Hz[0], 6) << ','
        << format_g(mode.frequencies_Hz[1], 6);
    for (const double z : mode.damping_ratios) out << ',' << (std::isnan(z) ? std::string() : format_g(z, 4));
    out << '\n';
  }
  return out.str();
}

}  // namespace flextune::api
