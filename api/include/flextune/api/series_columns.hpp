// The columns of a recorded time series, named with their units, in one
// table shared by the CSV writer and the JSON result ("series").
#pragma once

#include <span>
#include <string_view>

#include "flextune/metrics.hpp"

namespace flextune::api {

struct SeriesColumn {
  std::string_view name;          ///< e.g. "qd1_rad"
  double (*value)(const Sample&); ///< the sample's value in that unit
};

/// t_s, qd1_rad, qd2_rad, q1_rad, q2_rad, qe1_rad, qe2_rad, qe_est1_rad,
/// qe_est2_rad, deflection1_rad, deflection2_rad, xd_m, yd_m, x_m, y_m, ex_m,
/// ey_m, e1_rad, e2_rad, torque1_N_m, torque2_N_m. Deflection is q - qe, the
/// tip error (ex, ey) is p - pd, the joint error (e1, e2) is qd - qe.
std::span<const SeriesColumn> series_columns();

}  // namespace flextune::api
