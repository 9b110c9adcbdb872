#include "flextune/api/identification_json.hpp"

#include <cmath>

#include "degrees.hpp"
#include "flextune/api/identification_csv.hpp"
#include "flextune/api/robot_json.hpp"
#include "flextune/errors.hpp"
#include "flextune/identification/geometric_identification.hpp"
#include "flextune/identification/modal_identification.hpp"

namespace flextune::api {
namespace {

using nlohmann::json;
namespace id = flextune::identification;

/// JSON has no NaN: a non-finite number becomes null (the schema allows it
/// only where documented; none is expected from a successful fit).
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json estimate_json(const id::Estimate& e) { return {{"name", e.name}, {"value", num(e.value)}, {"sigma", num(e.sigma)}}; }

json statistics_json(const id::ResidualStatistics& s) {
  return {{"count", s.count},        {"mean", num(s.mean)}, {"standard_deviation", num(s.standard_deviation)},
          {"mean_abs", num(s.mean_abs)}, {"rms", num(s.rms)},   {"max_abs", num(s.max_abs)}};
}

/// Indices of at most `max_points` samples of `n`, evenly spread, first and last included.
std::vector<std::size_t> thinned(std::size_t n, std::size_t max_points) {
  std::vector<std::size_t> idx;
  if (n == 0 || max_points == 0) return idx;
  if (n <= max_points) {
    for (std::size_t i = 0; i < n; ++i) idx.push_back(i);
    return idx;
  }
  if (max_points == 1) return {0};
  for (std::size_t k = 0; k < max_points; ++k) {
    idx.push_back(static_cast<std::size_t>(std::llround(static_cast<double>(k) * static_cast<double>(n - 1) /
                                                         static_cast<double>(max_points - 1))));
  }
  return idx;
}

RobotParameters renamed(RobotParameters r, const RobotParameters& base, const std::string& robot_id, const char* kind) {
  if (!is_valid_robot_id(robot_id)) throw ValidationError("robot_id", robot_id, kRobotIdRule);
  r.id = robot_id;
  r.name = base.name + " (" + kind + " identification)";
  validate_robot_parameters(r, "identified robot");
  return r;
}

/// `warnings`: an ill-conditioned or ambiguous fit, in words (empty: none).
json finish(json result, const RobotParameters& robot, const RobotParameters& base, const std::vector<std::string>& notes,
            const std::vector<std::string>& warnings = {}) {
  result["base_robot"] = base.id;
  result["robot"] = robot_to_json(robot);
  result["notes"] = notes;
  result["warnings"] = warnings;
  return result;
}

}  // namespace

std::string identified_robot_id(const RobotParameters& base) {
  std::string id = base.id + "-identified";
  if (id.size() > 64) id = id.substr(id.size() - 64);
  while (!id.empty() && id.front() == '-') id.erase(0, 1);
  return id.empty() ? "identified" : id;
}

IdentificationOutput identify_geometric_csv(std::string_view csv, const RobotParameters& base, const std::string& robot_id) {
  const id::GeometricMeasurements m = geometric_from_csv(csv);
  const id::GeometricIdentification g = id::identify_geometry(m);
  RobotParameters robot = base;
  robot.joints[0].length_m = g.l1.value;
  robot.joints[1].length_m = g.l2.value;
  robot = renamed(robot, base, robot_id, "geometric");
  const std::vector<std::string> notes{
      "identified: L1 (distance between the two circle centres), L2 (radius of the q2 circle)",
      "kept from the base robot: every dynamic parameter, stiffness, damping, limits, measured modes",
      "L1 enters the inertial constants (alpha through m2 L1^2, beta = m2 L1 Lc2): they change with it"};

  json circles = json::array();
  const auto circle = [&](const char* set, const id::CircleFit& c, const std::vector<id::TrackerPoint>& points) {
    json uv = json::array();
    for (const auto& p : points) {
      const Vec2 x = id::project_to_plane(g.plane, p.p_m);
      uv.push_back({num(x(0)), num(x(1))});
    }
    json residuals = json::array();
    for (const double r : c.residuals_m) residuals.push_back(num(r));
    circles.push_back({{"set", set},
                       {"centre_m", {num(c.centre_m(0)), num(c.centre_m(1))}},
                       {"radius_m", num(c.radius_m)},
                       {"radius_sigma_m", num(c.radius_sigma_m)},
                       {"centre_sigma_m", {num(std::sqrt(c.centre_covariance_m2(0, 0))),
                                           num(std::sqrt(c.centre_covariance_m2(1, 1)))}},
                       {"algebraic_centre_m", {num(c.algebraic_centre_m(0)), num(c.algebraic_centre_m(1))}},
                       {"algebraic_radius_m", num(c.algebraic_radius_m)},
                       {"rms_residual_m", num(c.rms_residual_m)},
                       {"points_m", std::move(uv)},
                       {"residuals_m", std::move(residuals)}});
  };
  circle("q1_circle", g.q1_circle, m.q1_circle);
  circle("q2_circle", g.q2_circle, m.q2_circle);
  json validation_points = json::array();
  for (std::size_t i = 0; i < m.validation.size(); ++i) {
    const Vec2 measured = id::project_to_plane(g.plane, m.validation[i].p_m);
    const Vec2 model = id::project_to_plane(g.plane, g.validation_model_m[i]);
    validation_points.push_back({{"measured_m", {num(measured(0)), num(measured(1))}},
                                 {"model_m", {num(model(0)), num(model(1))}},
                                 {"error_m", num(g.validation_errors_m[i])}});
  }
  json result = {
      {"kind", "geometric"},
      {"estimates", {estimate_json(g.l1), estimate_json(g.l2)}},
      {"plane",
       {{"origin_m", {num(g.plane.origin_m(0)), num(g.plane.origin_m(1)), num(g.plane.origin_m(2))}},
        {"normal", {num(g.plane.normal(0)), num(g.plane.normal(1)), num(g.plane.normal(2))}},
        {"rms_distance_m", num(g.plane.rms_distance_m)}}},
      {"frame_angle_rad", num(g.frame_angle_rad)},
      {"circles", std::move(circles)},
      {"validation", {{"statistics_m", statistics_json(g.validation)}, {"points", std::move(validation_points)}}},
      {"circle_point_errors_m", statistics_json(id::residual_statistics(g.circle_point_errors_m))},
  };
  return {finish(std::move(result), robot, base, notes), robot};
}

IdentificationOutput identify_dynamic_csv(std::string_view csv, const Vec2& k, const id::DynamicSettings& settings,
                                          const RobotParameters& base, const std::string& robot_id,
                                          std::size_t max_points) {
  if (max_points > kMaxIdentificationPoints) {
    throw ValidationError("points", std::to_string(max_points),
                          "must be at most " + std::to_string(kMaxIdentificationPoints));
  }
  const id::DynamicMeasurements m = dynamic_from_csv(csv, k);
  const id::DynamicIdentification d = id::identify_dynamics(m, settings);
  std::vector<std::string> notes;
  RobotParameters robot =
      id::robot_with_base_parameters(base, d.inertia, d.dry_friction_N_m, d.viscous_friction_N_m_s, notes);
  robot = renamed(robot, base, robot_id, "dynamic");

  json estimates = json::array(), dry = json::array(), traces = json::array();
  for (const auto& e : d.estimates) estimates.push_back(estimate_json(e));
  for (const auto& e : d.dry_friction_estimates) dry.push_back(estimate_json(e));
  for (const auto& t : d.traces) {
    json ts = json::array(), m1 = json::array(), m2 = json::array(), f1 = json::array(), f2 = json::array(),
         r1 = json::array(), r2 = json::array();
    for (const std::size_t i : thinned(t.t_s.size(), max_points)) {
      ts.push_back(num(t.t_s[i]));
      r1.push_back(num(t.raw_N_m[i](0)));
      r2.push_back(num(t.raw_N_m[i](1)));
      m1.push_back(num(t.measured_N_m[i](0)));
      m2.push_back(num(t.measured_N_m[i](1)));
      f1.push_back(num(t.model_N_m[i](0)));
      f2.push_back(num(t.model_N_m[i](1)));
    }
    traces.push_back({{"motion", t.motion},
                      {"kind", t.low_speed ? "low_speed" : "fast"},
                      {"samples", t.t_s.size()},
                      {"t_s", std::move(ts)},
                      {"measured1_N_m", std::move(r1)},
                      {"measured2_N_m", std::move(r2)},
                      {"filtered1_N_m", std::move(m1)},
                      {"filtered2_N_m", std::move(m2)},
                      {"model1_N_m", std::move(f1)},
                      {"model2_N_m", std::move(f2)}});
  }
  json result = {
      {"kind", "dynamic"},
      {"estimates", std::move(estimates)},
      {"dry_friction_estimates", std::move(dry)},
      {"settings",
       {{"torque_constant_N_m_per_A", {num(k(0)), num(k(1))}},
        {"filter_order", settings.filter_order},
        {"cutoff_Hz", num(settings.cutoff_Hz)},
        {"min_speed_rad_per_s", num(settings.min_speed_rad_per_s)}}},
      {"equations", d.equations},
      {"condition_number", num(d.condition_number)},
      {"residual_N_m",
       {{"joint1", statistics_json(d.residual_joint1)},
        {"joint2", statistics_json(d.residual_joint2)},
        {"all", statistics_json(d.residual)},
        {"filtered", statistics_json(d.filtered_residual)}}},
      {"traces", std::move(traces)},
  };
  return {finish(std::move(result), robot, base, notes), robot};
}

IdentificationOutput identify_modal_csv(std::string_view csv, const RobotParameters& base, const std::string& robot_id) {
  const std::vector<MeasuredModes> modes = modal_from_csv(csv);
  const id::ModalIdentification r = id::identify_modal(modes, inertial_constants(base));
  std::vector<std::string> notes;
  RobotParameters robot = id::robot_with_modal_parameters(base, r, modes, notes);
  robot = renamed(robot, base, robot_id, "modal");
  json estimates = {estimate_json(r.k1), estimate_json(r.k2)};
  if (r.c1 && r.c2) {
    estimates.push_back(estimate_json(*r.c1));
    estimates.push_back(estimate_json(*r.c2));
  }
  json rows = json::array();
  for (const auto& row : r.rows) {
    rows.push_back({{"q2_deg", num(detail::radians_to_degrees(row.q2_rad))},
                    {"measured_Hz", {num(row.measured_Hz[0]), num(row.measured_Hz[1])}},
                    {"fitted_Hz", {num(row.fitted_Hz[0]), num(row.fitted_Hz[1])}}});
  }
  json result = {{"kind", "modal"},
                 {"estimates", std::move(estimates)},
                 {"rows", std::move(rows)},
                 {"residual_Hz", statistics_json(r.residual_Hz)}};
  if (r.damping_q2_rad) {
    result["damping"] = {{"q2_deg", num(detail::radians_to_degrees(*r.damping_q2_rad))},
                         {"inertia_kg_m2", {num(r.damping_inertia_kg_m2[0]), num(r.damping_inertia_kg_m2[1])}}};
  }
  return {finish(std::move(result), robot, base, notes, r.warnings), robot};
}

}  // namespace flextune::api
