// Least-squares plane of 3-D points (paper section 2.3: the displacement plane
// P of the end effector), and the projection of points into it.
//
// The plane minimises the sum of squared orthogonal distances: it passes
// through the centroid, and its normal is the right singular vector of the
// centred points with the smallest singular value.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "flextune/types.hpp"

namespace flextune::identification {

using Vec3 = Eigen::Vector3d;

struct PlaneFit {
  Vec3 origin_m = Vec3::Zero();  ///< centroid of the points, a point of the plane (m)
  Vec3 normal = Vec3::UnitZ();   ///< unit normal; (u, v, normal) is right-handed
  Vec3 u = Vec3::UnitX();        ///< first in-plane unit axis
  Vec3 v = Vec3::UnitY();        ///< second in-plane unit axis
  std::vector<double> distances_m;  ///< signed distance of each point to the plane (m)
  double rms_distance_m = 0;        ///< root mean square of the distances (m)
};

/// The least-squares plane of at least 3 points that are not all on one line.
/// `field` names the points in errors (ValidationError).
PlaneFit fit_plane(std::span<const Vec3> points, const std::string& field = "points");

/// Coordinates (along u, v) of the orthogonal projection of `p` (m).
Vec2 project_to_plane(const PlaneFit& plane, const Vec3& p);

/// The 3-D point of plane coordinates `uv` (m).
Vec3 plane_point(const PlaneFit& plane, const Vec2& uv);

/// The same plane with its normal and v reversed (so that u, v, normal stays
/// right-handed): used to give the robot frame the handedness of the joints.
PlaneFit flipped(const PlaneFit& plane);

}  // namespace flextune::identification
