// Synchronised quintic point-to-point move (paper section 3.3):
//   s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5, tau = (t - t0) / T,
//   T = max_i max(15/8 |dq_i| / vmax_i, sqrt(10/sqrt(3) |dq_i| / amax_i)),
// so that the slowest joint just reaches its velocity or acceleration limit.
#pragma once

#include <vector>

#include "flextune/types.hpp"

namespace flextune {

/// Desired joint position, velocity and acceleration at one instant.
struct JointReference {
  Vec2 q_rad = Vec2::Zero();
  Vec2 dq_rad_per_s = Vec2::Zero();
  Vec2 ddq_rad_per_s2 = Vec2::Zero();
};

/// One impulse of an input shaper (input_shaper.hpp): the reference is
/// sum amplitude * move(t - delay_s).
struct ShaperImpulse {
  double amplitude = 1;
  double delay_s = 0;  ///< (s)
};

class QuinticMove {
 public:
  /// Throws ValidationError when a limit is not positive or the duration is
  /// shorter than the limits allow. `duration_s` <= 0 means "as fast as the
  /// limits allow".
  QuinticMove(const Vec2& start_rad, const Vec2& goal_rad, const Vec2& max_velocity_rad_per_s,
              const Vec2& max_acceleration_rad_per_s2, double start_time_s = 0.0, double duration_s = 0.0);

  /// The reference at t: the move, or with shaping the sum of its shifted copies.
  [[nodiscard]] JointReference at(double t_s) const;
  [[nodiscard]] double duration_s() const { return duration_s_; }
  [[nodiscard]] double start_time_s() const { return start_time_s_; }
  /// When the reference reaches the goal: the move's end plus the shaper's delay (s).
  [[nodiscard]] double end_time_s() const { return start_time_s_ + duration_s_ + shaper_delay_s_; }

  /// This move with its reference shaped by `impulses` (amplitudes summing to 1).
  [[nodiscard]] QuinticMove shaped(std::vector<ShaperImpulse> impulses) const;
  [[nodiscard]] const std::vector<ShaperImpulse>& shaper() const { return impulses_; }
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
  std::vector<ShaperImpulse> impulses_;  ///< empty: unshaped
  double shaper_delay_s_ = 0;

  [[nodiscard]] JointReference unshaped_at(double t_s) const;
};

}  // namespace flextune
