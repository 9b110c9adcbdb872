// Geometric identification (paper section 2.3): arm lengths L1, L2 from
// tool positions measured by a laser tracker during two circular motions.
//
//  1. least-squares plane P of all circle points; points projected into P;
//  2. circle of the q1 motion (q2 fixed): centre O1 (axis 1);
//     circle of the q2 motion (q1 fixed): centre O2 (axis 2), radius L2;
//  3. L1 = |O1 - O2|;
//  4. the robot frame in P: origin O1, handedness from the sense in which
//     the tool turns as q1 grows, and the angle of its x axis by a 2-D
//     Procrustes fit of eq. 1 (with the identified L1, L2 and the encoder
//     angles) to the circle points;
//  5. validation on further points: |p_measured - p(eq. 1)| in 3-D.
//
// The encoder zeros are taken as those of eq. 1 (joint offsets are not
// identified, as in the paper); the tracker frame is arbitrary.
#pragma once

#include <vector>

#include "flextune/identification/circle_fit.hpp"
#include "flextune/identification/least_squares.hpp"
#include "flextune/identification/plane_fit.hpp"

namespace flextune::identification {

/// One static tracker measurement with the joint angles at which it was taken.
struct TrackerPoint {
  Vec2 q_rad = Vec2::Zero();  ///< encoder angles (rad)
  Vec3 p_m = Vec3::Zero();    ///< tool position in the tracker frame (m)
};

struct GeometricMeasurements {
  std::vector<TrackerPoint> q1_circle;   ///< q1 moving, q2 fixed (paper: 20 points over ~45 deg)
  std::vector<TrackerPoint> q2_circle;   ///< q2 moving, q1 fixed (paper: 14 points over ~40 deg)
  std::vector<TrackerPoint> validation;  ///< further points (paper: 5); may be empty
};

struct GeometricIdentification {
  PlaneFit plane;        ///< fitted to both circles' points, oriented as the robot frame
  CircleFit q1_circle;   ///< in plane coordinates (m)
  CircleFit q2_circle;   ///< in plane coordinates (m)
  Estimate l1;           ///< L1 = |O1 - O2| (m)
  Estimate l2;           ///< L2 = radius of the q2 circle (m)
  double frame_angle_rad = 0;  ///< angle of the robot's x axis from the plane's u axis (rad)
  /// Per validation point: |p_measured - p_model| (m), and the model's points.
  std::vector<double> validation_errors_m;
  std::vector<Vec3> validation_model_m;
  ResidualStatistics validation;  ///< of validation_errors_m (m)
  /// The same distances for the circle points themselves (m), a fit check.
  std::vector<double> circle_point_errors_m;
};

/// The angle columns of a circle must say what its set claims (a q1 circle
/// whose q2 drifted by 0.05 rad gave L1 8 sigma off; a constant q1 column
/// would be read as no motion at all by the frame fit):
///  - the fixed joint's spread (max - min) at most kMaxFixedJointSpread_rad:
///    a servo holds a joint within a few encoder counts (2^20 a turn:
///    6e-6 rad), and a drift of 1e-3 rad moves L1 by -0.18 of its sigma on
///    the paper's arcs (mean over 100 seeds, tests/identification/test_refused_data.cpp);
///  - the moving joint's span (last point minus first) at least
///    kMinMovingJointSpan_rad: a shorter arc does not fix a centre;
///  - that span equal, within kTurnedAngleTolerance_rad +
///    kTurnedAngleTolerance_fraction of it, to the angle the tool turned
///    about the fitted centre: the encoder and the tracker must see the same
///    motion (angles logged in degrees, a wrong set or a slipped tool
///    break it; tracker noise on the paper's arcs does not).
inline constexpr double kMaxFixedJointSpread_rad = 1e-3;
inline constexpr double kMinMovingJointSpan_rad = 0.1;  // 5.7 deg
inline constexpr double kTurnedAngleTolerance_rad = 0.01;
inline constexpr double kTurnedAngleTolerance_fraction = 0.05;

/// Throws ValidationError naming "q1_circle", "q2_circle" or "validation"
/// when a set is too small or degenerate, or (naming the column, e.g.
/// "q1_circle.q2_rad") when its angles break the rules above.
GeometricIdentification identify_geometry(const GeometricMeasurements& measurements);

/// Where eq. 1 puts the tool for angles q, in the tracker frame (m).
Vec3 model_tool_position(const GeometricIdentification& g, const Vec2& q_rad);

}  // namespace flextune::identification
