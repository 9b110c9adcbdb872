#include "flextune/metrics.hpp"

#include <cmath>

namespace flextune {

MetricsAccumulator::MetricsAccumulator(const Point3& goal_tip, double move_length_m, double band_m, int joints)
    : goal_tip_(goal_tip),
      five_percent_band_m_(0.05 * move_length_m),
      band_m_(band_m),
      m_(joints),
      joint_mean_(JointVector::Zero(joints)),
      joint_m2_(JointVector::Zero(joints)) {}

void MetricsAccumulator::add(const Sample& s) {
  if (m_.samples == 0) first_t_ = s.t_s;
  ++m_.samples;
  const Point3 e = s.tip_error();
  m_.max_abs_ex_m = std::max(m_.max_abs_ex_m, std::abs(e(0)));
  m_.max_abs_ey_m = std::max(m_.max_abs_ey_m, std::abs(e(1)));
  m_.max_abs_ez_m = std::max(m_.max_abs_ez_m, std::abs(e(2)));
  const double n = static_cast<double>(m_.samples);
  const double tip = e.norm();
  const double delta = tip - tip_mean_;
  tip_mean_ += delta / n;
  tip_m2_ += delta * (tip - tip_mean_);
  const JointVector je = s.joint_error().cwiseAbs();
  const JointVector jdelta = je - joint_mean_;
  joint_mean_ += jdelta / n;
  joint_m2_ += jdelta.cwiseProduct(je - joint_mean_);
  m_.peak_deflection_rad = m_.peak_deflection_rad.cwiseMax(s.deflection().cwiseAbs());
  m_.final_tip_error_m = tip;
  // The precision band is on the tracking error |p - pd|; the 5 % band on
  // the distance to the goal.
  outside_band_now_ = tip > band_m_;
  if (outside_band_now_) {
    ever_outside_band_ = true;
    last_outside_band_s_ = s.t_s;
  }
  const double to_goal = (s.tip - goal_tip_).norm();
  outside_goal_band_now_ = to_goal > band_m_;
  if (outside_goal_band_now_) {
    ever_outside_goal_band_ = true;
    last_outside_goal_band_s_ = s.t_s;
  }
  outside_5pct_now_ = to_goal > five_percent_band_m_;
  if (outside_5pct_now_) {
    ever_outside_5pct_ = true;
    last_outside_5pct_s_ = s.t_s;
  }
}

LawMetrics MetricsAccumulator::finish() const {
  LawMetrics m = m_;
  const double n = static_cast<double>(m.samples);
  m.mean_tip_error_m = tip_mean_;
  m.std_tip_error_m = n > 1 ? std::sqrt(tip_m2_ / (n - 1)) : 0;
  m.mean_abs_joint_error_rad = joint_mean_;
  if (n > 1) m.std_joint_error_rad = (joint_m2_ / (n - 1)).cwiseSqrt();
  if (m.samples > 0 && !outside_band_now_) m.time_to_precision_s = ever_outside_band_ ? last_outside_band_s_ : first_t_;
  if (m.samples > 0 && !outside_goal_band_now_) {
    m.time_to_goal_precision_s = ever_outside_goal_band_ ? last_outside_goal_band_s_ : first_t_;
  }
  if (m.samples > 0 && !outside_5pct_now_) m.settling_time_5pct_s = ever_outside_5pct_ ? last_outside_5pct_s_ : first_t_;
  return m;
}

}  // namespace flextune
