// The robot: immutable, validated parameters of a horizontal arm of links
// about parallel vertical axes, the paper's two-axis SCARA (Table 2 and
// section 2.3) by default. Runtime data (states) lives elsewhere, as in
// MuJoCo's mjModel / mjData split.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flextune/types.hpp"

namespace flextune {

/// The largest joint move limits a robot file may give (SI; 2000 rad/s is
/// 114,592 deg/s, above the 1e5 deg/s a file in degrees may give).
inline constexpr double kMaxJointVelocity_rad_per_s = 2000;
inline constexpr double kMaxJointAcceleration_rad_per_s2 = 2e5;

/// Parameters of one axis. Every field is SI; the JSON names carry the unit.
struct JointParameters {
  double length_m = 0;                      ///< arm length L (m)
  double mass_kg = 0;                       ///< link mass m (kg)
  double com_distance_m = 0;                ///< joint centre to centre of mass, Lc (m)
  double inertia_kg_m2 = 0;                 ///< link inertia about its centre of mass, I (kg m^2)
  double dry_friction_N_m = 0;              ///< Coulomb friction Fs, motor side (N m)
  double viscous_friction_N_m_s_per_rad = 0;  ///< viscous friction Fv, motor side (N m s/rad)
  double stiffness_N_m_per_rad = 0;         ///< joint stiffness k (N m/rad)
  double damping_N_m_s_per_rad = 0;         ///< joint damping xi (N m s/rad)
  double max_velocity_rad_per_s = 0;        ///< trajectory velocity limit (rad/s)
  double max_acceleration_rad_per_s2 = 0;   ///< trajectory acceleration limit (rad/s^2)
};

/// A measured mode set at one configuration (paper Table 1).
struct MeasuredModes {
  double q2_rad = 0;                       ///< configuration of joint 2 (rad)
  std::array<double, 2> frequencies_Hz{};  ///< first and second natural frequency (Hz)
  std::array<double, 2> damping_ratios{};  ///< modal damping ratio zeta (-), NaN when not measured
};

/// The links of a robot from a URDF instead of its joints' lengths, masses
/// and inertias (issue 17): the document and the chain's two ends.
struct UrdfLinks {
  std::string file;       ///< as the robot file names it, relative to its folder (written back as given)
  std::string text;       ///< the URDF document
  std::string base_link;  ///< the chain starts at this link...
  std::string tip_link;   ///< ...and ends at this one (the tool point)
};

struct RobotParameters {
  std::string id;    ///< short identifier, e.g. "scara-s600"
  std::string name;  ///< human-readable name
  /// One per joint, from the base out: 1 to kMaxJoints; the paper's two by default.
  std::vector<JointParameters> joints = std::vector<JointParameters>(kJoints);
  std::vector<MeasuredModes> measured_modes;  ///< optional reference data
  /// When set, the links come from the URDF's chain (one joint entry per
  /// moving joint on it, with the drives' parameters only), not from the
  /// joints' length_m, mass_kg, com_distance_m and inertia_kg_m2 (all 0).
  std::optional<UrdfLinks> urdf;
};

/// Validated, immutable robot. Construction checks every parameter and throws
/// ValidationError naming the field, the value and the limit.
class RobotModel {
 public:
  explicit RobotModel(RobotParameters parameters);

  [[nodiscard]] const RobotParameters& parameters() const { return parameters_; }
  [[nodiscard]] const JointParameters& joint(int i) const { return parameters_.joints[static_cast<size_t>(i)]; }
  [[nodiscard]] int joint_count() const { return static_cast<int>(parameters_.joints.size()); }

  // One entry per joint.
  /// Joint axis to joint axis (the last: to the tip) (m); from the URDF's
  /// chain at q = 0 when the robot has one, in its base's x-y plane (the top view).
  [[nodiscard]] JointVector lengths_m() const { return lengths_m_; }
  [[nodiscard]] JointVector stiffness() const { return per_joint(&JointParameters::stiffness_N_m_per_rad); }
  [[nodiscard]] JointVector damping() const { return per_joint(&JointParameters::damping_N_m_s_per_rad); }
  [[nodiscard]] JointVector dry_friction() const { return per_joint(&JointParameters::dry_friction_N_m); }
  [[nodiscard]] JointVector viscous_friction() const {
    return per_joint(&JointParameters::viscous_friction_N_m_s_per_rad);
  }
  [[nodiscard]] JointVector max_velocity() const { return per_joint(&JointParameters::max_velocity_rad_per_s); }
  [[nodiscard]] JointVector max_acceleration() const {
    return per_joint(&JointParameters::max_acceleration_rad_per_s2);
  }

 private:
  [[nodiscard]] JointVector per_joint(double JointParameters::*field) const {
    JointVector v(joint_count());
    for (int i = 0; i < joint_count(); ++i) v(i) = joint(i).*field;
    return v;
  }
  RobotParameters parameters_;
  JointVector lengths_m_;
};

/// Checks a parameter set without constructing; `prefix` is prepended to field names.
void validate_robot_parameters(const RobotParameters& parameters, const std::string& prefix = "robot");

}  // namespace flextune
