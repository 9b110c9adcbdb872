#include "flextune/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <string>

#include "flextune/errors.hpp"

namespace flextune {

namespace {

/// s(tau) and its first four derivatives with respect to tau.
struct ProfileValues {
  double s = 0, ds = 0, dds = 0, d3s = 0, d4s = 0;
};

ProfileValues profile_at(MoveProfile profile, double tau) {
  const double t2 = tau * tau, t3 = t2 * tau, t4 = t3 * tau;
  if (profile == MoveProfile::quintic) {
    return {t3 * (10 - 15 * tau + 6 * t2), 30 * t2 * (1 - 2 * tau + t2), 60 * tau * (1 - 3 * tau + 2 * t2),
            60 * (1 - 6 * tau + 6 * t2), 360 * (2 * tau - 1)};
  }
  const double u = 1 - tau;  // s' = 140 tau^3 (1 - tau)^3
  return {t4 * (35 - 84 * tau + 70 * t2 - 20 * t3), 140 * t3 * u * u * u, 420 * t2 * u * u * (1 - 2 * tau),
          840 * tau * (1 - 6 * tau + 10 * t2 - 5 * t3), 840 * (1 - 12 * tau + 30 * t2 - 20 * t3)};
}

/// Peaks of |s'| and |s''| over [0, 1]: s' peaks at tau = 1/2; the quintic's
/// s'' at tau = 1/2 -+ sqrt(3)/6, the septic's at tau = 1/2 -+ 1/sqrt(20).
double peak_speed(MoveProfile p) { return p == MoveProfile::quintic ? 15.0 / 8.0 : 35.0 / 16.0; }
double peak_acceleration(MoveProfile p) {
  return p == MoveProfile::quintic ? 10.0 / std::sqrt(3.0) : 84.0 / (5.0 * std::sqrt(5.0));
}

}  // namespace

double PointToPointMove::minimum_duration(const JointVector& d, const JointVector& vmax, const JointVector& amax,
                                          MoveProfile profile) {
  // v_peak = peak_speed |d| / T and a_peak = peak_acceleration |d| / T^2.
  double t = 0;
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    const double a = std::abs(d(i));
    t = std::max(t, std::max(peak_speed(profile) * a / vmax(i), std::sqrt(peak_acceleration(profile) * a / amax(i))));
  }
  return t;
}

PointToPointMove::PointToPointMove(const JointVector& start, const JointVector& goal, const JointVector& vmax,
                                   const JointVector& amax, double start_time_s, double duration_s,
                                   MoveProfile profile)
    : start_(start), goal_(goal), start_time_s_(start_time_s), duration_s_(duration_s), profile_(profile) {
  IssueCollector issues;
  const Eigen::Index n = start.size();
  const auto check_size = [&](const std::string& field, const JointVector& v) {
    issues.check_size(field, v.size(), n, "joint of move.start");
  };
  check_size("move.goal", goal);
  check_size("move.max_velocity_rad_per_s", vmax);
  check_size("move.max_acceleration_rad_per_s2", amax);
  if (n == 0) issues.add("move.start", "no entries", "must have one per joint");
  issues.throw_if_any();
  for (Eigen::Index i = 0; i < n; ++i) {
    issues.check_positive(index_field("move.max_velocity_rad_per_s", i), vmax(i));
    issues.check_positive(index_field("move.max_acceleration_rad_per_s2", i), amax(i));
    if (!std::isfinite(start(i))) issues.add(index_field("move.start", i), start(i), "must be a finite number");
    if (!std::isfinite(goal(i))) issues.add(index_field("move.goal", i), goal(i), "must be a finite number");
  }
  issues.throw_if_any();
  const double t_min = minimum_duration(goal - start, vmax, amax, profile_);
  if (duration_s_ <= 0) {
    duration_s_ = t_min;
  } else if (duration_s_ < t_min * (1 - 1e-12)) {
    throw ValidationError("move.duration_s", format_number(duration_s_),
                          "must be >= " + format_number(t_min) + " s, the shortest the limits allow");
  }
}

PointToPointMove PointToPointMove::shaped(std::vector<ShaperImpulse> impulses) const {
  PointToPointMove m = *this;
  m.impulses_ = std::move(impulses);
  m.shaper_delay_s_ = 0;
  for (const auto& i : m.impulses_) m.shaper_delay_s_ = std::max(m.shaper_delay_s_, i.delay_s);
  return m;
}

PointToPointMove PointToPointMove::scheduled(std::shared_ptr<const ShaperSchedule> schedule) const {
  PointToPointMove m = shaped(schedule->at_pose(goal_));
  m.schedule_ = std::move(schedule);
  return m;
}

JointReference PointToPointMove::scheduled_at(double t) const {
  // The unshaped pose is start + sigma u (u's largest entry is 1, so sigma is
  // in rad): A_i(t) = a_i(sigma), tau_i(t) = d_i(sigma). With the profile's
  // s(tau), sigma = s span and its rates are s's times span.
  const JointReference pose = unshaped_at(t);
  const JointVector travel = goal_ - start_;
  Eigen::Index lead = 0;  // the farthest-moving joint
  const double span_rad = travel.cwiseAbs().maxCoeff(&lead);
  if (span_rad == 0) return at_fixed_impulses(t, schedule_->at_pose(goal_));  // nothing moves: nothing to follow
  const JointVector u = travel / span_rad;
  const double sigma = (pose.q_rad(lead) - start_(lead)) * u(lead);
  const double dsigma = pose.dq_rad_per_s(lead) * u(lead);
  const double ddsigma = pose.ddq_rad_per_s2(lead) * u(lead);
  // The schedule is smooth in the pose (the modes of eq. 4); a 1e-4 rad step keeps the central
  // differences' truncation and rounding both near 1e-8 of the values.
  constexpr double h_rad = 1e-4;
  const std::vector<ShaperImpulse> mid = schedule_->at_pose(start_ + sigma * u);
  const std::vector<ShaperImpulse> below = schedule_->at_pose(start_ + (sigma - h_rad) * u);
  const std::vector<ShaperImpulse> above = schedule_->at_pose(start_ + (sigma + h_rad) * u);
  JointReference r(joint_count());
  for (size_t i = 0; i < mid.size(); ++i) {
    const double a = mid[i].amplitude;
    const double a_s = (above[i].amplitude - below[i].amplitude) / (2 * h_rad);
    const double a_ss = (above[i].amplitude - 2 * a + below[i].amplitude) / (h_rad * h_rad);
    const double d_s = (above[i].delay_s - below[i].delay_s) / (2 * h_rad);
    const double d_ss = (above[i].delay_s - 2 * mid[i].delay_s + below[i].delay_s) / (h_rad * h_rad);
    const double da = a_s * dsigma;                                    // dA_i/dt (1/s)
    const double dda = a_ss * dsigma * dsigma + a_s * ddsigma;       // (1/s^2)
    const double du = 1 - d_s * dsigma;                                // d(t - tau_i)/dt
    const double ddu = -(d_ss * dsigma * dsigma + d_s * ddsigma);    // (1/s)
    const JointReference part = unshaped_at(t - mid[i].delay_s);
    r.q_rad += a * part.q_rad;
    r.dq_rad_per_s += da * part.q_rad + a * du * part.dq_rad_per_s;
    r.ddq_rad_per_s2 += dda * part.q_rad + 2 * da * du * part.dq_rad_per_s +
                        a * (du * du * part.ddq_rad_per_s2 + ddu * part.dq_rad_per_s);
  }
  return r;
}

JointReference PointToPointMove::at(double t) const {
  if (schedule_) return scheduled_at(t);
  if (impulses_.empty()) return unshaped_at(t);
  return at_fixed_impulses(t, impulses_);
}

JointReference PointToPointMove::at_fixed_impulses(double t, const std::vector<ShaperImpulse>& impulses) const {
  JointReference r(joint_count());
  for (const auto& i : impulses) {
    const JointReference part = unshaped_at(t - i.delay_s);
    r.q_rad += i.amplitude * part.q_rad;
    r.dq_rad_per_s += i.amplitude * part.dq_rad_per_s;
    r.ddq_rad_per_s2 += i.amplitude * part.ddq_rad_per_s2;
    r.d3q_rad_per_s3 += i.amplitude * part.d3q_rad_per_s3;
    r.d4q_rad_per_s4 += i.amplitude * part.d4q_rad_per_s4;
  }
  return r;
}

JointReference PointToPointMove::unshaped_at(double t) const {
  JointReference r(joint_count());
  if (duration_s_ <= 0) {  // a move of zero length
    r.q_rad = goal_;
    return r;
  }
  const double tau_raw = (t - start_time_s_) / duration_s_;
  const double tau = std::clamp(tau_raw, 0.0, 1.0);
  ProfileValues p = profile_at(profile_, tau);
  if (tau_raw <= 0 || tau_raw >= 1) p = {p.s, 0, 0, 0, 0};  // at rest before and after the move
  const JointVector d = goal_ - start_;
  // Divided by T and T^2, not multiplied by 1/T: the quintic's rounding
  // stays the one the reproduction report's numbers were made with.
  const double t2 = duration_s_ * duration_s_;
  r.q_rad = start_ + p.s * d;
  r.dq_rad_per_s = p.ds / duration_s_ * d;
  r.ddq_rad_per_s2 = p.dds / t2 * d;
  r.d3q_rad_per_s3 = p.d3s / (t2 * duration_s_) * d;
  r.d4q_rad_per_s4 = p.d4s / (t2 * t2) * d;
  return r;
}

}  // namespace flextune
