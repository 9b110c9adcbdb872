// Identification data as CSV (docs/identification.md): strict readers with
// errors that name the line, the column, the value and the limit
// ("line 12, column q1_rad = "abc": must be a number"), and writers for the
// generated example files. A header row names the columns, with units; lines
// starting with '#' are comments; fields are plain numbers or words (no quoting).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "flextune/identification/dynamic_identification.hpp"
#include "flextune/identification/geometric_identification.hpp"
#include "flextune/robot.hpp"

namespace flextune::api {

/// Size limits of an identification CSV.
struct IdentificationCsvLimits {
  static constexpr std::size_t kMaxBytes = 16u << 20;  ///< 16 MiB (the server's body limit is lower)
  static constexpr std::size_t kMaxRows = 400000;      ///< data rows
  static constexpr std::size_t kMaxLineBytes = 1024;
};

/// set,q1_rad,q2_rad,x_m,y_m,z_m with set one of q1_circle, q2_circle, validation.
inline constexpr const char* kGeometricCsvHeader = "set,q1_rad,q2_rad,x_m,y_m,z_m";
/// motion,kind,t_s,q1_rad,q2_rad,i1_A,i2_A with kind low_speed or fast; the
/// rows of one motion are consecutive, in time order.
inline constexpr const char* kDynamicCsvHeader = "motion,kind,t_s,q1_rad,q2_rad,i1_A,i2_A";
/// q2_deg,f1_Hz,f2_Hz,zeta1,zeta2 with the damping ratios (-) optional (empty).
inline constexpr const char* kModalCsvHeader = "q2_deg,f1_Hz,f2_Hz,zeta1,zeta2";

identification::GeometricMeasurements geometric_from_csv(std::string_view text);
/// The torque constants K_j of eq. 5 (N m/A) are not in the file: they are the drive's.
identification::DynamicMeasurements dynamic_from_csv(std::string_view text, const Vec2& torque_constant_N_m_per_A);
std::vector<MeasuredModes> modal_from_csv(std::string_view text);

/// Writers; `comment` lines (without '#') go first.
std::string geometric_to_csv(const identification::GeometricMeasurements& m, const std::vector<std::string>& comment);
std::string dynamic_to_csv(const identification::DynamicMeasurements& m, const std::vector<std::string>& comment);
std::string modal_to_csv(const std::vector<MeasuredModes>& modes, const std::vector<std::string>& comment);

}  // namespace flextune::api
