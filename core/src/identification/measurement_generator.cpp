#include "flextune/identification/measurement_generator.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "flextune/errors.hpp"
#include "flextune/kinematics.hpp"
#include "flextune/modal.hpp"
#include "flextune/simulation.hpp"

namespace flextune::identification {
namespace {

/// One move of the dynamic log: joint-space start and goal, duration (0: at the limits).
struct MoveSpec {
  Vec2 start, goal;
  double duration_s;
  bool low_speed;
};

}  // namespace

GeometricMeasurements generate_geometric(const GeometricGeneratorSettings& s) {
  IssueCollector issues;
  issues.check_range("tracker_noise_m", s.tracker_noise_m, 0.0, 0.01);
  if (s.q1_points < 4) issues.add("q1_points", std::to_string(s.q1_points), "must be >= 4");
  if (s.q2_points < 4) issues.add("q2_points", std::to_string(s.q2_points), "must be >= 4");
  if (s.validation_points < 0 || s.validation_points > 10000) {
    issues.add("validation_points", std::to_string(s.validation_points), "must be in [0, 10000]");
  }
  issues.throw_if_any();
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(s.base_turn_rad, Vec3::UnitZ()) *
                                    Eigen::AngleAxisd(s.base_tilt_rad, Vec3::UnitX())).toRotationMatrix();
  const auto measure = [&](const Vec2& q) {
    const Vec2 xy = forward_kinematics(s.lengths_m, q);
    Vec3 p = s.base_origin_m + rotation * Vec3(xy(0), xy(1), s.tool_height_m);
    for (int i = 0; i < 3; ++i) p(i) += s.tracker_noise_m * noise(rng);
    return TrackerPoint{q, p};
  };
  GeometricMeasurements m;
  for (int i = 0; i < s.q1_points; ++i) {
    const double q1 = s.q1_from_rad + (s.q1_to_rad - s.q1_from_rad) * i / (s.q1_points - 1);
    m.q1_circle.push_back(measure({q1, s.q2_fixed_rad}));
  }
  for (int i = 0; i < s.q2_points; ++i) {
    const double q2 = s.q2_from_rad + (s.q2_to_rad - s.q2_from_rad) * i / (s.q2_points - 1);
    m.q2_circle.push_back(measure({s.q1_fixed_rad, q2}));
  }
  std::uniform_real_distribution<double> q1(-1.5, 1.5), q2(-2.0, 2.0);
  for (int i = 0; i < s.validation_points; ++i) {
    const Vec2 q(q1(rng), q2(rng));
    m.validation.push_back(measure(q));
  }
  return m;
}

DynamicMeasurements generate_dynamic(const DynamicGeneratorSettings& s) {
  validate_robot_parameters(s.robot, "robot");
  IssueCollector issues;
  for (int j = 0; j < kJoints; ++j) {
    issues.check_range("torque_constant_N_m_per_A[" + std::to_string(j) + "]", s.torque_constant_N_m_per_A(j), 0.0,
                       1e6, false, true);
  }
  issues.check_range("current_noise_A", s.current_noise_A, 0.0, 1e3);
  issues.check_range("encoder_resolution_rad", s.encoder_resolution_rad, 0.0, 0.1);
  issues.check_range("sample_period_s", s.sample_period_s, 1e-5, 0.1);
  issues.throw_if_any();

  const std::vector<MoveSpec> moves{
      {{0.3, 0.5}, {1.1, 0.5}, 4.0, true},   {{1.1, 0.5}, {0.3, 0.5}, 4.0, true},
      {{0.7, -0.6}, {0.7, 0.6}, 4.0, true},  {{0.7, 0.6}, {0.7, -0.6}, 4.0, true},
      {{0.2, 0.3}, {1.6, 0.3}, 0.0, false},  {{1.6, 0.3}, {0.2, 0.3}, 0.0, false},
      {{0.2, -1.2}, {1.4, 1.2}, 0.0, false}, {{1.4, 1.2}, {0.2, -1.2}, 0.0, false},
  };
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  DynamicMeasurements out;
  out.torque_constant_N_m_per_A = s.torque_constant_N_m_per_A;
  for (size_t i = 0; i < moves.size(); ++i) {
    Scenario scenario;
    scenario.name = "identification motion " + std::to_string(i);
    scenario.robot = s.robot;
    scenario.plant.motor_inertia_kg_m2 = Vec2::Zero();
    scenario.plant.dry_friction = true;
    scenario.move.space = MoveSpace::joint;
    scenario.move.start = moves[i].start;
    scenario.move.goal = moves[i].goal;
    scenario.move.start_time_s = 0.1;
    scenario.move.duration_s = moves[i].duration_s;
    scenario.timing.mode = TimingMode::continuous;
    scenario.output_period_s = s.sample_period_s;
    LawSettings law;
    law.kind = LawKind::feedforward_pd;
    law.gains = Gains{Vec2(4441, 4441), Vec2(184, 184)};  // the paper's Table 4 gains
    scenario.laws = {law};
    // The move's length is known only once resolved: simulate 0.3 s past its end.
    const RobotModel model(s.robot);
    const QuinticMove move = resolve_move(scenario, model);
    scenario.duration_s = 0.1 + move.duration_s() + 0.3;
    const LawResult run = simulate_law(scenario, 0);
    if (run.status != RunStatus::ok) {
      throw std::runtime_error("identification motion " + std::to_string(i) + " diverged: " + run.diverged_reason);
    }
    MotionRecord r;
    r.id = static_cast<int>(i);
    r.low_speed = moves[i].low_speed;
    for (const Sample& sample : run.series) {
      Vec2 q, current;
      for (int j = 0; j < kJoints; ++j) {
        const double res = s.encoder_resolution_rad;
        q(j) = res > 0 ? std::round(sample.q(j) / res) * res : sample.q(j);
        current(j) = sample.torque(j) / s.torque_constant_N_m_per_A(j) + s.current_noise_A * noise(rng);
      }
      r.t_s.push_back(sample.t_s);
      r.q_rad.push_back(q);
      r.current_A.push_back(current);
    }
    out.motions.push_back(std::move(r));
  }
  return out;
}

std::vector<MeasuredModes> generate_modal(const ModalGeneratorSettings& s) {
  const RobotModel robot(s.robot);
  IssueCollector issues;
  issues.check_range("frequency_noise_Hz", s.frequency_noise_Hz, 0.0, 100.0);
  if (s.q2_rad.empty()) issues.add("q2_rad", "0 configurations", "needs at least one");
  issues.throw_if_any();
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const InertialConstants inertia = inertial_constants(robot.parameters());
  std::vector<MeasuredModes> rows;
  for (size_t i = 0; i < s.q2_rad.size(); ++i) {
    const ModalResult m = natural_frequencies(inertia, robot.stiffness(), s.q2_rad[i]);
    MeasuredModes row;
    row.q2_rad = s.q2_rad[i];
    for (size_t k = 0; k < 2; ++k) row.frequencies_Hz[k] = m.frequencies_Hz[k] + s.frequency_noise_Hz * noise(rng);
    row.damping_ratios = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    if (i == 0) {
      const Mat2 a = mass_matrix(inertia, s.q2_rad[i]);
      for (int j = 0; j < kJoints; ++j) {
        row.damping_ratios[static_cast<size_t>(j)] =
            robot.damping()(j) / (2 * std::sqrt(robot.stiffness()(j) * a(j, j)));
      }
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace flextune::identification
