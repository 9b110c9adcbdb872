#include "flextune/api/robot_json.hpp"

#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <string_view>
#include <utility>

#include "degrees.hpp"
#include "flextune/api/document.hpp"
#include "flextune/api/keys.hpp"
#include "json_reader.hpp"
#include "flextune/api/json_writer.hpp"
#include "robot_reader.hpp"

namespace flextune::api {

bool is_valid_robot_id(const std::string& id) {
  if (id.empty() || id.size() > 64) return false;
  for (const char c : id) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
  }
  return true;
}

bool is_valid_urdf_file(const std::string& file) {
  constexpr std::string_view kExtension = ".urdf";
  if (file.size() <= kExtension.size() || file.size() > 200 || file.substr(file.size() - kExtension.size()) != kExtension) {
    return false;
  }
  const std::string stem = file.substr(0, file.size() - kExtension.size());
  bool name_started = false;  // no empty name: no leading '/', no "//", no trailing '/'
  for (const char c : stem) {
    if (c == '/') {
      if (!name_started) return false;
      name_started = false;
    } else if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-') {
      name_started = true;
    } else {
      return false;
    }
  }
  return name_started;
}

namespace detail {
namespace {

constexpr std::array<std::string_view, 4> kLinkKeys{"length_m", "mass_kg", "com_distance_m", "inertia_kg_m2"};

/// A joint's move limit, in rad (`si_key`, as the scenario's move and the
/// writer) or in the datasheet's degrees (`degree_key`, as the paper gives
/// them): exactly one of the two. Degrees are checked here, in degrees, up
/// to `max_deg` (below core's limit in rad, so core finds nothing more).
void read_limit(const ObjectReader& r, std::string_view si_key, std::string_view degree_key, double max_deg,
                double& out_rad) {
  const bool si = r.find(si_key) != nullptr, degrees = r.find(degree_key) != nullptr;
  if (si && degrees) {
    r.read(si_key, out_rad, Presence::required);
    r.issues().add(r.field(degree_key), json_text(*r.find(degree_key)),
                   "must be absent when " + std::string(si_key) + " is given (one unit per limit)");
    return;
  }
  if (!degrees) {
    r.read(si_key, out_rad, Presence::required);
    return;
  }
  double value_deg = 0;
  if (!r.read(degree_key, value_deg, Presence::required)) return;
  const std::size_t before = r.issues().issues().size();
  r.issues().check_range(r.field(degree_key), value_deg, 0.0, max_deg, false, true);
  if (r.issues().issues().size() != before) {
    r.issues().suppress_later(r.field(si_key));  // the same value, reported once
    return;
  }
  out_rad = degrees_to_radians(value_deg);
}

/// A joint's link parameters and drive; with a URDF (`from_urdf`) the drive only.
void read_joint(const ObjectReader& r, JointParameters& j, const UrdfLinks* from_urdf) {
  constexpr auto req = Presence::required;
  if (from_urdf != nullptr) {
    for (const std::string_view key : kLinkKeys) {
      if (const json* given = r.find(key)) {
        r.issues().add(r.field(key), json_text(*given), "must be absent: the links are the URDF's (" + from_urdf->file + ")");
      }
    }
  } else {
    r.read("length_m", j.length_m, req);
    r.read("mass_kg", j.mass_kg, req);
    r.read("com_distance_m", j.com_distance_m, req);
    r.read("inertia_kg_m2", j.inertia_kg_m2, req);
  }
  r.read("dry_friction_N_m", j.dry_friction_N_m, req);
  r.read("viscous_friction_N_m_s_per_rad", j.viscous_friction_N_m_s_per_rad, req);
  r.read("stiffness_N_m_per_rad", j.stiffness_N_m_per_rad, req);
  r.read("damping_N_m_s_per_rad", j.damping_N_m_s_per_rad, req);
  read_limit(r, "max_velocity_rad_per_s", "max_velocity_deg_per_s", 1e5, j.max_velocity_rad_per_s);
  read_limit(r, "max_acceleration_rad_per_s2", "max_acceleration_deg_per_s2", 1e7, j.max_acceleration_rad_per_s2);
}

void read_modes(const ObjectReader& r, MeasuredModes& m) {
  double q2_deg = 0;
  if (r.read("q2_deg", q2_deg, Presence::required)) m.q2_rad = degrees_to_radians(q2_deg);
  r.read("frequencies_Hz", m.frequencies_Hz, Presence::required);
  m.damping_ratios = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  r.read("damping_ratios", m.damping_ratios);
}

}  // namespace

void read_robot(IssueList& issues, const json& robot, const std::string& path, RobotParameters& out) {
  const ObjectReader r(issues, &robot, path, kRobotKeys);
  if (!r.valid()) return;
  if (r.read("id", out.id, Presence::required) && !is_valid_robot_id(out.id)) {
    issues.add(r.field("id"), json_text(r.find("id")->get<std::string>()), kRobotIdRule);
  }
  r.read("name", out.name, Presence::required);
  std::string source;
  r.read("source", source);  // accepted for provenance; RobotParameters does not keep it
  if (const json* urdf = r.find("urdf")) {
    const ObjectReader u(issues, urdf, r.field("urdf"), kUrdfKeys);
    if (u.valid()) {
      UrdfLinks links;
      if (u.read("file", links.file, Presence::required) && !is_valid_urdf_file(links.file)) {
        issues.add(u.field("file"), json_text(links.file), kUrdfFileRule);
      }
      u.read("base_link", links.base_link, Presence::required);
      u.read("tip_link", links.tip_link, Presence::required);
      out.urdf = std::move(links);
    }
  }

  if (const json* joints = r.find("joints", Presence::required)) {
    if (!joints->is_array() || joints->empty() || joints->size() > static_cast<std::size_t>(kMaxJoints)) {
      issues.add(r.field("joints"), json_text(*joints),
                 "must be an array of 1 to " + std::to_string(kMaxJoints) + " objects, one per joint from the base");
    } else {
      out.joints.resize(joints->size());
      for (std::size_t i = 0; i < out.joints.size(); ++i) {
        const ObjectReader joint(issues, &(*joints)[i], index_path(r.field("joints"), i), kJointKeys);
        if (joint.valid()) read_joint(joint, out.joints[i], out.urdf ? &*out.urdf : nullptr);
      }
    }
  }
  if (const json* modes = r.array("measured_modes")) {
    out.measured_modes.clear();
    for (std::size_t i = 0; i < modes->size(); ++i) {
      const ObjectReader mode(issues, &(*modes)[i], index_path(r.field("measured_modes"), i), kMeasuredModesKeys);
      MeasuredModes m;
      if (mode.valid()) read_modes(mode, m);
      out.measured_modes.push_back(m);
    }
  }
}

}  // namespace detail

RobotParameters robot_from_json(const nlohmann::json& robot, const std::string& field_prefix,
                                const UrdfFileReader& read_urdf) {
  check_document_limits(robot);
  detail::IssueList issues;
  RobotParameters parameters;
  detail::read_robot(issues, robot, field_prefix, parameters);
  if (parameters.urdf && is_valid_urdf_file(parameters.urdf->file)) {
    const std::string field = field_prefix + ".urdf.file";
    if (!read_urdf) {
      issues.add(field, detail::json_text(parameters.urdf->file),
                 "a robot given inline cannot name a URDF: put it in a robot file of the robots folder");
    } else {
      try {
        parameters.urdf->text = read_urdf(parameters.urdf->file);
      } catch (const std::exception& e) {
        issues.add(field, detail::json_text(parameters.urdf->file), std::string("cannot be read: ") + e.what());
      }
    }
  }
  if (parameters.urdf && parameters.urdf->text.empty()) issues.throw_if_any();  // its chain's checks need its text
  try {
    validate_robot_parameters(parameters, field_prefix);
  } catch (const ValidationError& e) {
    issues.add_unreported(e.issues());
  }
  issues.throw_if_any();
  return parameters;
}

nlohmann::json robot_summary_json(const std::string& id, const JointVector& lengths_m, bool spatial) {
  return {{"id", id}, {"lengths_m", joint_json(lengths_m)}, {"spatial", spatial}};
}

nlohmann::json robot_to_json(const RobotParameters& robot) {
    nlohmann::json j;
  j["id"] = robot.id;
  j["name"] = robot.name;
  if (robot.urdf) {
    j["urdf"] = {{"file", robot.urdf->file}, {"base_link", robot.urdf->base_link}, {"tip_link", robot.urdf->tip_link}};
  }
  j["joints"] = nlohmann::json::array();
  for (const auto& joint : robot.joints) {
    nlohmann::json links;  // the URDF's when it has one
    if (!robot.urdf) {
      links = {{"length_m", number_or_null(joint.length_m)},
               {"mass_kg", number_or_null(joint.mass_kg)},
               {"com_distance_m", number_or_null(joint.com_distance_m)},
               {"inertia_kg_m2", number_or_null(joint.inertia_kg_m2)}};
    }
    j["joints"].push_back({
        {"dry_friction_N_m", number_or_null(joint.dry_friction_N_m)},
        {"viscous_friction_N_m_s_per_rad", number_or_null(joint.viscous_friction_N_m_s_per_rad)},
        {"stiffness_N_m_per_rad", number_or_null(joint.stiffness_N_m_per_rad)},
        {"damping_N_m_s_per_rad", number_or_null(joint.damping_N_m_s_per_rad)},
        {"max_velocity_rad_per_s", number_or_null(joint.max_velocity_rad_per_s)},
        {"max_acceleration_rad_per_s2", number_or_null(joint.max_acceleration_rad_per_s2)},
    });
    if (!links.is_null()) j["joints"].back().update(links);
  }
  if (!robot.measured_modes.empty()) {
    j["measured_modes"] = nlohmann::json::array();
    for (const auto& mode : robot.measured_modes) {
      nlohmann::json m = {{"q2_deg", number_or_null(detail::radians_to_degrees(mode.q2_rad))},
                          {"frequencies_Hz", pair_json(mode.frequencies_Hz)}};
      // NaN marks "not measured" and round-trips as an absent key; a single
      // NaN of the pair cannot be written and becomes null.
      if (!(std::isnan(mode.damping_ratios[0]) && std::isnan(mode.damping_ratios[1]))) {
        m["damping_ratios"] = pair_json(mode.damping_ratios);
      }
      j["measured_modes"].push_back(m);
    }
  }
  return j;
}

}  // namespace flextune::api
