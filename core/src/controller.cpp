#include "flextune/controller.hpp"

#include <string>

#include "flextune/errors.hpp"

namespace flextune {

ControllerModel make_controller_model(const RobotModel& robot, const ModelErrorPercent& e,
                                      double coupling_com_distance_m) {
  ControllerModel m;
  m.arm = make_arm(robot.parameters(), 1 + e.inertia / 100, coupling_com_distance_m);
  m.stiffness = robot.stiffness() * (1 + e.stiffness / 100);
  m.damping = robot.damping() * (1 + e.damping / 100);
  m.dry_friction = robot.dry_friction() * (1 + e.friction / 100);
  m.viscous_friction = robot.viscous_friction() * (1 + e.friction / 100);
  return m;
}

const InertialConstants& ControllerModel::two_link_inertia() const {
  const auto* two_link = dynamic_cast<const TwoLinkPlanarArm*>(arm.get());
  if (two_link == nullptr) {
    throw ValidationError("model.arm", arm ? std::to_string(arm->joint_count()) + " joints" : "none",
                          "must be the paper's two-link planar arm for this law or analysis");
  }
  return two_link->inertia();
}

void check_controller_model(const ControllerModel& model) {
  if (!model.arm) throw ValidationError("model.arm", "none", "must be an arm model");
  const int n = model.joint_count();
  IssueCollector issues;
  issues.check_size("model.stiffness", model.stiffness.size(), n);
  issues.check_size("model.damping", model.damping.size(), n);
  issues.check_size("model.dry_friction", model.dry_friction.size(), n);
  issues.check_size("model.viscous_friction", model.viscous_friction.size(), n);
  issues.throw_if_any();
}

void check_law_inputs(const ControllerModel& model, const JointVector& kp, const JointVector& kd,
                      const PointToPointMove& move) {
  check_controller_model(model);
  const int n = model.joint_count();
  IssueCollector issues;
  issues.check_size("gains.kp", kp.size(), n);
  issues.check_size("gains.kd", kd.size(), n);
  issues.check_size("move.start", move.joint_count(), n);
  issues.throw_if_any();
}

}  // namespace flextune
