// Shared fixtures for the engine's any-arm tests (issue 14 point 5): the
// paper's arm as a general chain of links, and a horizontal three-link arm
// with drives of the paper's kind (k, xi, Fs, Fv) but values of its own.
#pragma once

#include <memory>
#include <vector>

#include "flextune/arm_model.hpp"
#include "flextune/plant.hpp"
#include "flextune/robot.hpp"
#include "paper_robot.hpp"

namespace flextune::test {

/// The paper's two links (Table 2) as a PlanarSerialArm instead of the closed forms.
inline std::shared_ptr<const PlanarSerialArm> paper_chain() {
  return std::make_shared<PlanarSerialArm>(std::vector<PlanarLink>{{kL1, kLc1, kM1, kI1}, {kL2, kLc2, kM2, kI2}});
}

/// Lengths, centre-of-mass distances (m), masses (kg), inertias (kg m^2).
inline std::shared_ptr<const PlanarSerialArm> three_link_arm() {
  return std::make_shared<PlanarSerialArm>(
      std::vector<PlanarLink>{{0.4, 0.15, 9.0, 0.10}, {0.3, 0.2, 4.0, 0.05}, {0.15, 0.05, 1.5, 0.004}});
}

/// k (N m/rad), xi scaled by `damping_scale` (N m s/rad), and with
/// `friction` Fs (N m) and Fv (N m s/rad), else none.
inline JointDrives three_link_drives(double damping_scale, bool friction) {
  JointDrives d;
  d.stiffness_N_m_per_rad = {60000.0, 12000.0, 2500.0};
  d.damping_N_m_s_per_rad = JointVector{30.0, 10.0, 2.0} * damping_scale;
  d.dry_friction_N_m = friction ? JointVector{2.5, 1.5, 0.5} : JointVector::Zero(3);
  d.viscous_friction_N_m_s_per_rad = friction ? JointVector{20.0, 8.0, 2.0} : JointVector::Zero(3);
  return d;
}

/// The paper's two joints (robot file parameters) and a third, light outer link:
/// presets/robots/planar-3r.json (api.Presets.TheThreeJointRobotIs* checks the file).
inline RobotParameters three_joint_robot() {
  RobotParameters p = paper_robot_parameters();
  JointParameters outer = p.joints[1];
  outer.length_m = 0.12;
  outer.com_distance_m = 0.05;
  outer.mass_kg = 1.5;
  outer.inertia_kg_m2 = 0.004;
  outer.stiffness_N_m_per_rad = 2500;
  outer.damping_N_m_s_per_rad = 2;
  p.joints.push_back(outer);
  return p;
}

}  // namespace flextune::test
