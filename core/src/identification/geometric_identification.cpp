#include "flextune/identification/geometric_identification.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "flextune/errors.hpp"
#include "flextune/kinematics.hpp"

namespace flextune::identification {
namespace {

std::vector<Vec2> projected(const PlaneFit& plane, const std::vector<TrackerPoint>& points) {
  std::vector<Vec2> uv;
  uv.reserve(points.size());
  for (const auto& p : points) uv.push_back(project_to_plane(plane, p.p_m));
  return uv;
}

double cross2(const Vec2& a, const Vec2& b) { return a(0) * b(1) - a(1) * b(0); }

/// +1 when the tool turns counter-clockwise (in plane coordinates) about the
/// centre as q1 grows, -1 otherwise: the sum of the turned angles between
/// consecutive points, each signed by the change of q1.
double turning_sense(const std::vector<Vec2>& uv, const std::vector<TrackerPoint>& points, const Vec2& centre) {
  double sum = 0;
  for (size_t i = 1; i < uv.size(); ++i) {
    const Vec2 a = uv[i - 1] - centre, b = uv[i] - centre;
    const double turned = std::atan2(cross2(a, b), a.dot(b));
    sum += turned * (points[i].q_rad(0) - points[i - 1].q_rad(0));
  }
  return sum >= 0 ? 1.0 : -1.0;
}

/// Checks that a circle's angle columns say what its set claims: joint
/// `fixed` held still, joint `moving` turned, by as much as the tool turned
/// about the fitted centre. Tolerances in geometric_identification.hpp.
void check_circle_angles(const std::vector<TrackerPoint>& points, const std::vector<Vec2>& uv, const Vec2& centre,
                         const std::string& set, int fixed, int moving, IssueCollector& issues) {
  const auto column = [&](int j) { return set + ".q" + std::to_string(j + 1) + "_rad"; };
  double lo = points.front().q_rad(fixed), hi = lo;
  for (const auto& p : points) {
    lo = std::min(lo, p.q_rad(fixed));
    hi = std::max(hi, p.q_rad(fixed));
  }
  if (hi - lo > kMaxFixedJointSpread_rad) {
    issues.add(column(fixed),
               "spread " + format_number(hi - lo) + " rad (" + format_number(lo) + " to " + format_number(hi) + ")",
               "the fixed joint must stay within " + format_number(kMaxFixedJointSpread_rad) + " rad on " + set);
  }
  const double span = points.back().q_rad(moving) - points.front().q_rad(moving);
  if (!(std::abs(span) >= kMinMovingJointSpan_rad)) {
    issues.add(column(moving), "span " + format_number(span) + " rad from the first point to the last",
               "the moving joint must turn by at least " + format_number(kMinMovingJointSpan_rad) + " rad on " + set);
    return;
  }
  double turned = 0;  // about the fitted centre, first point to last (rad)
  for (size_t i = 1; i < uv.size(); ++i) {
    const Vec2 a = uv[i - 1] - centre, b = uv[i] - centre;
    turned += std::atan2(cross2(a, b), a.dot(b));
  }
  const double tolerance = kTurnedAngleTolerance_rad + kTurnedAngleTolerance_fraction * std::abs(span);
  if (std::abs(std::abs(turned) - std::abs(span)) > tolerance) {
    issues.add(column(moving), "span " + format_number(span) + " rad",
               "must match the angle the tool turned about the fitted centre, " + format_number(std::abs(turned)) +
                   " rad, within " + format_number(tolerance) + " rad (" +
                   format_number(kTurnedAngleTolerance_rad) + " rad + " +
                   format_number(100 * kTurnedAngleTolerance_fraction) + " %)");
  }
}

}  // namespace

Vec3 model_tool_position(const GeometricIdentification& g, const Vec2& q_rad) {
  const Vec2 local = forward_kinematics(Vec2(g.l1.value, g.l2.value), q_rad);
  const double c = std::cos(g.frame_angle_rad), s = std::sin(g.frame_angle_rad);
  const Vec2 uv = g.q1_circle.centre_m + Vec2(c * local(0) - s * local(1), s * local(0) + c * local(1));
  return plane_point(g.plane, uv);
}

GeometricIdentification identify_geometry(const GeometricMeasurements& m) {
  IssueCollector issues;
  if (m.q1_circle.size() < 4) issues.add("q1_circle", std::to_string(m.q1_circle.size()) + " points", "needs at least 4 points");
  if (m.q2_circle.size() < 4) issues.add("q2_circle", std::to_string(m.q2_circle.size()) + " points", "needs at least 4 points");
  issues.throw_if_any();

  std::vector<Vec3> all;
  for (const auto& p : m.q1_circle) all.push_back(p.p_m);
  for (const auto& p : m.q2_circle) all.push_back(p.p_m);
  GeometricIdentification g;
  g.plane = fit_plane(all, "q1_circle and q2_circle");
  auto uv1 = projected(g.plane, m.q1_circle);
  g.q1_circle = fit_circle(uv1, "q1_circle");
  // Orient the plane so that q1 turns the tool counter-clockwise, as in eq. 1.
  if (turning_sense(uv1, m.q1_circle, g.q1_circle.centre_m) < 0) {
    g.plane = flipped(g.plane);
    uv1 = projected(g.plane, m.q1_circle);
    g.q1_circle = fit_circle(uv1, "q1_circle");
  }
  const auto uv2 = projected(g.plane, m.q2_circle);
  g.q2_circle = fit_circle(uv2, "q2_circle");
  check_circle_angles(m.q1_circle, uv1, g.q1_circle.centre_m, "q1_circle", 1, 0, issues);
  check_circle_angles(m.q2_circle, uv2, g.q2_circle.centre_m, "q2_circle", 0, 1, issues);
  issues.throw_if_any();

  const Vec2 d = g.q2_circle.centre_m - g.q1_circle.centre_m;
  const double l1 = d.norm();
  if (!(l1 > 0)) throw ValidationError("q2_circle", "centre at O1", "the two circles are concentric: L1 is zero");
  // sigma_L1^2 = u' (Cov(O1) + Cov(O2)) u with u the unit vector O1 -> O2 (the two fits are independent).
  const Vec2 unit = d / l1;
  const double var_l1 = unit.dot((g.q1_circle.centre_covariance_m2 + g.q2_circle.centre_covariance_m2) * unit);
  g.l1 = {"L1_m", l1, std::sqrt(std::max(0.0, var_l1))};
  g.l2 = {"L2_m", g.q2_circle.radius_m, g.q2_circle.radius_sigma_m};

  // Frame angle: the rotation theta that best maps eq. 1's points (robot
  // frame) onto the measured ones about O1: theta = atan2(sum a x b, sum a . b).
  double sum_cross = 0, sum_dot = 0;
  const auto accumulate = [&](const std::vector<TrackerPoint>& points, const std::vector<Vec2>& uv) {
    for (size_t i = 0; i < points.size(); ++i) {
      const Vec2 a = forward_kinematics(Vec2(g.l1.value, g.l2.value), points[i].q_rad);
      const Vec2 b = uv[i] - g.q1_circle.centre_m;
      sum_cross += cross2(a, b);
      sum_dot += a.dot(b);
    }
  };
  accumulate(m.q1_circle, uv1);
  accumulate(m.q2_circle, uv2);
  g.frame_angle_rad = std::atan2(sum_cross, sum_dot);

  for (const auto* set : {&m.q1_circle, &m.q2_circle}) {
    for (const auto& p : *set) g.circle_point_errors_m.push_back((p.p_m - model_tool_position(g, p.q_rad)).norm());
  }
  for (const auto& p : m.validation) {
    const Vec3 model = model_tool_position(g, p.q_rad);
    g.validation_model_m.push_back(model);
    g.validation_errors_m.push_back((p.p_m - model).norm());
  }
  g.validation = residual_statistics(g.validation_errors_m);
  return g;
}

}  // namespace flextune::identification
