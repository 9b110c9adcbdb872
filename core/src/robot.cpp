#include "flextune/robot.hpp"

#include <cmath>
#include <utility>

#include "flextune/errors.hpp"

namespace flextune {

void validate_robot_parameters(const RobotParameters& parameters, const std::string& prefix) {
  IssueCollector issues;
  const int n = static_cast<int>(parameters.joints.size());
  if (n < 1 || n > kMaxJoints) {
    issues.add(prefix + ".joints", std::to_string(n) + " entries", "must have 1 to " + std::to_string(kMaxJoints));
    issues.throw_if_any();
  }
  // Upper bounds keep the simulation meaningful and the integrator finite:
  // they are far beyond any industrial SCARA, not tuning advice.
  for (int i = 0; i < n; ++i) {
    const auto& j = parameters.joints[static_cast<size_t>(i)];
    const std::string p = prefix + ".joints[" + std::to_string(i) + "].";
    issues.check_range(p + "length_m", j.length_m, 0.0, 10.0, false, true);
    issues.check_range(p + "mass_kg", j.mass_kg, 0.0, 1e4, false, true);
    issues.check_range(p + "com_distance_m", j.com_distance_m, 0.0, 10.0, true, true);
    issues.check_range(p + "inertia_kg_m2", j.inertia_kg_m2, 0.0, 1e4, true, true);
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
  for (int i = n - 1; i >= 0; --i) {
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
  if (n != kJoints && !parameters.measured_modes.empty()) {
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
}

RobotModel::RobotModel(RobotParameters parameters) : parameters_(std::move(parameters)) {
  validate_robot_parameters(parameters_);
}

}  // namespace flextune
