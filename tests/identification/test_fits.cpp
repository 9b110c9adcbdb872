// The fits on exact data: they give back the geometry exactly, and refuse
// degenerate data with a message naming the set.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flextune/errors.hpp"
#include "flextune/identification/circle_fit.hpp"
#include "flextune/identification/dynamic_identification.hpp"
#include "flextune/identification/geometric_identification.hpp"
#include "flextune/identification/least_squares.hpp"
#include "flextune/identification/plane_fit.hpp"
#include "paper_robot.hpp"

namespace flextune::identification {
namespace {

TEST(PlaneFit, FindsATiltedPlaneExactly) {
  const Vec3 normal = Vec3(0.1, -0.2, 1.0).normalized();
  const Vec3 u = normal.unitOrthogonal(), v = normal.cross(u);
  std::vector<Vec3> points;
  for (int i = 0; i < 10; ++i) points.push_back(Vec3(1, 2, 3) + 0.3 * std::cos(i) * u + 0.2 * std::sin(2 * i) * v);
  const PlaneFit plane = fit_plane(points);
  EXPECT_NEAR(std::abs(plane.normal.dot(normal)), 1.0, 1e-12);
  EXPECT_LT(plane.rms_distance_m, 1e-12);
  EXPECT_NEAR(plane.u.cross(plane.v).dot(plane.normal), 1.0, 1e-12);  // right-handed
  for (const auto& p : points) EXPECT_LT((plane_point(plane, project_to_plane(plane, p)) - p).norm(), 1e-12);
}

TEST(PlaneFit, RefusesPointsOnALine) {
  const std::vector<Vec3> line{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  try {
    (void)fit_plane(line, "q1_circle");
    FAIL() << "no error";
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.issues()[0].field, "q1_circle");
    EXPECT_NE(e.issues()[0].limit.find("on one line"), std::string::npos);
  }
}

TEST(CircleFit, FindsAnArcExactly) {
  std::vector<Vec2> points;
  for (int i = 0; i < 14; ++i) points.push_back(Vec2(0.4, -0.1) + 0.275 * Vec2(std::cos(0.05 * i), std::sin(0.05 * i)));
  const CircleFit c = fit_circle(points);
  EXPECT_NEAR(c.radius_m, 0.275, 1e-12);
  EXPECT_LT((c.centre_m - Vec2(0.4, -0.1)).norm(), 1e-12);
  EXPECT_LT(c.radius_sigma_m, 1e-9);
}

TEST(CircleFit, GeometricFitImprovesOnTheAlgebraicOneWithNoise) {
  // Kasa's algebraic fit is biased on a short arc; the geometric fit minimises
  // the orthogonal distances, so its residual sum is never larger.
  std::vector<Vec2> points;
  for (int i = 0; i < 20; ++i) {
    const double a = 0.04 * i;
    const double r = 0.3 + 2e-5 * ((i * 7) % 5 - 2);  // deterministic +-40 um wobble
    points.push_back(r * Vec2(std::cos(a), std::sin(a)));
  }
  const CircleFit c = fit_circle(points);
  double algebraic = 0, geometric = 0;
  for (const auto& p : points) {
    algebraic += std::pow((p - c.algebraic_centre_m).norm() - c.algebraic_radius_m, 2);
    geometric += std::pow((p - c.centre_m).norm() - c.radius_m, 2);
  }
  EXPECT_LE(geometric, algebraic * (1 + 1e-12));
  EXPECT_GT(c.radius_sigma_m, 0.0);
}

TEST(CircleFit, RefusesTooFewOrCollinearPoints) {
  EXPECT_THROW((void)fit_circle(std::vector<Vec2>{{0, 0}, {1, 0}, {0, 1}}), ValidationError);
  EXPECT_THROW((void)fit_circle(std::vector<Vec2>{{0, 0}, {1, 1}, {2, 2}, {3, 3}}), ValidationError);
}

TEST(LinearLeastSquares, RecoversAnExactLineAndFlagsARankDeficientRegressor) {
  Eigen::MatrixXd w(5, 2);
  Eigen::VectorXd y(5);
  for (int i = 0; i < 5; ++i) {
    w.row(i) << 1.0, i;
    y(i) = 2 + 3 * i;
  }
  const auto fit = solve_linear_least_squares(w, y, {"a", "b"}, "rows");
  EXPECT_NEAR(fit.x(0), 2, 1e-12);
  EXPECT_NEAR(fit.x(1), 3, 1e-12);
  w.col(1) = 2 * w.col(0);
  EXPECT_THROW((void)solve_linear_least_squares(w, y, {"a", "b"}, "rows"), ValidationError);
}

TEST(BaseParameters, TheRobotFileMeetsTheIdentifiedConstants) {
  // Any alpha, beta, delta mapped back to m, Lc, I give the same constants again.
  const RobotParameters base = test::paper_robot_parameters();
  const InertialConstants c{1.9, 0.45, 0.55};
  std::vector<std::string> notes;
  const RobotParameters r = robot_with_base_parameters(base, c, Vec2(1, 2), Vec2(3, 4), notes);
  const InertialConstants back = inertial_constants(r);
  EXPECT_NEAR(back.alpha_kg_m2, c.alpha_kg_m2, 1e-12);
  EXPECT_NEAR(back.beta_kg_m2, c.beta_kg_m2, 1e-12);
  EXPECT_NEAR(back.delta_kg_m2, c.delta_kg_m2, 1e-12);
  EXPECT_EQ(r.joints[0].mass_kg, base.joints[0].mass_kg);
  EXPECT_EQ(r.joints[1].viscous_friction_N_m_s_per_rad, 4);
  EXPECT_FALSE(notes.empty());
  // A delta below m2 Lc2^2 would need a negative I2: refused with the limit.
  try {
    (void)robot_with_base_parameters(base, InertialConstants{1.9, 0.45, 0.01}, Vec2(1, 2), Vec2(3, 4), notes);
    FAIL() << "no error";
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.issues()[0].field, "delta_kg_m2");
  }
}

}  // namespace
}  // namespace flextune::identification
