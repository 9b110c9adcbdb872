#include "flextune/identification/plane_fit.hpp"

#include <cmath>

#include "flextune/errors.hpp"

namespace flextune::identification {

PlaneFit fit_plane(std::span<const Vec3> points, const std::string& field) {
  if (points.size() < 3) {
    throw ValidationError(field, std::to_string(points.size()) + " points", "a plane needs at least 3 points");
  }
  Vec3 centroid = Vec3::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  Eigen::MatrixXd centred(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i) centred.row(static_cast<Eigen::Index>(i)) = (points[i] - centroid).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinV);
  const Eigen::Vector3d s = svd.singularValues();
  // Collinear points (second singular value ~ 0 next to the first) leave the
  // plane's orientation undetermined.
  if (!(s(1) > 1e-9 * s(0)) || !(s(0) > 0)) {
    throw ValidationError(field, std::to_string(points.size()) + " points",
                          "the points are on one line (or one point): no plane through them is defined");
  }
  PlaneFit plane;
  plane.origin_m = centroid;
  plane.u = svd.matrixV().col(0).normalized();
  plane.normal = svd.matrixV().col(2).normalized();
  plane.v = plane.normal.cross(plane.u).normalized();
  double sum2 = 0;
  for (const auto& p : points) {
    const double d = (p - centroid).dot(plane.normal);
    plane.distances_m.push_back(d);
    sum2 += d * d;
  }
  plane.rms_distance_m = std::sqrt(sum2 / static_cast<double>(points.size()));
  return plane;
}

Vec2 project_to_plane(const PlaneFit& plane, const Vec3& p) {
  const Vec3 d = p - plane.origin_m;
  return {d.dot(plane.u), d.dot(plane.v)};
}

Vec3 plane_point(const PlaneFit& plane, const Vec2& uv) { return plane.origin_m + uv(0) * plane.u + uv(1) * plane.v; }

PlaneFit flipped(const PlaneFit& plane) {
  PlaneFit f = plane;
  f.normal = -plane.normal;
  f.v = -plane.v;
  for (double& d : f.distances_m) d = -d;
  return f;
}

}  // namespace flextune::identification
