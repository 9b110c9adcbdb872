#include "flextune/prepared_law.hpp"

#include <utility>

namespace flextune {
namespace {

ControllerModel law_model(const Scenario& s, const RobotModel& robot, const FlexibleJointPlant& plant,
                          const LawSettings& law, const ModelErrorPercent& error) {
  ControllerModel m = make_controller_model(robot, error, law.model_coupling_com_distance_m);
  // A discontinuous sign(dq) in a continuous-time right-hand side with dq a
  // state (Jm > 0) would make BDF chatter: use the plant's regularisation.
  if (s.timing.mode == TimingMode::continuous && !plant.reduced_order()) {
    m.sign_velocity_scale = s.plant.dry_friction_velocity_scale_rad_per_s;
  }
  return m;
}

DeflectionRate resolve_deflection_rate(const Scenario& s, const LawSettings& law) {
  switch (law.mbc_deflection_rate) {
    case MbcDeflectionRate::implicit:
      return DeflectionRate::implicit;
    case MbcDeflectionRate::previous_torque:
      return DeflectionRate::previous_torque;
    case MbcDeflectionRate::automatic:
      break;
  }
  return s.timing.mode == TimingMode::continuous ? DeflectionRate::implicit : DeflectionRate::previous_torque;
}

}  // namespace

RobotParameters effective_robot(const Scenario& s) {
  RobotParameters robot = s.robot;
  if (!s.plant.dry_friction) {
    for (auto& j : robot.joints) j.dry_friction_N_m = 0;
  }
  return robot;
}

std::unique_ptr<Controller> build_law_controller(const Scenario& s, const LawSettings& law,
                                                 const ControllerModel& model, const Gains& gains,
                                                 const PointToPointMove& move, DeflectionRate deflection_rate,
                                                 std::span<const double> parameters) {
  auto controller = make_controller(law.kind, model, gains, move, deflection_rate, parameters);
  if (law.notch.frequency_Hz.maxCoeff() <= 0) return controller;
  const double period_s = s.timing.mode == TimingMode::sampled ? 1.0 / s.timing.rate_Hz : 0.0;
  return with_notch(std::move(controller), law.notch, period_s);
}

PreparedLaw prepare_law(const Scenario& s, size_t law_index) {
  RobotModel robot(effective_robot(s));
  FlexibleJointPlant plant(robot, s.plant);
  PointToPointMove move = resolve_move(s, robot);
  const LawSettings& law = s.laws[law_index];
  const ModelErrorPercent error = resolve_model_error(s, law);
  ControllerModel model = law_model(s, robot, plant, law, error);
  const Gains gains = resolve_gains(law, model, move, "laws[" + std::to_string(law_index) + "]");
  // The gain rule sees the move as given; the law follows it shaped.
  move = shape_move_for_law(move, law.input_shaper, model);
  const DeflectionRate deflection_rate = resolve_deflection_rate(s, law);
  std::vector<double> parameters = resolve_law_parameters(law);
  auto controller = build_law_controller(s, law, model, gains, move, deflection_rate, parameters);
  return PreparedLaw{std::move(robot), std::move(plant), std::move(move), law,  error, std::move(model), gains,
                     std::move(parameters), deflection_rate, std::move(controller), law_label(law)};
}

}  // namespace flextune
