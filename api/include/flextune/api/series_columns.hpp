// The columns of a recorded time series, named with their units, generated
// from the joint count (issue 14 point 5) and shared by the CSV writer, the
// JSON result ("series") and the live session's frames.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "flextune/metrics.hpp"
#include "flextune/simulation.hpp"

namespace flextune::api {

/// What a column holds.
enum class SeriesQuantity {
  time,                  ///< t (s)
  desired_angle,         ///< qd, per joint (rad)
  motor_angle,           ///< q, per joint (rad)
  link_angle,            ///< qe, per joint (rad)
  estimated_link_angle,  ///< the link angle the law believes, per joint (rad)
  deflection,            ///< q - qe, per joint (rad)
  desired_tip,           ///< FK(qd), x, y (and z) (m)
  tip,                   ///< FK(qe), x, y (and z) (m)
  tip_error,             ///< p - pd, x, y (and z) (m)
  joint_error,           ///< qe - qd, per joint (rad)
  torque,                ///< applied motor torque, per joint (N m)
};

struct SeriesColumn {
  std::string name;   ///< e.g. "qd1_rad"
  SeriesQuantity quantity = SeriesQuantity::time;
  int index = 0;      ///< the joint (0 for joint 1) or the Cartesian axis (0: x, 1: y, 2: z)
  /// The sample's value in the column's unit.
  [[nodiscard]] double value(const Sample& sample) const;
};

/// Every column for a robot of `joint_count` joints, in this order: t_s;
/// qd<j>_rad, q<j>_rad, qe<j>_rad, qe_est<j>_rad, deflection<j>_rad for j =
/// 1..n; xd_m, yd_m, x_m, y_m, ex_m, ey_m; e<j>_rad, torque<j>_N_m. Deflection
/// is q - qe, the tip error (ex, ey) is p - pd, the joint error (e<j>) is qe -
/// qd (the same sign as the tip error). `joint_count` must be 1 to kMaxJoints.
/// A `spatial` arm's (ArmModel::spatial) tip columns have a z after each y:
/// zd_m, z_m, ez_m; a planar arm's z is constant, so it has none.
std::vector<SeriesColumn> make_series_columns(int joint_count, bool spatial = false);

/// make_series_columns(joint_count, spatial), built once per joint count.
std::span<const SeriesColumn> series_columns(int joint_count = kJoints, bool spatial = false);

/// The joint count of a law's recorded samples (the paper's two when it
/// recorded none): what its series' columns are made for.
int recorded_joint_count(const LawResult& result);

/// The columns of a live frame (api/live-protocol.md), for `joint_count`
/// joints: t_s, e<j>_rad, ex_m, ey_m, x_m, y_m, xd_m, yd_m, deflection<j>_rad,
/// torque<j>_N_m, taken from make_series_columns so that they are named and
/// computed as in the REST series; a spatial arm's add ez_m, z_m and zd_m.
/// Built once per joint count.
std::span<const SeriesColumn> live_frame_columns(int joint_count, bool spatial = false);

}  // namespace flextune::api
