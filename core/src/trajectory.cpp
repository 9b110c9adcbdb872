#include "flextune/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <string>

#include "flextune/errors.hpp"

namespace flextune {

double QuinticMove::minimum_duration(const Vec2& d, const Vec2& vmax, const Vec2& amax) {
  // Peak of s' is 15/8 at tau = 1/2; peak of s'' is 10/sqrt(3) at
  // tau = 1/2 -+ sqrt(3)/6. Hence v_peak = 15/8 |d| / T, a_peak = 10/sqrt(3) |d| / T^2.
  double t = 0;
  for (int i = 0; i < 2; ++i) {
    const double a = std::abs(d(i));
    t = std::max(t, std::max(15.0 / 8.0 * a / vmax(i), std::sqrt(10.0 / std::sqrt(3.0) * a / amax(i))));
  }
  return t;
}

QuinticMove::QuinticMove(const Vec2& start, const Vec2& goal, const Vec2& vmax, const Vec2& amax,
                         double start_time_s, double duration_s)
    : start_(start), goal_(goal), start_time_s_(start_time_s), duration_s_(duration_s) {
  IssueCollector issues;
  for (int i = 0; i < 2; ++i) {
    const std::string j = "[" + std::to_string(i) + "]";
    issues.check_positive("move.max_velocity_rad_per_s" + j, vmax(i));
    issues.check_positive("move.max_acceleration_rad_per_s2" + j, amax(i));
    if (!std::isfinite(start(i))) issues.add("move.start" + j, start(i), "must be a finite number");
    if (!std::isfinite(goal(i))) issues.add("move.goal" + j, goal(i), "must be a finite number");
  }
  issues.throw_if_any();
  const double t_min = minimum_duration(goal - start, vmax, amax);
  if (duration_s_ <= 0) {
    duration_s_ = t_min;
  } else if (duration_s_ < t_min * (1 - 1e-12)) {
    throw ValidationError("move.duration_s", format_number(duration_s_),
                          "must be >= " + format_number(t_min) + " s, the shortest the limits allow");
  }
}

QuinticMove QuinticMove::shaped(std::vector<ShaperImpulse> impulses) const {
  QuinticMove m = *this;
  m.impulses_ = std::move(impulses);
  m.shaper_delay_s_ = 0;
  for (const auto& i : m.impulses_) m.shaper_delay_s_ = std::max(m.shaper_delay_s_, i.delay_s);
  return m;
}

JointReference QuinticMove::at(double t) const {
  if (impulses_.empty()) return unshaped_at(t);
  JointReference r;
  r.q_rad.setZero();
  for (const auto& i : impulses_) {
    const JointReference part = unshaped_at(t - i.delay_s);
    r.q_rad += i.amplitude * part.q_rad;
    r.dq_rad_per_s += i.amplitude * part.dq_rad_per_s;
    r.ddq_rad_per_s2 += i.amplitude * part.ddq_rad_per_s2;
  }
  return r;
}

JointReference QuinticMove::unshaped_at(double t) const {
  JointReference r;
  if (duration_s_ <= 0) {  // a move of zero length
    r.q_rad = goal_;
    return r;
  }
  const double tau = std::clamp((t - start_time_s_) / duration_s_, 0.0, 1.0);
  const double t2 = tau * tau, t3 = t2 * tau;
  const double s = t3 * (10 - 15 * tau + 6 * t2);
  const double ds = 30 * t2 * (1 - 2 * tau + t2) / duration_s_;
  const double dds = 60 * tau * (1 - 3 * tau + 2 * t2) / (duration_s_ * duration_s_);
  const Vec2 d = goal_ - start_;
  r.q_rad = start_ + s * d;
  r.dq_rad_per_s = ds * d;
  r.ddq_rad_per_s2 = dds * d;
  return r;
}

}  // namespace flextune
