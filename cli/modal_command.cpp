// flextune modal [--robot ID] [--from DEG] [--to DEG] [--step DEG]
// Natural frequencies of eq. 4 against q2, then beside the paper's Table 1.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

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
  const InertialConstants inertia = inertial_constants(robot.parameters());

  std::cout << "Natural frequencies of " << robot.parameters().name
            << " with the motors locked (eq. 4: det(K - A(q2) w^2) = 0)\n\n";
  std::printf("%10s %12s %12s\n", "q2 (deg)", "f1 (Hz)", "f2 (Hz)");
  const long steps = std::lround(std::floor((o.to_deg - o.from_deg) / o.step_deg + 1e-9));
  for (long i = 0; i <= steps; ++i) {
    const double q2 = o.from_deg + static_cast<double>(i) * o.step_deg;
    const ModalResult m = natural_frequencies(inertia, robot.stiffness(), q2 * kDegToRad);
    std::printf("%10.1f %12.2f %12.2f\n", q2, m.frequencies_Hz[0], m.frequencies_Hz[1]);
  }

  const auto& measured = robot.parameters().measured_modes;
  if (measured.empty()) return 0;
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
  CLI::App* sub = app.add_subcommand("modal", "Natural frequencies against q2, beside the paper's Table 1");
  sub->add_option("--robot", options->robot, "Robot id (a file <id>.json in the robots folder)");
  sub->add_option("--robots", options->robots_dir, "Folder of robot files (default: presets/robots)");
  sub->add_option("--from", options->from_deg, "First q2 (deg)");
  sub->add_option("--to", options->to_deg, "Last q2 (deg)");
  sub->add_option("--step", options->step_deg, "Step in q2 (deg)");
  return [options] { return run(*options); };
}

}  // namespace flextune::cli
