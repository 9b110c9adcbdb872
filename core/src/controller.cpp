#include "flextune/controller.hpp"

#include <stdexcept>

#include "flextune/feedforward_pd_controller.hpp"
#include "flextune/mbc_controller.hpp"
#include "flextune/rigid_controller.hpp"

namespace flextune {

const char* law_name(LawKind kind) {
  switch (kind) {
    case LawKind::mbc: return "mbc";
    case LawKind::rigid: return "rigid";
    case LawKind::feedforward_pd: return "feedforward_pd";
  }
  return "unknown";
}

ControllerModel make_controller_model(const RobotModel& robot, const ModelErrorPercent& e,
                                      double coupling_com_distance_m) {
  ControllerModel m;
  m.inertia = inertial_constants(robot.parameters(), 1 + e.inertia / 100, coupling_com_distance_m);
  m.stiffness = robot.stiffness() * (1 + e.stiffness / 100);
  m.damping = robot.damping() * (1 + e.damping / 100);
  m.dry_friction = robot.dry_friction() * (1 + e.friction / 100);
  m.viscous_friction = robot.viscous_friction() * (1 + e.friction / 100);
  return m;
}

std::unique_ptr<Controller> make_controller(LawKind kind, const ControllerModel& model, const Gains& gains,
                                            const QuinticMove& move, bool implicit_deflection_rate) {
  switch (kind) {
    case LawKind::mbc: return std::make_unique<MbcController>(
          model, gains, move, implicit_deflection_rate ? DeflectionRate::implicit : DeflectionRate::previous_torque);
    case LawKind::rigid: return std::make_unique<RigidController>(model, gains, move);
    case LawKind::feedforward_pd: return std::make_unique<FeedforwardPdController>(model, gains, move);
  }
  throw std::invalid_argument("unknown control law");
}

}  // namespace flextune
