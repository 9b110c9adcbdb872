#include "flextune/api/series_columns.hpp"

#include <array>

namespace flextune::api {

std::span<const SeriesColumn> series_columns() {
  // Captureless lambdas convert to the plain function pointers of the table.
  static constexpr std::array<SeriesColumn, 21> kColumns{{
      {"t_s", [](const Sample& s) { return s.t_s; }},
      {"qd1_rad", [](const Sample& s) { return s.qd(0); }},
      {"qd2_rad", [](const Sample& s) { return s.qd(1); }},
      {"q1_rad", [](const Sample& s) { return s.q(0); }},
      {"q2_rad", [](const Sample& s) { return s.q(1); }},
      {"qe1_rad", [](const Sample& s) { return s.qe(0); }},
      {"qe2_rad", [](const Sample& s) { return s.qe(1); }},
      {"qe_est1_rad", [](const Sample& s) { return s.qe_estimate(0); }},
      {"qe_est2_rad", [](const Sample& s) { return s.qe_estimate(1); }},
      {"deflection1_rad", [](const Sample& s) { return s.deflection()(0); }},
      {"deflection2_rad", [](const Sample& s) { return s.deflection()(1); }},
      {"xd_m", [](const Sample& s) { return s.tip_desired(0); }},
      {"yd_m", [](const Sample& s) { return s.tip_desired(1); }},
      {"x_m", [](const Sample& s) { return s.tip(0); }},
      {"y_m", [](const Sample& s) { return s.tip(1); }},
      {"ex_m", [](const Sample& s) { return s.tip_error()(0); }},
      {"ey_m", [](const Sample& s) { return s.tip_error()(1); }},
      {"e1_rad", [](const Sample& s) { return s.joint_error()(0); }},
      {"e2_rad", [](const Sample& s) { return s.joint_error()(1); }},
      {"torque1_N_m", [](const Sample& s) { return s.torque(0); }},
      {"torque2_N_m", [](const Sample& s) { return s.torque(1); }},
  }};
  return kColumns;
}

}  // namespace flextune::api
