// flextune modal [--robot ID] [--joint J] [--pose DEG,...] [--from DEG] [--to DEG] [--step DEG]
// Natural frequencies of eq. 4 (one per joint) against one joint's angle,
// q2 by default, the others at --pose; then beside the paper's Table 1.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "flextune/arm_model.hpp"

#include "commands.hpp"
#include "flextune/api/robot_directory.hpp"
#include "flextune/errors.hpp"
#include "flextune/modal.hpp"
#include "preset_paths.hpp"

namespace flextune::cli {
namespace {

struct ModalOptions {
  std::string robot = "scara-s600";
  std::string robots_dir;
  double from_deg = -150;
  double to_deg = 150;
  double step_deg = 15;
  int joint = 0;                 ///< the swept joint, from 1; 0: joint 2 (joint 1 on a one-joint arm)
  std::vector<double> pose_deg;  ///< the other joints' angles (deg); empty: all 0
};

int run(const ModalOptions& o) {
  IssueCollector issues;
  issues.check_range("--from", o.from_deg, -360, 360);
  issues.check_range("--to", o.to_deg, -360, 360);
  issues.check_range("--step", o.step_deg, 0.0, 360, false, true);
  if (std::isfinite(o.from_deg) && std::isfinite(o.to_deg) && o.to_deg < o.from_deg) {
    issues.add("--to", o.to_deg, "must be >= --from = " + format_number(o.from_deg));
  }
  issues.throw_if_any();
  const auto resolve = api::robots_from_directory(o.robots_dir.empty() ? robots_directory() : std::filesystem::path(o.robots_dir));
  const RobotModel robot(resolve(o.robot));
  const int joints = robot.joint_count();
  const int swept = o.joint > 0 ? o.joint : std::min(2, joints);
  issues.check_range("--joint", swept, 1, joints);
  if (!o.pose_deg.empty() && issues.check_size("--pose", static_cast<long>(o.pose_deg.size()), joints)) {
    for (size_t j = 0; j < o.pose_deg.size(); ++j) {
      issues.check_range("--pose[" + std::to_string(j) + "]", o.pose_deg[j], -360, 360);
    }
  }
  issues.throw_if_any();
  const std::shared_ptr<const ArmModel> arm = make_arm(robot.parameters());
  JointVector pose_rad = JointVector::Zero(joints);
  for (size_t j = 0; j < o.pose_deg.size(); ++j) pose_rad(static_cast<Eigen::Index>(j)) = o.pose_deg[j] * kDegToRad;
  const auto modes_at = [&](double angle_rad) {
    JointVector q = pose_rad;
    q(swept - 1) = angle_rad;
    return locked_motor_modes(*arm, robot.stiffness(), q);
  };

  const std::string angle = "q" + std::to_string(swept);
  std::cout << "Natural frequencies of " << robot.parameters().name
            << " with the motors locked (eq. 4: det(K - A(q) w^2) = 0"
            << (arm->spatial() ? ", K with gravity's stiffness dg/dq at the pose" : "")
            << "), against " << angle;
  if (joints > 1) std::cout << ", the other joints at " << (o.pose_deg.empty() ? "0" : "--pose");
  std::cout << "\n\n";
  std::printf("%10s", (angle + " (deg)").c_str());
  for (int m = 0; m < joints; ++m) std::printf(" %12s", ("f" + std::to_string(m + 1) + " (Hz)").c_str());
  std::printf("\n");
  const long steps = std::lround(std::floor((o.to_deg - o.from_deg) / o.step_deg + 1e-9));
  for (long i = 0; i <= steps; ++i) {
    const double q = o.from_deg + static_cast<double>(i) * o.step_deg;
    const ArmModes m = modes_at(q * kDegToRad);
    std::printf("%10.1f", q);
    for (int f = 0; f < joints; ++f) std::printf(" %12.2f", m.frequencies_Hz(f));
    std::printf("\n");
  }

  // Measured modes are given against q2 on two joints only (robot files refuse them otherwise).
  const auto& measured = robot.parameters().measured_modes;
  if (measured.empty()) return 0;
  const InertialConstants inertia = inertial_constants(robot.parameters());
  std::cout << "\nBeside the measured modes (paper Table 1):\n\n";
  std::printf("%10s %14s %14s %12s %12s %10s %10s\n", "q2 (deg)", "measured f1", "measured f2", "model f1",
              "model f2", "diff f1", "diff f2");
  for (const auto& mode : measured) {
    const ModalResult m = natural_frequencies(inertia, robot.stiffness(), mode.q2_rad);
    std::printf("%10.1f %11.2f Hz %11.2f Hz %9.2f Hz %9.2f Hz %9.1f%% %9.1f%%\n", mode.q2_rad / kDegToRad,
                mode.frequencies_Hz[0], mode.frequencies_Hz[1], m.frequencies_Hz[0], m.frequencies_Hz[1],
                100 * (m.frequencies_Hz[0] / mode.frequencies_Hz[0] - 1),
                100 * (m.frequencies_Hz[1] / mode.frequencies_Hz[1] - 1));
  }
  // The damping ratios the robot's joint damping implies, per joint with its
  // own diagonal inertia (the paper's relation c = 2 zeta sqrt(k a)), at the
  // configuration where the ratios were measured.
  for (const auto& mode : measured) {
    if (std::isnan(mode.damping_ratios[0])) continue;
    const Mat2 a = mass_matrix(inertia, mode.q2_rad);
    std::cout << "\nDamping at q2 = " << format_number(mode.q2_rad / kDegToRad)
              << " deg: measured modal ratios " << format_number(mode.damping_ratios[0]) << ", "
              << format_number(mode.damping_ratios[1]) << "; implied by the joint damping, xi / (2 sqrt(k a_ii)): ";
    for (int j = 0; j < 2; ++j) {
      const double zeta = robot.damping()(j) / (2 * std::sqrt(robot.stiffness()(j) * a(j, j)));
      std::cout << format_number(std::round(zeta * 1e4) / 1e4) << (j == 0 ? ", " : "\n");
    }
  }
  return 0;
}

}  // namespace

Command add_modal_command(CLI::App& app) {
  auto options = std::make_shared<ModalOptions>();
  CLI::App* sub = app.add_subcommand("modal", "Natural frequencies against a joint's angle, beside the paper's Table 1");
  sub->add_option("--robot", options->robot, "Robot id (a file <id>.json in the robots folder)");
  sub->add_option("--robots", options->robots_dir, "Folder of robot files (default: presets/robots)");
  sub->add_option("--joint", options->joint, "The swept joint, from 1 (default 2, the elbow; 1 on a one-joint arm)");
  sub->add_option("--pose", options->pose_deg, "Every joint's angle (deg), comma separated; the swept one is replaced")
      ->delimiter(',');
  sub->add_option("--from", options->from_deg, "First angle of the swept joint (deg)");
  sub->add_option("--to", options->to_deg, "Last angle (deg)");
  sub->add_option("--step", options->step_deg, "Step (deg)");
  return [options] { return run(*options); };
}

}  // namespace flextune::cli
