// Time series as CSV for plotting tools (RFC 4180).
#pragma once

#include <ostream>
#include <string>

#include "flextune/simulation.hpp"

namespace flextune::api {

/// Header "t_s,law,qd1_rad,...,torque2_N_m" (series_columns() with "law"
/// after t_s), then one row per recorded sample of each law in order, "law"
/// being its label. Numbers are written with %.17g so they read back to the
/// same double; a non-finite value is an empty field.
void write_series_csv(std::ostream& out, const SimulationResult& result);

/// The header line (without the newline).
std::string series_csv_header(int joint_count = kJoints, bool spatial = false);

}  // namespace flextune::api
