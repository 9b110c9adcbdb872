// Synchronised point-to-point move, q(t) = start + s(tau) (goal - start),
// tau = (t - t0) / T, with one of two rest-to-rest profiles:
//   quintic (paper section 3.3): s = 10 tau^3 - 15 tau^4 + 6 tau^5,
//     peak s' = 15/8, peak |s''| = 10/sqrt(3); the jerk jumps (to 60/T^3) at
//     both ends;
//   septic: s = 35 tau^4 - 84 tau^5 + 70 tau^6 - 20 tau^7, peak s' = 35/16,
//     peak |s''| = 84/(5 sqrt 5); velocity, acceleration and jerk are zero at
//     both ends, so the jerk is continuous and the fourth derivative bounded
//     (it jumps to 840/T^4): what a flatness-based feedforward needs.
// T = max_i max(peak s' |dq_i| / vmax_i, sqrt(peak |s''| |dq_i| / amax_i)),
// so that the slowest joint just reaches its velocity or acceleration limit.
#pragma once

#include <memory>
#include <vector>

#include "flextune/types.hpp"

namespace flextune {

/// Desired joint position, velocity and acceleration at one instant.
/// The reference of every joint at one instant, one entry per joint each.
struct JointReference {
  JointReference() = default;
  /// At rest at zero: `joints` zeros in each.
  explicit JointReference(int joints)
      : q_rad(JointVector::Zero(joints)),
        dq_rad_per_s(JointVector::Zero(joints)),
        ddq_rad_per_s2(JointVector::Zero(joints)),
        d3q_rad_per_s3(JointVector::Zero(joints)),
        d4q_rad_per_s4(JointVector::Zero(joints)) {}
  JointVector q_rad;
  JointVector dq_rad_per_s;
  JointVector ddq_rad_per_s2;
  JointVector d3q_rad_per_s3;  ///< jerk
  JointVector d4q_rad_per_s4;  ///< snap (the fourth derivative)
};

enum class MoveProfile { quintic, septic };

/// One impulse of an input shaper (input_shaper.hpp): the reference is
/// sum amplitude * move(t - delay_s).
struct ShaperImpulse {
  double amplitude = 1;
  double delay_s = 0;  ///< (s)
};

/// An input shaper whose impulses follow the arm's pose (scheduled along the
/// move): the same number of impulses, in the same order, at every pose,
/// smooth in the pose, amplitudes summing to 1.
class ShaperSchedule {
 public:
  virtual ~ShaperSchedule() = default;
  /// The impulses at joint angles `pose_rad`, one per joint.
  [[nodiscard]] virtual std::vector<ShaperImpulse> at_pose(const JointVector& pose_rad) const = 0;
};

class PointToPointMove {
 public:
  /// Any number of joints: the four vectors have one entry per joint.
  /// Throws ValidationError when their sizes differ, a limit is not
  /// positive or the duration is shorter than the limits allow.
  /// `duration_s` <= 0 means "as fast as the limits allow".
  PointToPointMove(const JointVector& start_rad, const JointVector& goal_rad, const JointVector& max_velocity_rad_per_s,
                   const JointVector& max_acceleration_rad_per_s2, double start_time_s = 0.0, double duration_s = 0.0,
                   MoveProfile profile = MoveProfile::quintic);

  [[nodiscard]] int joint_count() const { return static_cast<int>(start_.size()); }

  /// The reference at t: the move, or with shaping the sum of its shifted copies.
  [[nodiscard]] JointReference at(double t_s) const;
  [[nodiscard]] double duration_s() const { return duration_s_; }
  [[nodiscard]] double start_time_s() const { return start_time_s_; }
  /// When the reference reaches the goal: the move's end plus the shaper's delay (s).
  [[nodiscard]] double end_time_s() const { return start_time_s_ + duration_s_ + shaper_delay_s_; }

  /// This move with its reference shaped by `impulses` (amplitudes summing to 1).
  [[nodiscard]] PointToPointMove shaped(std::vector<ShaperImpulse> impulses) const;
  /// This move with its reference shaped by impulses that follow the pose
  /// of the unshaped move at each instant. That pose runs along the line
  /// start + sigma u, u = (goal - start) / max_i |goal_i - start_i|, so one
  /// number, sigma(t) (rad, the farthest-moving joint's travel), places it:
  /// sum A_i(sigma) qd(t - tau_i(sigma)). On the paper's arm A and the modes
  /// depend on q2 alone, so this is the schedule on the elbow angle. The
  /// reference, its rate and its acceleration are exact (the chain rule, with
  /// the schedule's sigma derivatives by central differences); the jerk and snap are not formed
  /// (zero): a law that needs them refuses a scheduled shaper. shaper() then
  /// gives the impulses at the goal, those that end the move.
  [[nodiscard]] PointToPointMove scheduled(std::shared_ptr<const ShaperSchedule> schedule) const;
  [[nodiscard]] bool shaper_is_scheduled() const { return schedule_ != nullptr; }
  [[nodiscard]] const std::vector<ShaperImpulse>& shaper() const { return impulses_; }
  [[nodiscard]] const JointVector& start() const { return start_; }
  [[nodiscard]] const JointVector& goal() const { return goal_; }
  [[nodiscard]] MoveProfile profile() const { return profile_; }

  /// Shortest duration meeting the limits.
  static double minimum_duration(const JointVector& displacement_rad, const JointVector& max_velocity_rad_per_s,
                                 const JointVector& max_acceleration_rad_per_s2,
                                 MoveProfile profile = MoveProfile::quintic);

 private:
  JointVector start_;
  JointVector goal_;
  double start_time_s_;
  double duration_s_;
  MoveProfile profile_;
  std::vector<ShaperImpulse> impulses_;  ///< empty: unshaped
  std::shared_ptr<const ShaperSchedule> schedule_;  ///< null: the impulses are fixed
  double shaper_delay_s_ = 0;

  [[nodiscard]] JointReference unshaped_at(double t_s) const;
  [[nodiscard]] JointReference scheduled_at(double t_s) const;
  /// sum amplitude * unshaped_at(t - delay) and its derivatives up to the snap.
  [[nodiscard]] JointReference at_fixed_impulses(double t_s, const std::vector<ShaperImpulse>& impulses) const;
};

}  // namespace flextune
