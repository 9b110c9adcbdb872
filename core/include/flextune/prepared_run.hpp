// A validated scenario made ready for every consumer (issue 14 point 1): the
// robot, the resolved move and its tips, and per law what it will use (label,
// settings, model errors, gains), derived once. `simulate` runs it, and the
// live session's `started` reply and a result's header are written from it,
// so the JSON writers only write. Each law's controller is built where the
// law runs: controllers hold state, so one run cannot share them.
#pragma once

#include <string>
#include <vector>

#include "flextune/controller.hpp"
#include "flextune/robot.hpp"
#include "flextune/scenario.hpp"
#include "flextune/trajectory.hpp"

namespace flextune {

/// What one law of a prepared run will use.
struct PreparedLawSummary {
  std::string label;          ///< its label, or its name
  LawSettings settings;       ///< as the scenario gave it
  ModelErrorPercent error;    ///< its own errors, or the scenario's
  Gains gains;                ///< explicit, or from tr5_s with its model (as the run resolves them)
};

struct PreparedRun {
  ValidatedScenario scenario;
  RobotModel robot;           ///< the scenario's robot
  PointToPointMove move;      ///< the move as given (a law with an input shaper follows it shaped)
  Point3 start_tip_m = Point3::Zero();  ///< the tip at the move's start (m)
  Point3 goal_tip_m = Point3::Zero();   ///< at its goal (m)
  bool spatial = false;                 ///< its tip can leave the base's x-y plane (ArmModel::spatial)
  std::vector<PreparedLawSummary> laws;
};

/// Derives everything from `scenario` once; ValidationError when a law's
/// gains cannot be resolved (eq. 10 needs a11 and c11 it cannot get).
PreparedRun prepare_run(ValidatedScenario scenario);

}  // namespace flextune
