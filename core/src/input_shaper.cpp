#include "flextune/input_shaper.hpp"

#include <algorithm>
#include <cmath>

#include "flextune/modal.hpp"

namespace flextune {
namespace {

/// exp(-zeta pi / sqrt(1 - zeta^2)): the decay over half a damped period.
double half_period_decay(double zeta) { return std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta)); }

double damped_period_s(const ShaperMode& m) {
  return 2 * kPi / (m.frequency_rad_per_s * std::sqrt(1 - m.damping_ratio * m.damping_ratio));
}

}  // namespace

std::vector<ShaperImpulse> design_shaper(ShaperKind kind, const ShaperMode& mode, double v) {
  const double zeta = std::clamp(mode.damping_ratio, 0.0, 0.9);  // underdamped: the shapers' premise
  const double td = damped_period_s({mode.frequency_rad_per_s, zeta});
  const double k = half_period_decay(zeta);
  switch (kind) {
    case ShaperKind::none: return {};
    case ShaperKind::zv: return {{1 / (1 + k), 0}, {k / (1 + k), td / 2}};
    case ShaperKind::zvd: {
      const double d = (1 + k) * (1 + k);
      return {{1 / d, 0}, {2 * k / d, td / 2}, {k * k / d, td}};
    }
    case ShaperKind::ei: {
      // Singhose, Seering and Singer (1994), fits in V and zeta.
      const double z2 = zeta * zeta, z3 = z2 * zeta;
      const double a1 = 0.24968 + 0.24961 * v + 0.80008 * zeta + 1.23328 * v * zeta + 0.49599 * z2 + 3.17316 * v * z2;
      const double a3 = 0.25149 + 0.21474 * v - 0.83249 * zeta + 1.41498 * v * zeta + 0.85181 * z2 - 4.90094 * v * z2;
      const double t2 = (0.49990 + 0.46159 * v * zeta + 4.26169 * v * z2 + 1.75601 * v * z3 + 8.57843 * v * v * zeta -
                         108.644 * v * v * z2 + 336.989 * v * v * z3) *
                        td;
      return {{a1, 0}, {1 - a1 - a3, t2}, {a3, td}};
    }
  }
  return {};
}

namespace {

/// The two modes' shapers combined in a fixed order (a's impulse, then b's), unsorted:
/// a schedule's impulses keep their places as q2 moves, where sorting by time could swap two.
std::vector<ShaperImpulse> combined_in_order(const std::vector<ShaperImpulse>& a, const std::vector<ShaperImpulse>& b) {
  std::vector<ShaperImpulse> out;
  for (const auto& x : a) {
    for (const auto& y : b) out.push_back({x.amplitude * y.amplitude, x.delay_s + y.delay_s});
  }
  return out;
}

}  // namespace

std::vector<ShaperImpulse> convolve(const std::vector<ShaperImpulse>& a, const std::vector<ShaperImpulse>& b) {
  std::vector<ShaperImpulse> out = combined_in_order(a, b);
  std::sort(out.begin(), out.end(), [](const auto& l, const auto& r) { return l.delay_s < r.delay_s; });
  return out;
}

std::vector<ShaperMode> model_modes(const ControllerModel& model, const JointVector& pose) {
  const JointMatrix a = model.arm->mass_matrix(pose);
  const ArmModes modal = locked_motor_modes(*model.arm, model.stiffness, pose);  // with gravity's stiffness
  std::vector<ShaperMode> modes(static_cast<size_t>(modal.frequencies_Hz.size()));
  for (size_t i = 0; i < modes.size(); ++i) {
    const JointVector phi = modal.mode_shapes.col(static_cast<Eigen::Index>(i));
    const double w = 2 * kPi * modal.frequencies_Hz(static_cast<Eigen::Index>(i));
    modes[i].frequency_rad_per_s = w;
    modes[i].damping_ratio = phi.dot(model.damping.cwiseProduct(phi)) / (2 * w * phi.dot(a * phi));
  }
  return modes;
}

JointVector shaper_tuning_pose(const InputShaperSettings& s, const PointToPointMove& move) {
  return s.pose == ShaperPose::start ? move.start() : move.goal();
}

namespace {

/// The shaper on the law model's modes at each pose.
class ModalShaperSchedule final : public ShaperSchedule {
 public:
  ModalShaperSchedule(InputShaperSettings settings, ControllerModel model)
      : settings_(settings), model_(std::move(model)) {}

  [[nodiscard]] std::vector<ShaperImpulse> at_pose(const JointVector& pose_rad) const override {
    const auto modes = model_modes(model_, pose_rad);
    std::vector<ShaperImpulse> impulses = design_shaper(settings_.kind, modes[0], settings_.vibration_tolerance);
    if (settings_.modes == ShaperModes::both) {
      impulses = combined_in_order(impulses, design_shaper(settings_.kind, modes[1], settings_.vibration_tolerance));
    }
    return impulses;
  }

 private:
  InputShaperSettings settings_;
  ControllerModel model_;
};

}  // namespace

std::shared_ptr<const ShaperSchedule> shaper_schedule_for_law(const InputShaperSettings& settings,
                                                              const ControllerModel& model) {
  return std::make_shared<ModalShaperSchedule>(settings, model);
}

PointToPointMove shape_move_for_law(const PointToPointMove& move, const InputShaperSettings& settings,
                                    const ControllerModel& model) {
  if (settings.kind == ShaperKind::none) return move;
  if (settings.pose == ShaperPose::scheduled) return move.scheduled(shaper_schedule_for_law(settings, model));
  return move.shaped(shaper_for_law(settings, model, shaper_tuning_pose(settings, move)));
}

std::vector<ShaperImpulse> shaper_for_law(const InputShaperSettings& s, const ControllerModel& model,
                                          const JointVector& tuning_pose) {
  if (s.kind == ShaperKind::none) return {};
  const auto modes = model_modes(model, tuning_pose);
  std::vector<ShaperImpulse> impulses = design_shaper(s.kind, modes[0], s.vibration_tolerance);
  if (s.modes == ShaperModes::both) impulses = convolve(impulses, design_shaper(s.kind, modes[1], s.vibration_tolerance));
  return impulses;
}

double residual_vibration(const std::vector<ShaperImpulse>& impulses, const ShaperMode& m) {
  if (impulses.empty()) return 1;
  const double zeta = m.damping_ratio, w = m.frequency_rad_per_s, wd = w * std::sqrt(1 - zeta * zeta);
  const double t_last = shaper_delay_s(impulses);
  double c = 0, s = 0;
  for (const auto& i : impulses) {
    // Each impulse's vibration, decayed to the last impulse (the common reference time).
    const double weight = i.amplitude * std::exp(-zeta * w * (t_last - i.delay_s));
    c += weight * std::cos(wd * i.delay_s);
    s += weight * std::sin(wd * i.delay_s);
  }
  return std::hypot(c, s);
}

double shaper_delay_s(const std::vector<ShaperImpulse>& impulses) {
  double t = 0;
  for (const auto& i : impulses) t = std::max(t, i.delay_s);
  return t;
}

}  // namespace flextune
