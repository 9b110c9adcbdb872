// One law of a scenario made ready to run or to analyse: the robot as
// simulated, its plant, the resolved move, and the law's model errors, model,
// gains and controller, built once from a validated scenario. The simulation
// (simulation.cpp) and the linear analysis (linearization.hpp) take it, so
// both see the same law with the same gains (issue 14 point 1's seam).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "flextune/controller.hpp"
#include "flextune/plant.hpp"
#include "flextune/robot.hpp"
#include "flextune/scenario.hpp"
#include "flextune/trajectory.hpp"

namespace flextune {

struct PreparedLaw {
  RobotModel robot;             ///< as simulated: Coulomb friction zeroed when plant.dry_friction is off
  FlexibleJointPlant plant;
  PointToPointMove move;
  LawSettings law;
  ModelErrorPercent error;      ///< the law's own errors, or the scenario's
  ControllerModel model;
  Gains gains;                  ///< explicit, or from tr5_s with `model`
  std::vector<double> parameters;  ///< the law's parameters in its registry order, defaults filled in
  DeflectionRate deflection_rate = DeflectionRate::implicit;  ///< MBC's dd^/dt, resolved from the setting
  std::unique_ptr<Controller> controller;
  std::string label;            ///< the law's label, or its name
};

/// The robot of a scenario as simulated (no Coulomb friction when
/// plant.dry_friction is off).
RobotParameters effective_robot(const Scenario& scenario);

/// The controller of `law` in `scenario`: the registered law with its
/// parameters, behind its notch filter when it has one.
std::unique_ptr<Controller> build_law_controller(const Scenario& scenario, const LawSettings& law,
                                                 const ControllerModel& model, const Gains& gains,
                                                 const PointToPointMove& move, DeflectionRate deflection_rate,
                                                 std::span<const double> parameters);

/// Law `law_index` of `scenario`, which the caller has validated.
PreparedLaw prepare_law(const Scenario& scenario, size_t law_index);

}  // namespace flextune
