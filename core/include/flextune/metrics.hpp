// Per-law figures of merit (the columns of the paper's Table 4 and more),
// accumulated sample by sample so a run need not store its series.
#pragma once

#include <optional>

#include "flextune/types.hpp"

namespace flextune {

/// One recorded instant of a run: joint quantities have one entry per joint
/// (zeros when built from a joint count), tips are in the robot's base frame.
struct Sample {
  explicit Sample(int joints)
      : qd(JointVector::Zero(joints)),
        q(JointVector::Zero(joints)),
        qe(JointVector::Zero(joints)),
        qe_estimate(JointVector::Zero(joints)),
        torque(JointVector::Zero(joints)) {}
  double t_s = 0;
  JointVector qd;                       ///< desired angle (rad)
  JointVector q;                        ///< motor angle (rad)
  JointVector qe;                       ///< link angle (rad)
  JointVector qe_estimate;              ///< link angle the law believes (rad)
  Point3 tip_desired = Point3::Zero();  ///< FK(qd) (m)
  Point3 tip = Point3::Zero();          ///< FK(qe) (m)
  JointVector torque;                   ///< applied motor torque (N m)

  [[nodiscard]] int joint_count() const { return static_cast<int>(qd.size()); }

  // Every error is what is, minus what was asked for: the joint error
  // qe - qd and the tip error p - pd share a sign, so to first order the tip
  // error is J(qe) times the joint error.
  [[nodiscard]] JointVector deflection() const { return q - qe; }     ///< q - qe (rad)
  [[nodiscard]] JointVector joint_error() const { return qe - qd; }   ///< qe - qd (rad)
  [[nodiscard]] Point3 tip_error() const { return tip - tip_desired; }  ///< p - pd (m)
};

/// A run's figures of merit; the per-joint ones have one entry per joint
/// (none until a run fills them).
struct LawMetrics {
  LawMetrics() = default;
  explicit LawMetrics(int joints)
      : mean_abs_joint_error_rad(JointVector::Zero(joints)),
        std_joint_error_rad(JointVector::Zero(joints)),
        peak_deflection_rad(JointVector::Zero(joints)) {}
  double max_abs_ex_m = 0;            ///< max |x - xd| (m)
  double max_abs_ey_m = 0;            ///< max |y - yd| (m)
  double max_abs_ez_m = 0;            ///< max |z - zd| (m): 0 for an arm in the x-y plane
  double mean_tip_error_m = 0;        ///< mean |p - pd| (m)
  double std_tip_error_m = 0;         ///< standard deviation of |p - pd| (m)
  JointVector mean_abs_joint_error_rad;  ///< mean |qe - qd| per joint (rad)
  JointVector std_joint_error_rad;       ///< std of |qe - qd| per joint (rad)
  /// Time after which |p - pd| stays within the precision band; empty: never (s).
  std::optional<double> time_to_precision_s;
  /// Time after which the tip stays within the precision band of the goal,
  /// |p - p_goal| <= band: the paper's "time needed for a precision of 1 um"
  /// (Table 4), which counts the move itself; empty: never (s).
  std::optional<double> time_to_goal_precision_s;
  double final_tip_error_m = 0;       ///< |p - pd| at the last sample (m)
  JointVector peak_deflection_rad;    ///< max |q - qe| per joint (rad)
  /// Time after which the tip stays within 5 % of the move's length of the goal; empty: never (s).
  std::optional<double> settling_time_5pct_s;
  long samples = 0;
};

class MetricsAccumulator {
 public:
  /// `goal_tip` and `move_length_m` define the 5 % band; `band_m` the
  /// precision band; every sample added has `joints` joints.
  MetricsAccumulator(const Point3& goal_tip_m, double move_length_m, double band_m, int joints);
  void add(const Sample& s);
  [[nodiscard]] LawMetrics finish() const;

 private:
  Point3 goal_tip_;
  double five_percent_band_m_;
  double band_m_;
  LawMetrics m_;
  // Welford accumulators for the standard deviations.
  double tip_mean_ = 0, tip_m2_ = 0;
  JointVector joint_mean_, joint_m2_;
  double last_outside_band_s_ = 0;
  bool ever_outside_band_ = false, outside_band_now_ = false;
  double last_outside_5pct_s_ = 0;
  bool outside_5pct_now_ = false, ever_outside_5pct_ = false;
  double last_outside_goal_band_s_ = 0;
  bool outside_goal_band_now_ = false, ever_outside_goal_band_ = false;
  double first_t_ = 0;
};

}  // namespace flextune
