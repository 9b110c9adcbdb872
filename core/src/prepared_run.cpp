#include "flextune/prepared_run.hpp"

#include <utility>

#include "flextune/arm_model.hpp"
#include "flextune/prepared_law.hpp"

namespace flextune {

PreparedRun prepare_run(ValidatedScenario validated) {
  const Scenario& s = *validated;
  RobotModel robot(s.robot);
  PointToPointMove move = resolve_move(s, robot);
  const auto arm = make_arm(robot.parameters());
  const Point3 start_tip = arm->tip_position(move.start());
  const Point3 goal_tip = arm->tip_position(move.goal());
  std::vector<PreparedLawSummary> laws;
  laws.reserve(s.laws.size());
  for (size_t i = 0; i < s.laws.size(); ++i) {
    // The law as its run prepares it: the same model, hence the same gains.
    const PreparedLaw law = prepare_law(s, i);
    laws.push_back({law.label, law.law, law.error, law.gains});
  }
  return PreparedRun{std::move(validated), std::move(robot), std::move(move), start_tip, goal_tip, arm->spatial(),
                     std::move(laws)};
}

}  // namespace flextune
