#include "flextune/api/series_columns.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace flextune::api {
namespace {

/// One group of columns: a per-joint quantity named prefix + (j + 1) + unit,
/// or a Cartesian point named x_name + unit, y_name + unit and, for a
/// spatial arm, z_name + unit.
struct Group {
  SeriesQuantity quantity;
  const char* prefix;  ///< per joint: "qd" (qd1_rad); Cartesian: the names of x and y below
  const char* unit;    ///< "_rad", "_N_m"; Cartesian: "_m"
  bool cartesian;
  const char* x_name;  ///< Cartesian only
  const char* y_name;
  const char* z_name;
};

constexpr Group kGroups[] = {
    {SeriesQuantity::desired_angle, "qd", "_rad", false, nullptr, nullptr, nullptr},
    {SeriesQuantity::motor_angle, "q", "_rad", false, nullptr, nullptr, nullptr},
    {SeriesQuantity::link_angle, "qe", "_rad", false, nullptr, nullptr, nullptr},
    {SeriesQuantity::estimated_link_angle, "qe_est", "_rad", false, nullptr, nullptr, nullptr},
    {SeriesQuantity::deflection, "deflection", "_rad", false, nullptr, nullptr, nullptr},
    {SeriesQuantity::desired_tip, "", "_m", true, "xd", "yd", "zd"},
    {SeriesQuantity::tip, "", "_m", true, "x", "y", "z"},
    {SeriesQuantity::tip_error, "", "_m", true, "ex", "ey", "ez"},
    {SeriesQuantity::joint_error, "e", "_rad", false, nullptr, nullptr, nullptr},
    {SeriesQuantity::torque, "torque", "_N_m", false, nullptr, nullptr, nullptr},
};

constexpr SeriesQuantity kFrameQuantities[] = {SeriesQuantity::time,        SeriesQuantity::joint_error,
                                               SeriesQuantity::tip_error,   SeriesQuantity::tip,
                                               SeriesQuantity::desired_tip, SeriesQuantity::deflection,
                                               SeriesQuantity::torque};

}  // namespace

double SeriesColumn::value(const Sample& s) const {
  switch (quantity) {
    case SeriesQuantity::time:
      return s.t_s;
    case SeriesQuantity::desired_angle:
      return s.qd(index);
    case SeriesQuantity::motor_angle:
      return s.q(index);
    case SeriesQuantity::link_angle:
      return s.qe(index);
    case SeriesQuantity::estimated_link_angle:
      return s.qe_estimate(index);
    case SeriesQuantity::deflection:
      return s.deflection()(index);
    case SeriesQuantity::desired_tip:
      return s.tip_desired(index);
    case SeriesQuantity::tip:
      return s.tip(index);
    case SeriesQuantity::tip_error:
      return s.tip_error()(index);
    case SeriesQuantity::joint_error:
      return s.joint_error()(index);
    case SeriesQuantity::torque:
      return s.torque(index);
  }
  return 0;
}

std::vector<SeriesColumn> make_series_columns(int joint_count, bool spatial) {
  if (joint_count < 1 || joint_count > kMaxJoints) {
    throw std::invalid_argument("series columns for " + std::to_string(joint_count) + " joints: a Sample holds 1 to " +
                                std::to_string(kMaxJoints));
  }
  std::vector<SeriesColumn> columns{{"t_s", SeriesQuantity::time, 0}};
  for (const Group& g : kGroups) {
    if (g.cartesian) {
      columns.push_back({std::string(g.x_name) + g.unit, g.quantity, 0});
      columns.push_back({std::string(g.y_name) + g.unit, g.quantity, 1});
      if (spatial) columns.push_back({std::string(g.z_name) + g.unit, g.quantity, 2});
      continue;
    }
    for (int j = 0; j < joint_count; ++j) columns.push_back({g.prefix + std::to_string(j + 1) + g.unit, g.quantity, j});
  }
  return columns;
}

namespace {

/// `make(n, spatial)` for every joint count 1..kMaxJoints, planar then
/// spatial, built once; entry 0 unused.
using ColumnsByJointCount = std::array<std::array<std::vector<SeriesColumn>, kMaxJoints + 1>, 2>;

template <class Make>
ColumnsByJointCount columns_by_joint_count(Make make) {
  ColumnsByJointCount by_joints;
  for (const bool spatial : {false, true}) {
    for (int n = 1; n <= kMaxJoints; ++n) by_joints[spatial ? 1 : 0][static_cast<std::size_t>(n)] = make(n, spatial);
  }
  return by_joints;
}

std::span<const SeriesColumn> for_joint_count(const ColumnsByJointCount& table, int joint_count, bool spatial) {
  if (joint_count < 1 || joint_count > kMaxJoints) make_series_columns(joint_count);  // throws, naming the limit
  return table[spatial ? 1 : 0][static_cast<std::size_t>(joint_count)];
}

std::vector<SeriesColumn> make_live_frame_columns(int joint_count, bool spatial) {
  const std::vector<SeriesColumn> all = make_series_columns(joint_count, spatial);
  std::vector<SeriesColumn> frame;
  for (const SeriesQuantity q : kFrameQuantities) {
    for (const SeriesColumn& c : all) {
      if (c.quantity == q) frame.push_back(c);
    }
  }
  return frame;
}

}  // namespace

std::span<const SeriesColumn> series_columns(int joint_count, bool spatial) {
  static const ColumnsByJointCount kColumns = columns_by_joint_count(make_series_columns);
  return for_joint_count(kColumns, joint_count, spatial);
}

int recorded_joint_count(const LawResult& result) {
  return result.series.empty() ? kJoints : result.series.front().joint_count();
}

std::span<const SeriesColumn> live_frame_columns(int joint_count, bool spatial) {
  static const ColumnsByJointCount kColumns = columns_by_joint_count(make_live_frame_columns);
  return for_joint_count(kColumns, joint_count, spatial);
}

}  // namespace flextune::api
