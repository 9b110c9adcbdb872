#include "flextune/scenario.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "flextune/errors.hpp"
#include "flextune/gains.hpp"
#include "flextune/law_registry.hpp"

namespace flextune {
namespace {

void check_notch(IssueCollector& issues, const std::string& path, const NotchSettings& n, const ControlTiming& timing,
                 int joints) {
  if (!issues.check_size(path + ".frequency_Hz", n.frequency_Hz.size(), joints)) return;
  for (int j = 0; j < joints; ++j) {
    const std::string field = path + ".frequency_Hz[" + std::to_string(j) + "]";
    issues.check_range(field, n.frequency_Hz(j), 0.0, 1e4);
    // The bilinear transform maps the Nyquist frequency to infinity.
    if (timing.mode == TimingMode::sampled && std::isfinite(timing.rate_Hz) && n.frequency_Hz(j) >= timing.rate_Hz / 2) {
      issues.add(field, n.frequency_Hz(j), "must be below half the control rate, " + format_number(timing.rate_Hz / 2) + " Hz");
    }
  }
  if (n.frequency_Hz.maxCoeff() > 0) {
    issues.check_range(path + ".depth_dB", n.depth_dB, -60.0, 0.0, true, false);
    issues.check_range(path + ".width", n.width, 0.0, 2.0, false, true);
  }
}

void check_law_parameters(IssueCollector& issues, const std::string& path, const LawSettings& law, TimingMode mode) {
  const auto specs = law_descriptor(law.kind).parameters;
  for (const auto& given : law.parameters) {
    const std::string& name = given.first;
    const double value = given.second;
    const std::string field = path + ".parameters." + name;
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const auto& p) { return p.name == name; });
    if (spec == specs.end()) {
      std::string known;
      for (const auto& p : specs) known += (known.empty() ? "" : ", ") + std::string(p.name);
      issues.add(field, value,
                 std::string("is not a parameter of ") + law_name(law.kind) +
                     (known.empty() ? " (it has none)" : "; it has: " + known));
      continue;
    }
    issues.check_range(field, value, spec->min, spec->max);
    if (spec->noise && value != 0 && mode != TimingMode::sampled) {
      issues.add(field, value, "must be 0 with continuous timing (noise needs timing.mode = sampled)");
    }
  }
}

void check_errors(IssueCollector& issues, const std::string& p, const ModelErrorPercent& e) {
  using L = ScenarioLimits;
  issues.check_range(p + ".inertia", e.inertia, L::kMinErrorPercent, L::kMaxErrorPercent);
  issues.check_range(p + ".stiffness", e.stiffness, L::kMinErrorPercent, L::kMaxErrorPercent);
  issues.check_range(p + ".damping", e.damping, L::kMinErrorPercent, L::kMaxErrorPercent);
  issues.check_range(p + ".friction", e.friction, L::kMinErrorPercent, L::kMaxErrorPercent);
}

/// Start and goal: one angle per joint (rad), or the tip's (x, y) (m) for a
/// Cartesian move, which inverse kinematics solves for two links only, by
/// the closed forms (`closed_forms`: two joints of the robot file's own links).
void check_move_points(IssueCollector& issues, const MoveSettings& move, int joints, bool closed_forms,
                       const std::string& arm) {
  int points = joints;
  if (move.space == MoveSpace::cartesian) {
    points = 2;
    if (!closed_forms) {
      issues.add("move.space", "cartesian",
                 "needs a two-link arm (inverse kinematics is the two-link closed form); " + arm +
                     ": give the move in joint space");
    }
  }
  const std::string what = move.space == MoveSpace::cartesian ? "tip coordinate, x and y" : "joint";
  if (issues.check_size("move.start", move.start.size(), points, what)) {
    for (int i = 0; i < points; ++i) {
      if (!std::isfinite(move.start(i))) issues.add(index_field("move.start", i), move.start(i), "must be a finite number");
    }
  }
  if (issues.check_size("move.goal", move.goal.size(), points, what)) {
    for (int i = 0; i < points; ++i) {
      if (!std::isfinite(move.goal(i))) issues.add(index_field("move.goal", i), move.goal(i), "must be a finite number");
    }
  }
  if (issues.check_size("move.max_velocity_rad_per_s", move.max_velocity_rad_per_s.size(), joints)) {
    for (int i = 0; i < joints; ++i) {
      issues.check_non_negative(index_field("move.max_velocity_rad_per_s", i), move.max_velocity_rad_per_s(i));
    }
  }
  if (issues.check_size("move.max_acceleration_rad_per_s2", move.max_acceleration_rad_per_s2.size(), joints)) {
    for (int i = 0; i < joints; ++i) {
      issues.check_non_negative(index_field("move.max_acceleration_rad_per_s2", i), move.max_acceleration_rad_per_s2(i));
    }
  }
}

/// What is written for the paper's two links only (docs/model.md, "A robot
/// of any arm"): the Lc1 coupling variant of the two-link closed forms, and
/// eq. 10's a11 and c11 scanned along the move (the paper's gain rule). And
/// a shaper on both modes needs a second mode.
void check_two_link_only_settings(IssueCollector& issues, const std::string& p, const LawSettings& law, int joints,
                                  const std::string& robot_arm) {
  const std::string arm = "is written for two links; " + robot_arm;
  if (law.input_shaper.kind != ShaperKind::none && law.input_shaper.modes == ShaperModes::both && joints < 2) {
    issues.add(p + ".input_shaper.modes", "both", "needs two modes; this robot has 1 joint (one mode): use first");
  }
  if (law.model_coupling_com_distance_m > 0) {
    issues.add(p + ".model_coupling_com_distance_m", law.model_coupling_com_distance_m,
               "must be 0: the coupling variant " + arm);
  }
}

}  // namespace

namespace {
std::atomic<long> validations{0};
}  // namespace

long scenario_validations() { return validations.load(std::memory_order_relaxed); }

ValidatedScenario::ValidatedScenario(Scenario scenario) : scenario_(std::move(scenario)) { validate_scenario(scenario_); }

ValidatedScenario ValidatedScenario::with_wall_clock_budget(double budget_s) const {
  IssueCollector issues;
  issues.check_range("wall_clock_budget_s", budget_s, 0.0, ScenarioLimits::kMaxWallClockBudget_s);
  issues.throw_if_any();
  Scenario s = scenario_;
  s.wall_clock_budget_s = budget_s;
  return {std::move(s), Checked{}};
}

void check_law_index(const Scenario& s, size_t law_index, const std::string& field) {
  if (law_index >= s.laws.size()) {
    throw ValidationError(field, std::to_string(law_index),
                          "law index out of range (" + std::to_string(s.laws.size()) + " laws)");
  }
}

ValidatedScenario ValidatedScenario::with_only_law(size_t law_index) const {
  check_law_index(scenario_, law_index);
  Scenario s = scenario_;
  s.laws = {scenario_.laws[law_index]};
  return {std::move(s), Checked{}};
}

ValidatedScenario ValidatedScenario::with_law_tr5(size_t law_index, double tr5_s) const {
  check_law_index(scenario_, law_index);
  IssueCollector issues;
  issues.check_range("laws[" + std::to_string(law_index) + "].tr5_s", tr5_s, ScenarioLimits::kMinTr5_s,
                     ScenarioLimits::kMaxTr5_s);
  issues.throw_if_any();
  Scenario s = scenario_;
  s.laws[law_index].tr5_s = tr5_s;
  s.laws[law_index].gains.reset();
  return {std::move(s), Checked{}};
}

void validate_scenario(const Scenario& s) {
  validations.fetch_add(1, std::memory_order_relaxed);
  using L = ScenarioLimits;
  IssueCollector issues;
  try {
    validate_robot_parameters(s.robot, "robot");
  } catch (const ValidationError& e) {
    for (const auto& issue : e.issues()) issues.add(issue.field, issue.value, issue.limit);
  }
  // Every per-joint setting below has one entry per joint of the robot;
  // without a valid joint count there is nothing to size them by.
  const int n = static_cast<int>(s.robot.joints.size());
  if (n < 1 || n > kMaxJoints) issues.throw_if_any();
  check_plant_settings(issues, s.plant, n);

  issues.check_range("duration_s", s.duration_s, 0.0, L::kMaxDuration_s, false, true);
  // The two-link closed forms: two joints of the robot file's own links (not a URDF's).
  const bool closed_forms = n == kJoints && !s.robot.urdf;
  const std::string arm = s.robot.urdf ? "this robot's links are its URDF's (" + s.robot.urdf->file + ")"
                                       : "this robot has " + std::to_string(n) + " joints";
  check_move_points(issues, s.move, n, closed_forms, arm);
  if (std::isfinite(s.duration_s)) {
    issues.check_range("move.start_time_s", s.move.start_time_s, 0.0, s.duration_s, true, false);
  }
  issues.check_range("move.duration_s", s.move.duration_s, 0.0, L::kMaxDuration_s);

  if (s.timing.mode == TimingMode::sampled) {
    issues.check_range("timing.rate_Hz", s.timing.rate_Hz, L::kMinRate_Hz, L::kMaxRate_Hz);
    if (std::isfinite(s.timing.rate_Hz) && std::isfinite(s.duration_s) &&
        s.duration_s * s.timing.rate_Hz > 2e7) {
      issues.add("timing.rate_Hz", s.timing.rate_Hz,
                 "duration_s * rate_Hz must be <= 2e7 control ticks (duration_s = " + format_number(s.duration_s) + ")");
    }
  }
  if (s.timing.delay_samples < 0 || s.timing.delay_samples > L::kMaxDelaySamples) {
    issues.add("timing.delay_samples", std::to_string(s.timing.delay_samples),
               "must be in [0, " + std::to_string(L::kMaxDelaySamples) + "]");
  }
  if (s.timing.mode == TimingMode::continuous && s.timing.delay_samples != 0) {
    issues.add("timing.delay_samples", std::to_string(s.timing.delay_samples),
               "must be 0 with continuous timing (a delay is counted in samples)");
  }
  issues.check_range("measurement.encoder_resolution_rad", s.measurement.encoder_resolution_rad, 0.0, 0.1);
  if (s.measurement.velocity == VelocityMeasurement::backward_difference && s.timing.mode != TimingMode::sampled) {
    issues.add("measurement.velocity", "backward_difference", "needs timing.mode = sampled");
  }
  if (s.measurement.encoder_resolution_rad > 0 && s.timing.mode == TimingMode::continuous) {
    issues.add("measurement.encoder_resolution_rad", s.measurement.encoder_resolution_rad,
               "must be 0 with continuous timing (quantisation makes the right-hand side discontinuous)");
  }
  check_errors(issues, "model_error_percent", s.model_error);

  if (s.laws.empty() || s.laws.size() > L::kMaxLaws) {
    issues.add("laws", std::to_string(s.laws.size()) + " laws", "must hold 1 to " + std::to_string(L::kMaxLaws) + " laws");
  }
  for (size_t i = 0; i < s.laws.size() && i < L::kMaxLaws; ++i) {
    const auto& law = s.laws[i];
    const std::string p = "laws[" + std::to_string(i) + "]";
    if (!law.tr5_s && !law.gains) issues.add(p, law_name(law.kind), "needs tr5_s or gains");
    if (law.tr5_s) issues.check_range(p + ".tr5_s", *law.tr5_s, L::kMinTr5_s, L::kMaxTr5_s);
    if (law.gains && issues.check_size(p + ".gains.kp", law.gains->kp.size(), n) &&
        issues.check_size(p + ".gains.kd", law.gains->kd.size(), n)) {
      for (int j = 0; j < n; ++j) {
        issues.check_range(index_field(p + ".gains.kp", j), law.gains->kp(j), 0.0, 1e12, false, true);
        issues.check_range(index_field(p + ".gains.kd", j), law.gains->kd(j), 0.0, 1e9);
      }
    }
    if (!closed_forms) check_two_link_only_settings(issues, p, law, n, arm);
    if (law.a11_kg_m2) issues.check_range(p + ".a11_kg_m2", *law.a11_kg_m2, 0.0, 1e6, false, true);
    if (law.c11_N_m_s) issues.check_range(p + ".c11_N_m_s", *law.c11_N_m_s, 0.0, 1e6);
    if (law.model_error) check_errors(issues, p + ".model_error_percent", *law.model_error);
    if (law.mbc_deflection_rate == MbcDeflectionRate::previous_torque && s.timing.mode == TimingMode::continuous) {
      issues.add(p + ".mbc_deflection_rate", "previous_torque", "needs timing.mode = sampled");
    }
    issues.check_range(p + ".model_coupling_com_distance_m", law.model_coupling_com_distance_m, 0.0, 10.0);
    check_law_parameters(issues, p, law, s.timing.mode);
    check_notch(issues, p + ".notch", law.notch, s.timing, n);
    issues.check_range(p + ".input_shaper.vibration_tolerance", law.input_shaper.vibration_tolerance, 0.0, 0.2, false,
                       true);
    if (law.kind == LawKind::flatness && law.input_shaper.kind != ShaperKind::none &&
        law.input_shaper.pose == ShaperPose::scheduled) {
      issues.add(p + ".input_shaper.pose", "scheduled",
                 "not with the flatness law, which needs the reference's jerk and snap; use start or goal");
    }
  }
  issues.check_range("precision_band_m", s.precision_band_m, 0.0, 1.0, false, true);
  issues.check_range("output_period_s", s.output_period_s, L::kMinOutputPeriod_s, 1.0);
  if (std::isfinite(s.output_period_s) && std::isfinite(s.duration_s) && s.output_period_s > 0 &&
      s.duration_s / s.output_period_s > L::kMaxSamples) {
    issues.add("output_period_s", s.output_period_s,
               "gives more than " + format_number(L::kMaxSamples) + " samples over duration_s = " +
                   format_number(s.duration_s));
  }
  issues.check_range("divergence_tip_error_m", s.divergence_tip_error_m, 0.0, 10.0, false, true);
  issues.check_range("wall_clock_budget_s", s.wall_clock_budget_s, 0.0, L::kMaxWallClockBudget_s);
  issues.check_range("integrator.relative_tolerance", s.integrator.relative_tolerance, 1e-14, 1e-2);
  issues.check_range("integrator.absolute_tolerance", s.integrator.absolute_tolerance, 1e-16, 1e-2);
  issues.check_range("integrator.max_step_s", s.integrator.max_step_s, 0.0, 1.0);
  if (s.integrator.substeps_per_tick < 0 || s.integrator.substeps_per_tick > L::kMaxSubstepsPerTick) {
    issues.add("integrator.substeps_per_tick", std::to_string(s.integrator.substeps_per_tick),
               "must be in [0, " + std::to_string(L::kMaxSubstepsPerTick) + "] (0: from the plant's stiffness)");
  }
  if (s.integrator.method == IntegrationMethod::fixed_step && s.timing.mode != TimingMode::sampled) {
    issues.add("integrator.method", "fixed_step",
               "needs timing.mode = sampled (continuous control has no tick for the fixed step to align with)");
  }
  if (s.integrator.max_steps < 1 || s.integrator.max_steps > 100'000'000) {
    issues.add("integrator.max_steps", std::to_string(s.integrator.max_steps), "must be in [1, 100000000]");
  }
  issues.throw_if_any();
}

PointToPointMove resolve_move(const Scenario& s, const RobotModel& robot) {
  JointVector start = s.move.start, goal = s.move.goal;
  if (s.move.space == MoveSpace::cartesian) {
    IssueCollector issues;
    auto solve = [&](const Vec2& tip, const char* field) {
      const auto ik = inverse_kinematics(robot.lengths_m(), tip, s.move.elbow);
      if (!ik.reachable) {
        issues.add(std::string("move.") + field,
                   "(" + format_number(tip(0)) + ", " + format_number(tip(1)) + ") m at distance " +
                       format_number(ik.distance_m) + " m",
                   "out of reach: the distance from the base must be in [" + format_number(ik.min_reach_m) + ", " +
                       format_number(ik.max_reach_m) + "] m");
      }
      return ik.q_rad;
    };
    start = solve(s.move.start, "start");
    goal = solve(s.move.goal, "goal");
    issues.throw_if_any();
    // Both angles come back in (-pi, pi]: take the goal's q1 within pi of the
    // start's, so a move across q1 = +-pi does not turn the base the long way.
    goal(0) = start(0) + std::remainder(goal(0) - start(0), 2 * kPi);
  }
  JointVector vmax = robot.max_velocity(), amax = robot.max_acceleration();
  for (int i = 0; i < robot.joint_count(); ++i) {
    if (s.move.max_velocity_rad_per_s(i) > 0) vmax(i) = s.move.max_velocity_rad_per_s(i);
    if (s.move.max_acceleration_rad_per_s2(i) > 0) amax(i) = s.move.max_acceleration_rad_per_s2(i);
  }
  return PointToPointMove(start, goal, vmax, amax, s.move.start_time_s, s.move.duration_s, s.move.profile);
}

ModelErrorPercent resolve_model_error(const Scenario& s, const LawSettings& law) {
  return law.model_error ? *law.model_error : s.model_error;
}

Gains resolve_gains(const LawSettings& law, const ControllerModel& model, const PointToPointMove& move,
                    const std::string& field) {
  if (law.gains) return *law.gains;
  const double tr5 = law.tr5_s.value_or(0.0);
  const int joints = model.joint_count();
  if (law_descriptor(law.kind).gain_rule == GainRule::computed_torque) return computed_torque_gains(tr5, joints);
  // The paper's rule on its arm (joint 1's a11 and c11 for both joints), and
  // when both are given; else each joint's own a_ii and c_ii along the move.
  // A given a11 or c11 stands for every joint's.
  JointFeedforwardInputs in{JointVector::Zero(joints), JointVector::Zero(joints)};
  const bool paper_arm = dynamic_cast<const TwoLinkPlanarArm*>(model.arm.get()) != nullptr;
  if (law.a11_kg_m2 && law.c11_N_m_s) {
    // nothing to scan
  } else if (paper_arm) {
    const FeedforwardGainInputs scanned = feedforward_gain_inputs(model.two_link_inertia(), move);
    in.a_kg_m2.setConstant(scanned.a11_kg_m2);
    in.c_N_m_s.setConstant(scanned.c11_N_m_s);
  } else {
    in = joint_feedforward_inputs(*model.arm, move);
  }
  if (law.a11_kg_m2) in.a_kg_m2.setConstant(*law.a11_kg_m2);
  if (law.c11_N_m_s) in.c_N_m_s.setConstant(*law.c11_N_m_s);
  const Gains gains = feedforward_gains(tr5, in, 1.0);
  // eq. 10 gives Kd = 2 a_ii wd - c_ii < 0 for tr5 > 10 a_ii / c_ii: refuse
  // rather than run a PD with a negative derivative gain.
  for (int i = 0; i < joints; ++i) {
    if (gains.kd(i) >= 0) continue;
    const std::string on_joint = paper_arm ? "" : " on joint " + std::to_string(i + 1);
    const std::string ii = paper_arm ? "11" : std::to_string(i + 1) + std::to_string(i + 1);
    throw ValidationError(field + ".tr5_s", format_number(tr5),
                          "gives Kd = " + format_number(gains.kd(i)) + " < 0 by eq. 10" + on_joint + "; must be < 10 a" +
                              ii + " / c" + ii + " = " + format_number(10 * in.a_kg_m2(i) / in.c_N_m_s(i)) + " s");
  }
  return gains;
}

std::string law_label(const LawSettings& law) { return law.label.empty() ? law_name(law.kind) : law.label; }

std::vector<double> resolve_law_parameters(const LawSettings& law) {
  std::vector<double> values;
  for (const auto& spec : law_descriptor(law.kind).parameters) {
    const auto given = law.parameters.find(spec.name);
    values.push_back(given == law.parameters.end() ? spec.default_value : given->second);
  }
  return values;
}

}  // namespace flextune
