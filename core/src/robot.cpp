#include "flextune/robot.hpp"

#include <cmath>
#include <memory>
#include <utility>

#include "flextune/errors.hpp"
#include "flextune/kdl_chain_arm.hpp"

namespace flextune {
namespace {

/// Every check of validate_robot_parameters; for a robot of a URDF, the
/// chain that the last check built (else null), so that RobotModel need not
/// parse the document twice.
std::unique_ptr<KdlChainArm> checked_chain(const RobotParameters& parameters, const std::string& prefix) {
  IssueCollector issues;
  const int n = static_cast<int>(parameters.joints.size());
  if (n < 1 || n > kMaxJoints) {
    issues.add(prefix + ".joints", std::to_string(n) + " entries", "must have 1 to " + std::to_string(kMaxJoints));
    issues.throw_if_any();
  }
  const bool from_urdf = parameters.urdf.has_value();
  // Upper bounds keep the simulation meaningful and the integrator finite:
  // they are far beyond any industrial SCARA, not tuning advice.
  for (int i = 0; i < n; ++i) {
    const auto& j = parameters.joints[static_cast<size_t>(i)];
    const std::string p = prefix + ".joints[" + std::to_string(i) + "].";
    if (from_urdf) {
      // The links are the URDF's: a value here would be a second, silent source.
      for (const auto& [key, value] : {std::pair{"length_m", j.length_m}, std::pair{"mass_kg", j.mass_kg},
                                       std::pair{"com_distance_m", j.com_distance_m},
                                       std::pair{"inertia_kg_m2", j.inertia_kg_m2}}) {
        if (value != 0) issues.add(p + key, value, "must be absent: the links are the URDF's (" + parameters.urdf->file + ")");
      }
    } else {
      issues.check_range(p + "length_m", j.length_m, 0.0, 10.0, false, true);
      issues.check_range(p + "mass_kg", j.mass_kg, 0.0, 1e4, false, true);
      issues.check_range(p + "com_distance_m", j.com_distance_m, 0.0, 10.0, true, true);
      issues.check_range(p + "inertia_kg_m2", j.inertia_kg_m2, 0.0, 1e4, true, true);
    }
    issues.check_range(p + "dry_friction_N_m", j.dry_friction_N_m, 0.0, 1e4, true, true);
    issues.check_range(p + "viscous_friction_N_m_s_per_rad", j.viscous_friction_N_m_s_per_rad, 0.0, 1e5, true, true);
    issues.check_range(p + "stiffness_N_m_per_rad", j.stiffness_N_m_per_rad, 0.0, 1e9, false, true);
    issues.check_range(p + "damping_N_m_s_per_rad", j.damping_N_m_s_per_rad, 0.0, 1e7, false, true);
    // SI, as the scenario's move limits (a robot file may give them in degrees, converted on reading).
    issues.check_range(p + "max_velocity_rad_per_s", j.max_velocity_rad_per_s, 0.0, kMaxJointVelocity_rad_per_s, false,
                       true);
    issues.check_range(p + "max_acceleration_rad_per_s2", j.max_acceleration_rad_per_s2, 0.0,
                       kMaxJointAcceleration_rad_per_s2, false, true);
  }
  // The link-side inertia matrix must be positive definite: with the other
  // joints held, link i alone resists joint i's turning through its own
  // m_i Lc_i^2 + I_i about that joint's axis (two links: a22 > 0 needs
  // m2 Lc2^2 + I2 > 0, and det A > 0 then follows from m1 Lc1^2 + I1 > 0).
  // From the outermost link in, as the two-link rule was written.
  for (int i = n - 1; i >= 0 && !from_urdf; --i) {
    const auto& j = parameters.joints[static_cast<size_t>(i)];
    if (std::isfinite(j.mass_kg) && std::isfinite(j.com_distance_m) && std::isfinite(j.inertia_kg_m2) &&
        j.mass_kg * j.com_distance_m * j.com_distance_m + j.inertia_kg_m2 <= 0) {
      const std::string k = std::to_string(i + 1);
      issues.add(index_field(prefix + ".joints", i) + ".inertia_kg_m2", j.inertia_kg_m2,
                 "m" + k + " Lc" + k + "^2 + I" + k + " must be > 0 for a positive definite inertia matrix");
    }
  }
  // Measured modes are the two-link identification's data (q2 and two
  // frequencies); another arm has no place to put them.
  if (from_urdf && !parameters.measured_modes.empty()) {
    issues.add(prefix + ".measured_modes", std::to_string(parameters.measured_modes.size()) + " entries",
               "must be empty for a robot of a URDF (modal identification fits the two-link closed forms' parameters)");
  } else if (n != kJoints && !parameters.measured_modes.empty()) {
    issues.add(prefix + ".measured_modes", std::to_string(parameters.measured_modes.size()) + " entries",
               "must be empty for an arm of " + std::to_string(n) +
                   " joints (modal identification is written for two links)");
  }
  for (size_t m = 0; m < parameters.measured_modes.size(); ++m) {
    const auto& mode = parameters.measured_modes[m];
    const std::string p = prefix + ".measured_modes[" + std::to_string(m) + "].";
    issues.check_range(p + "q2_deg", mode.q2_rad / kDegToRad, -360, 360);
    for (size_t k = 0; k < 2; ++k) {
      issues.check_positive(p + "frequencies_Hz[" + std::to_string(k) + "]", mode.frequencies_Hz[k]);
      if (!std::isnan(mode.damping_ratios[k])) {
        issues.check_range(p + "damping_ratios[" + std::to_string(k) + "]", mode.damping_ratios[k], 0.0, 1.0);
      }
    }
  }
  issues.throw_if_any();
  if (!from_urdf) return nullptr;
  const UrdfLinks& u = *parameters.urdf;
  try {
    auto chain = std::make_unique<KdlChainArm>(u.text, u.base_link, u.tip_link);
    if (chain->joint_count() != n) {
      throw ValidationError(prefix + ".joints", std::to_string(n) + " entries",
                            "must have one per moving joint of the URDF's chain from " + u.base_link + " to " +
                                u.tip_link + " (" + std::to_string(chain->joint_count()) + ")");
    }
    return chain;
  } catch (const ValidationError& e) {
    // The chain's own fields ("urdf.tip_link") under the robot's prefix.
    IssueCollector located;
    for (const ValidationIssue& issue : e.issues()) {
      const bool ours = issue.field.rfind(prefix + ".", 0) == 0;
      located.add(ours ? issue.field : prefix + "." + issue.field, issue.value, issue.limit);
    }
    located.throw_if_any();
    throw;
  }
}

/// Joint axis to joint axis, and the last to the tip, at q = 0 (m).
JointVector chain_lengths(const KdlChainArm& chain) {
  const std::vector<Point3> points = chain.joint_positions(JointVector::Zero(chain.joint_count()));
  JointVector lengths(chain.joint_count());
  for (int i = 0; i < chain.joint_count(); ++i) {
    lengths(i) = (points[static_cast<size_t>(i) + 1] - points[static_cast<size_t>(i)]).norm();
  }
  return lengths;
}

}  // namespace

void validate_robot_parameters(const RobotParameters& parameters, const std::string& prefix) {
  (void)checked_chain(parameters, prefix);
}

RobotModel::RobotModel(RobotParameters parameters) : parameters_(std::move(parameters)) {
  const std::unique_ptr<KdlChainArm> chain = checked_chain(parameters_, "robot");
  lengths_m_ = chain ? chain_lengths(*chain) : per_joint(&JointParameters::length_m);
}

}  // namespace flextune
