// Shared fixtures for the engine tests: the paper's SCARA (DESIGN.md section
// 1, paper Table 2 and section 2.3) and the paper's move (section 3.3), built
// directly as C++ structs (not through the JSON layer).
#pragma once

#include <algorithm>
#include <cmath>

#include "flextune/robot.hpp"
#include "flextune/scenario.hpp"
#include "flextune/trajectory.hpp"
#include "flextune/types.hpp"

namespace flextune::test {

// Table 2 of the paper, as restated in DESIGN.md section 1 (SI units).
inline constexpr double kL1 = 0.324489, kL2 = 0.275019;    // arm lengths (m)
inline constexpr double kM1 = 12.0, kM2 = 6.21;            // masses (kg)
inline constexpr double kLc1 = 0.12, kLc2 = 0.225;         // centre-of-mass distances (m)
inline constexpr double kI1 = 0.082, kI2 = 0.212;          // inertias about G (kg m^2)
inline constexpr double kFs1 = 2.73, kFs2 = 3.61;          // dry friction (N m)
inline constexpr double kFv1 = 23.12, kFv2 = 8.915;        // viscous friction (N m s/rad)
inline constexpr double kK1 = 124743.0, kK2 = 12062.0;     // joint stiffness (N m/rad)
inline constexpr double kXi1 = 57.484, kXi2 = 12.983;      // joint damping xi (N m s/rad)
// Trajectory limits (section 3.3): 386 deg/s, 386 deg/s^2 (joint 1); 720, 720 (joint 2).
inline constexpr double kVmax1 = 386.0 * kDegToRad, kAmax1 = 386.0 * kDegToRad;
inline constexpr double kVmax2 = 720.0 * kDegToRad, kAmax2 = 720.0 * kDegToRad;

/// The paper's robot parameters.
inline RobotParameters paper_robot_parameters() {
  RobotParameters p;
  p.id = "scara-s600";
  p.name = "Adept Cobra S600, axes 1 and 2 (paper Table 2)";
  auto& j1 = p.joints[0];
  j1.length_m = kL1;
  j1.mass_kg = kM1;
  j1.com_distance_m = kLc1;
  j1.inertia_kg_m2 = kI1;
  j1.dry_friction_N_m = kFs1;
  j1.viscous_friction_N_m_s_per_rad = kFv1;
  j1.stiffness_N_m_per_rad = kK1;
  j1.damping_N_m_s_per_rad = kXi1;
  j1.max_velocity_rad_per_s = kVmax1;
  j1.max_acceleration_rad_per_s2 = kAmax1;
  auto& j2 = p.joints[1];
  j2.length_m = kL2;
  j2.mass_kg = kM2;
  j2.com_distance_m = kLc2;
  j2.inertia_kg_m2 = kI2;
  j2.dry_friction_N_m = kFs2;
  j2.viscous_friction_N_m_s_per_rad = kFv2;
  j2.stiffness_N_m_per_rad = kK2;
  j2.damping_N_m_s_per_rad = kXi2;
  j2.max_velocity_rad_per_s = kVmax2;
  j2.max_acceleration_rad_per_s2 = kAmax2;
  return p;
}

/// The paper's move: q = (pi/2, -pi/2) -> (3 pi/4, -1) rad.
inline Vec2 paper_start() { return {kPi / 2, -kPi / 2}; }
inline Vec2 paper_goal() { return {3 * kPi / 4, -1.0}; }

/// The paper's move at its limits, as a core trajectory, starting at `start_time_s`.
inline PointToPointMove paper_move(double start_time_s = 0.0) {
  return PointToPointMove(paper_start(), paper_goal(), {kVmax1, kVmax2}, {kAmax1, kAmax2}, start_time_s);
}

/// A one-law scenario on the paper's robot and move: Jm = 0, sampled 10 kHz,
/// 2 s simulated, metrics sampled every millisecond.
inline Scenario paper_scenario(LawKind kind, double tr5_s) {
  Scenario s;
  s.name = "test";
  s.robot = paper_robot_parameters();
  s.move.space = MoveSpace::joint;
  s.move.start = paper_start();
  s.move.goal = paper_goal();
  s.duration_s = 2.0;
  s.output_period_s = 1e-3;
  LawSettings law;
  law.kind = kind;
  law.tr5_s = tr5_s;
  s.laws.push_back(law);
  return s;
}

/// Largest tip-error difference between two runs sampled at the same instants (m).
template <class Series>
double max_tip_difference(const Series& a, const Series& b) {
  double worst = 0;
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) worst = std::max(worst, (a[i].tip - b[i].tip).norm());
  return worst;
}

}  // namespace flextune::test
