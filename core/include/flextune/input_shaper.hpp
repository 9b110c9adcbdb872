// Input shaping of a law's reference (Singer and Seering, "Preshaping command
// inputs to reduce system vibration", ASME J. Dyn. Syst. Meas. Control 112,
// 1990; the extra-insensitive shaper of Singhose, Seering and Singer,
// "Residual vibration reduction using vector diagrams to generate shaped
// inputs", ASME J. Mech. Des. 116, 1994). The reference becomes the sum of
// delayed, scaled copies of the move, sum A_i qd(t - t_i) with sum A_i = 1,
// timed on the natural frequencies and damping ratios of paper eq. 4 (motors
// locked) from the law's own model at the start pose: a model error is a
// frequency error of the shaper.
//
// For one mode of frequency w (rad/s) and damping ratio zeta, with
// K = exp(-zeta pi / sqrt(1 - zeta^2)) and the damped period Td:
//   ZV : A = [1, K] / (1 + K),             t = [0, Td/2]
//   ZVD: A = [1, 2K, K^2] / (1 + K)^2,     t = [0, Td/2, Td]
//   EI : A1, A3 and t2 from Singhose et al.'s fits in (V, zeta), A2 = 1 - A1 - A3,
//        t = [0, t2, Td]; residual vibration V at w, zero at two frequencies around it.
// Two modes: the two shapers convolved (4 or 9 impulses).
#pragma once

#include <memory>
#include <vector>

#include "flextune/controller.hpp"
#include "flextune/trajectory.hpp"

namespace flextune {

enum class ShaperKind { none, zv, zvd, ei };
enum class ShaperModes { both, first };
/// Where the shaper is tuned: the modes at the start pose, at the goal pose
/// (where the residual vibration the shaper is for rings), or scheduled: at
/// every instant those at the pose the unshaped move has then (on the
/// paper's arm, its elbow angle).
enum class ShaperPose { start, goal, scheduled };

struct InputShaperSettings {
  ShaperKind kind = ShaperKind::none;
  ShaperModes modes = ShaperModes::both;
  ShaperPose pose = ShaperPose::start;
  /// EI only: the residual vibration accepted at the design frequency, in (0, 0.2]
  /// where Singhose's fits hold (a ratio, 0.05 = 5 %).
  double vibration_tolerance = 0.05;
};

/// One mode as the shaper sees it.
struct ShaperMode {
  double frequency_rad_per_s = 0;
  double damping_ratio = 0;
};

/// The impulses for one mode, ascending in time, amplitudes summing to 1.
std::vector<ShaperImpulse> design_shaper(ShaperKind kind, const ShaperMode& mode, double vibration_tolerance = 0.05);

/// The convolution of two impulse sequences (a multi-mode shaper).
std::vector<ShaperImpulse> convolve(const std::vector<ShaperImpulse>& a, const std::vector<ShaperImpulse>& b);

/// The modes of eq. 4 for the law's model at link pose q (motors locked),
/// one per joint, ascending: frequencies from det(K^ - A^(q) w^2) = 0 on the
/// law's arm, damping ratios phi' Xi^ phi / (2 w phi' A^ phi) of each mode
/// shape phi (classical damping assumed).
std::vector<ShaperMode> model_modes(const ControllerModel& model, const JointVector& pose_rad);

/// The link pose the shaper is tuned at: the move's start or goal (settings.pose);
/// for a scheduled shaper the goal, whose impulses end the move.
JointVector shaper_tuning_pose(const InputShaperSettings& settings, const PointToPointMove& move);

/// The shaper scheduled along the move: `settings` on the model's modes at each pose.
std::shared_ptr<const ShaperSchedule> shaper_schedule_for_law(const InputShaperSettings& settings,
                                                              const ControllerModel& model);

/// `move` shaped for a law as `settings` say (fixed at a pose, or scheduled); unchanged without a shaper.
PointToPointMove shape_move_for_law(const PointToPointMove& move, const InputShaperSettings& settings,
                                    const ControllerModel& model);

/// The shaper for a law: `settings` on the model's modes at `tuning_pose_rad`.
std::vector<ShaperImpulse> shaper_for_law(const InputShaperSettings& settings, const ControllerModel& model,
                                          const JointVector& tuning_pose_rad);

/// Residual vibration of an impulse sequence applied to a mode (Singer and
/// Seering's V, a ratio: 1 = as much vibration as an unshaped step).
double residual_vibration(const std::vector<ShaperImpulse>& impulses, const ShaperMode& mode);

/// The delay the shaper adds: its last impulse's time (s).
double shaper_delay_s(const std::vector<ShaperImpulse>& impulses);

}  // namespace flextune
