#include "flextune/controller.hpp"

namespace flextune {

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

}  // namespace flextune
