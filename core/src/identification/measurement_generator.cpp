#include "flextune/identification/measurement_generator.hpp"

#include <array>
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
    m.q1_circle.push_back(measure({q1, s.q2_fixed_rad + s.q2_drift_rad * i / (s.q1_points - 1)}));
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

namespace {

/// The settings of the logged signals both dynamic generators share.
template <class Settings>
void check_logging(IssueCollector& issues, const Settings& s) {
  for (int j = 0; j < kJoints; ++j) {
    issues.check_range("torque_constant_N_m_per_A[" + std::to_string(j) + "]", s.torque_constant_N_m_per_A(j), 0.0,
                       1e6, false, true);
  }
  issues.check_range("current_noise_A", s.current_noise_A, 0.0, 1e3);
  issues.check_range("encoder_resolution_rad", s.encoder_resolution_rad, 0.0, 0.1);
  issues.check_range("sample_period_s", s.sample_period_s, 1e-5, 0.1);
}

}  // namespace

DynamicMeasurements generate_dynamic(const DynamicGeneratorSettings& s) {
  validate_robot_parameters(s.robot, "robot");
  IssueCollector issues;
  check_logging(issues, s);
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
    const PointToPointMove move = resolve_move(scenario, model);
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

namespace {

/// q(t) = offset + sum_k amplitude_k (1 - cos(2 pi cycles_k t / T))^2 / 4
/// for t in [0, T], the offset outside: whole cycles, so the joint starts
/// and ends at rest where it began, with zero acceleration and jerk there
/// (the torque has no step above the filter's band but the Coulomb steps at
/// reversals). Each term swings by amplitude_k (rad).
struct CosineMove {
  struct Term {
    double amplitude_rad;
    int cycles;
  };
  double offset_rad = 0;
  std::vector<Term> terms;

  /// q, dq, ddq at t (rad, rad/s, rad/s^2) for a move of `duration_s`.
  [[nodiscard]] Vec3 at(double t, double duration_s) const {
    Vec3 out(offset_rad, 0, 0);
    if (t <= 0 || t >= duration_s) return out;
    for (const Term& k : terms) {
      const double w = 2 * kPi * k.cycles / duration_s, c = std::cos(w * t), sn = std::sin(w * t);
      out += k.amplitude_rad * Vec3((1 - c) * (1 - c) / 4, w * (1 - c) * sn / 2, w * w * (sn * sn + (1 - c) * c) / 2);
    }
    return out;
  }
};

struct PrescribedMotion {
  std::array<CosineMove, 2> joints;
  double duration_s;
  bool low_speed;
};

/// Rest logged before and after each move (s): the filter's edges then see a
/// joint at rest, as in a real log.
constexpr double kRest_s = 0.3;

}  // namespace

DynamicMeasurements generate_dynamic_rigid(const RigidDynamicGeneratorSettings& s) {
  IssueCollector issues;
  check_logging(issues, s);
  issues.check_range("low_speed_duration_s", s.low_speed_duration_s, 1.0, 1000.0);
  issues.check_range("fast_duration_s", s.fast_duration_s, 1.0, 1000.0);
  issues.throw_if_any();

  // Low speed: 2 cycles of 0.3 rad, peak speed 0.3 (2 pi 2 / T) 0.65
  // (0.31 rad/s for T = 8 s); reversals at a quarter and three quarters of T
  // at 0.3 (4 pi / T)^2 (0.74 rad/s^2) and at half T through a stop.
  // Fast: both joints, 1 to 3 cycles in T (up to about 2 rad/s, content
  // below 2 Hz: the central differences' bias on the inertia grows as
  // (2 pi f h)^2, docs/identification.md).
  const std::vector<PrescribedMotion> motions{
      {{CosineMove{0.7, {{0.3, 2}}}, CosineMove{0.5, {}}}, s.low_speed_duration_s, true},
      {{CosineMove{0.7, {}}, CosineMove{-0.2, {{0.3, 2}}}}, s.low_speed_duration_s, true},
      {{CosineMove{0.3, {{0.8, 1}, {0.3, 3}}}, CosineMove{0.4, {{-0.9, 2}, {0.25, 3}}}}, s.fast_duration_s, false},
      {{CosineMove{1.2, {{-0.7, 2}, {0.3, 3}}}, CosineMove{-0.5, {{0.8, 1}, {-0.3, 3}}}}, s.fast_duration_s, false},
  };
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  DynamicMeasurements out;
  out.torque_constant_N_m_per_A = s.torque_constant_N_m_per_A;
  for (size_t m = 0; m < motions.size(); ++m) {
    MotionRecord r;
    r.id = static_cast<int>(m);
    r.low_speed = motions[m].low_speed;
    const double duration = motions[m].duration_s;
    const auto samples = static_cast<size_t>(std::llround((duration + 2 * kRest_s) / s.sample_period_s)) + 1;
    for (size_t i = 0; i < samples; ++i) {
      const double t = static_cast<double>(i) * s.sample_period_s;
      Vec2 q, dq, ddq;
      for (int j = 0; j < kJoints; ++j) {
        const Vec3 x = motions[m].joints[static_cast<size_t>(j)].at(t - kRest_s, duration);
        q(j) = x(0);
        dq(j) = x(1);
        ddq(j) = x(2);
      }
      // min_speed 0: the true sign of the exact speed (a joint at rest has none).
      const Vec2 torque = rigid_model_torque(s.inertia, s.dry_friction_N_m, s.viscous_friction_N_m_s, q, dq, ddq, 0.0);
      Vec2 logged_q, current;
      for (int j = 0; j < kJoints; ++j) {
        const double res = s.encoder_resolution_rad;
        logged_q(j) = res > 0 ? std::round(q(j) / res) * res : q(j);
        current(j) = torque(j) / s.torque_constant_N_m_per_A(j) + s.current_noise_A * noise(rng);
      }
      r.t_s.push_back(t);
      r.q_rad.push_back(logged_q);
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
