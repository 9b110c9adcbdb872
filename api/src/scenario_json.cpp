#include "flextune/api/scenario_json.hpp"

#include <optional>

#include "flextune/api/document.hpp"
#include "flextune/api/enum_names.hpp"
#include "flextune/api/keys.hpp"
#include "flextune/api/robot_json.hpp"
#include "json_reader.hpp"
#include "flextune/api/json_writer.hpp"
#include "robot_reader.hpp"

namespace flextune::api {
namespace {

using detail::IssueList;
using detail::json;
using detail::ObjectReader;
using detail::Presence;

void read_robot_member(const ObjectReader& root, const RobotResolver& resolve, RobotParameters& out) {
  const json* robot = root.find("robot", Presence::required);
  if (robot == nullptr) return;
  IssueList& issues = root.issues();
  if (robot->is_object()) {
    detail::read_robot(issues, *robot, "robot", out);
  } else if (robot->is_string()) {
    const auto id = robot->get<std::string>();
    if (!resolve) {
      issues.add("robot", detail::json_text(*robot), "robot ids cannot be resolved here; give an inline robot object");
      return;
    }
    try {
      out = resolve(id);
    } catch (const ValidationError& e) {
      for (const auto& issue : e.issues()) issues.add(issue.field, issue.value, issue.limit);
    }
  } else {
    issues.add("robot", detail::json_text(*robot), "must be a string (a robot id) or an object (a robot)");
  }
}

void read_model_error(const ObjectReader& r, ModelErrorPercent& e) {
  r.read("inertia", e.inertia);
  r.read("stiffness", e.stiffness);
  r.read("damping", e.damping);
  r.read("friction", e.friction);
}

/// laws[i].parameters: an object of numbers; names and ranges are checked by
/// validate_scenario against the law's registry entry.
void read_law_parameters(const ObjectReader& r, LawSettings& law) {
  const json* parameters = r.find("parameters");
  if (parameters == nullptr) return;
  const std::string path = r.field("parameters");
  if (!parameters->is_object()) {
    r.issues().add(path, detail::json_text(*parameters), "must be an object of numbers, by parameter name");
    return;
  }
  for (const auto& [name, value] : parameters->items()) {
    double number = 0;
    if (detail::read_number(r.issues(), value, detail::child_path(path, name), number)) law.parameters[name] = number;
  }
}

/// `joints`: the scenario's robot's joint count, which sizes every per-joint array.
void read_law(const ObjectReader& r, int joints, LawSettings& law) {
  r.read_enum("law", kLawKindNames, law.kind, Presence::required);
  r.read("label", law.label);
  r.read("tr5_s", law.tr5_s);
  if (const ObjectReader gains = r.object("gains", kGainsKeys); gains.valid()) {
    Gains g;
    const bool kp = gains.read("kp", g.kp, joints, Presence::required);
    const bool kd = gains.read("kd", g.kd, joints, Presence::required);
    if (kp && kd) law.gains = g;
  }
  r.read("a11_kg_m2", law.a11_kg_m2);
  r.read("c11_N_m_s", law.c11_N_m_s);
  if (const ObjectReader error = r.object("model_error_percent", kModelErrorKeys); error.valid()) {
    ModelErrorPercent e;  // a partial object leaves the other errors at 0, not at the scenario's
    read_model_error(error, e);
    law.model_error = e;
  }
  r.read("model_coupling_com_distance_m", law.model_coupling_com_distance_m);
  r.read_enum("mbc_deflection_rate", kMbcDeflectionRateNames, law.mbc_deflection_rate);
  read_law_parameters(r, law);
  if (const ObjectReader notch = r.object("notch", kNotchKeys); notch.valid()) {
    notch.read("frequency_Hz", law.notch.frequency_Hz, joints, Presence::required);
    notch.read("depth_dB", law.notch.depth_dB);
    notch.read("width", law.notch.width);
  }
  if (const ObjectReader shaper = r.object("input_shaper", kInputShaperKeys); shaper.valid()) {
    shaper.read_enum("type", kShaperKindNames, law.input_shaper.kind, Presence::required);
    shaper.read_enum("modes", kShaperModesNames, law.input_shaper.modes);
    shaper.read("vibration_tolerance", law.input_shaper.vibration_tolerance);
    shaper.read_enum("pose", kShaperPoseNames, law.input_shaper.pose);
  }
  // Given but unreadable: already reported, so not "needs tr5_s or gains" too.
  if ((r.find("tr5_s") && !law.tr5_s) || (r.find("gains") && !law.gains)) r.issues().suppress_later(r.path());
}

void read_scenario(const ObjectReader& r, const RobotResolver& resolve, Scenario& s) {
  r.read("name", s.name);
  r.read("description", s.description);
  read_robot_member(r, resolve, s.robot);
  // Per-joint arrays take the robot's joint count; a robot already reported
  // as invalid sizes them as the paper's two.
  const int joints = s.robot.joints.empty() || s.robot.joints.size() > static_cast<std::size_t>(kMaxJoints)
                         ? kJoints
                         : static_cast<int>(s.robot.joints.size());
  s.plant.motor_inertia_kg_m2 = JointVector::Zero(joints);
  s.move.start = s.move.goal = JointVector::Zero(joints);
  s.move.max_velocity_rad_per_s = s.move.max_acceleration_rad_per_s2 = JointVector::Zero(joints);

  if (const ObjectReader plant = r.object("plant", kPlantKeys); plant.valid()) {
    plant.read("motor_inertia_kg_m2", s.plant.motor_inertia_kg_m2, joints);
    plant.read("dry_friction_velocity_scale_rad_per_s", s.plant.dry_friction_velocity_scale_rad_per_s);
    plant.read("dry_friction", s.plant.dry_friction);
  }
  if (const ObjectReader move = r.object("move", kMoveKeys, Presence::required); move.valid()) {
    move.read_enum("space", kMoveSpaceNames, s.move.space);
    // A Cartesian move gives the tip's x and y (m); a joint move one angle per joint (rad).
    const int points = s.move.space == MoveSpace::cartesian ? 2 : joints;
    move.read("start", s.move.start, points, Presence::required);
    move.read("goal", s.move.goal, points, Presence::required);
    move.read_enum("elbow", kElbowNames, s.move.elbow);
    move.read("start_time_s", s.move.start_time_s);
    move.read("duration_s", s.move.duration_s);
    move.read("max_velocity_rad_per_s", s.move.max_velocity_rad_per_s, joints);
    move.read("max_acceleration_rad_per_s2", s.move.max_acceleration_rad_per_s2, joints);
    move.read_enum("profile", kMoveProfileNames, s.move.profile);
  }
  r.read("duration_s", s.duration_s);
  if (const ObjectReader timing = r.object("timing", kTimingKeys); timing.valid()) {
    timing.read_enum("mode", kTimingModeNames, s.timing.mode);
    timing.read("rate_Hz", s.timing.rate_Hz);
    timing.read("delay_samples", s.timing.delay_samples);
  }
  if (const ObjectReader measurement = r.object("measurement", kMeasurementKeys); measurement.valid()) {
    measurement.read("encoder_resolution_rad", s.measurement.encoder_resolution_rad);
    measurement.read_enum("velocity", kVelocityMeasurementNames, s.measurement.velocity);
  }
  if (const ObjectReader error = r.object("model_error_percent", kModelErrorKeys); error.valid()) {
    read_model_error(error, s.model_error);
  }
  if (const json* laws = r.array("laws", Presence::required)) {
    for (std::size_t i = 0; i < laws->size(); ++i) {
      const ObjectReader law(r.issues(), &(*laws)[i], detail::index_path("laws", i), kLawKeys);
      LawSettings settings;
      settings.notch.frequency_Hz = JointVector::Zero(joints);
      if (law.valid()) read_law(law, joints, settings);
      s.laws.push_back(settings);
    }
  }
  r.read("precision_band_m", s.precision_band_m);
  r.read("output_period_s", s.output_period_s);
  r.read("divergence_tip_error_m", s.divergence_tip_error_m);
  r.read("wall_clock_budget_s", s.wall_clock_budget_s);
  if (const ObjectReader integrator = r.object("integrator", kIntegratorKeys); integrator.valid()) {
    integrator.read_enum("method", kIntegrationMethodNames, s.integrator.method);
    integrator.read("substeps_per_tick", s.integrator.substeps_per_tick);
    integrator.read("relative_tolerance", s.integrator.relative_tolerance);
    integrator.read("absolute_tolerance", s.integrator.absolute_tolerance);
    integrator.read("max_step_s", s.integrator.max_step_s);
    integrator.read("reinit_at_ticks", s.integrator.reinit_at_ticks);
    integrator.read("max_steps", s.integrator.max_steps);
  }
}

json model_error_json(const ModelErrorPercent& e) {
    return {{"inertia", number_or_null(e.inertia)},
          {"stiffness", number_or_null(e.stiffness)},
          {"damping", number_or_null(e.damping)},
          {"friction", number_or_null(e.friction)}};
}

}  // namespace

ValidatedScenario validated_scenario_from_json(const nlohmann::json& document, const RobotResolver& resolve) {
  check_document_limits(document);
  IssueList issues;
  Scenario s;
  const ObjectReader root(issues, &document, "", kScenarioKeys);
  if (!root.valid()) issues.throw_if_any();  // not an object: nothing more to say
  read_scenario(root, resolve, s);
  std::optional<ValidatedScenario> validated;
  try {
    validated.emplace(std::move(s));
  } catch (const ValidationError& e) {
    issues.add_unreported(e.issues());
  }
  // The move is checked only when everything else holds: resolve_move needs a
  // valid robot. It reports unreachable Cartesian points and durations
  // shorter than the limits allow, which validate_scenario does not see.
  if (issues.empty() && validated) {
    try {
      const RobotModel robot((*validated)->robot);
      (void)resolve_move(**validated, robot);
    } catch (const ValidationError& e) {
      issues.add_unreported(e.issues());
    }
  }
  issues.throw_if_any();
  if (!validated) throw ValidationError("(document)", "", "the scenario failed validation");  // issues always say why first
  return std::move(*validated);
}

Scenario scenario_from_json(const nlohmann::json& document, const RobotResolver& resolve) {
  return *validated_scenario_from_json(document, resolve);
}

json law_settings_to_json(const LawSettings& law) {
    json j;
  j["law"] = enum_to_name(kLawKindNames, law.kind);
  j["label"] = law.label;  // empty: the law's name is used
  if (law.tr5_s) j["tr5_s"] = number_or_null(*law.tr5_s);
  if (law.gains) j["gains"] = {{"kp", joint_json(law.gains->kp)}, {"kd", joint_json(law.gains->kd)}};
  if (law.a11_kg_m2) j["a11_kg_m2"] = number_or_null(*law.a11_kg_m2);
  if (law.c11_N_m_s) j["c11_N_m_s"] = number_or_null(*law.c11_N_m_s);
  if (law.model_error) j["model_error_percent"] = model_error_json(*law.model_error);
  j["model_coupling_com_distance_m"] = number_or_null(law.model_coupling_com_distance_m);
  j["mbc_deflection_rate"] = enum_to_name(kMbcDeflectionRateNames, law.mbc_deflection_rate);
  j["notch"] = {{"frequency_Hz", joint_json(law.notch.frequency_Hz)},
                {"depth_dB", number_or_null(law.notch.depth_dB)},
                {"width", number_or_null(law.notch.width)}};
  j["input_shaper"] = {{"type", enum_to_name(kShaperKindNames, law.input_shaper.kind)},
                       {"modes", enum_to_name(kShaperModesNames, law.input_shaper.modes)},
                       {"vibration_tolerance", number_or_null(law.input_shaper.vibration_tolerance)},
                       {"pose", enum_to_name(kShaperPoseNames, law.input_shaper.pose)}};
  if (!law.parameters.empty()) {
    json parameters = json::object();
    for (const auto& [name, value] : law.parameters) parameters[name] = number_or_null(value);
    j["parameters"] = parameters;
  }
  return j;
}

json scenario_to_json(const Scenario& s) {
      json j;
  j["name"] = s.name;
  j["description"] = s.description;
  j["robot"] = robot_to_json(s.robot);
  j["plant"] = {{"motor_inertia_kg_m2", joint_json(s.plant.motor_inertia_kg_m2)},
                {"dry_friction_velocity_scale_rad_per_s", number_or_null(s.plant.dry_friction_velocity_scale_rad_per_s)},
                {"dry_friction", s.plant.dry_friction}};
  j["move"] = {{"space", enum_to_name(kMoveSpaceNames, s.move.space)},
               {"start", joint_json(s.move.start)},
               {"goal", joint_json(s.move.goal)},
               {"elbow", enum_to_name(kElbowNames, s.move.elbow)},
               {"start_time_s", number_or_null(s.move.start_time_s)},
               {"duration_s", number_or_null(s.move.duration_s)},
               {"max_velocity_rad_per_s", joint_json(s.move.max_velocity_rad_per_s)},
               {"max_acceleration_rad_per_s2", joint_json(s.move.max_acceleration_rad_per_s2)},
               {"profile", enum_to_name(kMoveProfileNames, s.move.profile)}};
  j["duration_s"] = number_or_null(s.duration_s);
  j["timing"] = {{"mode", enum_to_name(kTimingModeNames, s.timing.mode)},
                 {"rate_Hz", number_or_null(s.timing.rate_Hz)},
                 {"delay_samples", s.timing.delay_samples}};
  j["measurement"] = {{"encoder_resolution_rad", number_or_null(s.measurement.encoder_resolution_rad)},
                      {"velocity", enum_to_name(kVelocityMeasurementNames, s.measurement.velocity)}};
  j["model_error_percent"] = model_error_json(s.model_error);
  j["laws"] = json::array();
  for (const auto& law : s.laws) j["laws"].push_back(law_settings_to_json(law));
  j["precision_band_m"] = number_or_null(s.precision_band_m);
  j["output_period_s"] = number_or_null(s.output_period_s);
  j["divergence_tip_error_m"] = number_or_null(s.divergence_tip_error_m);
  j["wall_clock_budget_s"] = number_or_null(s.wall_clock_budget_s);
  j["integrator"] = {{"method", enum_to_name(kIntegrationMethodNames, s.integrator.method)},
                     {"substeps_per_tick", s.integrator.substeps_per_tick},
                     {"relative_tolerance", number_or_null(s.integrator.relative_tolerance)},
                     {"absolute_tolerance", number_or_null(s.integrator.absolute_tolerance)},
                     {"max_step_s", number_or_null(s.integrator.max_step_s)},
                     {"reinit_at_ticks", s.integrator.reinit_at_ticks},
                     {"max_steps", s.integrator.max_steps}};
  return j;
}

}  // namespace flextune::api
