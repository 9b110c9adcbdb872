// Synchronised quintic point-to-point move (paper section 3.3):
//   s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5, tau = (t - t0) / T,
//   T = max_i max(15/8 |dq_i| / vmax_i, sqrt(10/sqrt(3) |dq_i| / amax_i)),
// so that the slowest joint just reaches its velocity or acceleration limit.
#pragma once

#include "flextune/types.hpp"

namespace flextune {

/// Desired joint position, velocity and acceleration at one instant.
struct JointReference {
  Vec2 q_rad = Vec2::Zero();
  Vec2 dq_rad_per_s = Vec2::Zero();
  Vec2 ddq_rad_per_s2 = Vec2::Zero();
};

class QuinticMove {
 public:
  /// Throws ValidationError when a limit is not positive or the duration is
  /// shorter than the limits allow. `duration_s` <= 0 means "as fast as the
  /// limits allow".
  QuinticMove(const Vec2& start_rad, const Vec2& goal_rad, const Vec2& max_velocity_rad_per_s,
              const Vec2& max_acceleration_rad_per_s2, double start_time_s = 0.0, double duration_s = 0.0);

  [[nodiscard]] JointReference at(double t_s) const;
  [[nodiscard]] double duration_s() const { return duration_s_; }
  [[nodiscard]] double start_time_s() const { return start_time_s_; }
  [[nodiscard]] double end_time_s() const { return start_time_s_ + duration_s_; }
  [[nodiscard]] const Vec2& start() const { return start_; }
  [[nodiscard]] const Vec2& goal() const { return goal_; }

  /// Shortest duration meeting the limits.
  static double minimum_duration(const Vec2& displacement_rad, const Vec2& max_velocity_rad_per_s,
                                 const Vec2& max_acceleration_rad_per_s2);

 private:
  Vec2 start_;
  Vec2 goal_;
  double start_time_s_;
  double duration_s_;
};

}  // namespace flextune
