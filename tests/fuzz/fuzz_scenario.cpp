// Scenario documents as the CLI, the server and the presets read them:
// parse_json_document, scenario_from_json (structure, validate_scenario,
// resolve_move), then resolve_gains for every law. A document is either
// refused with a ValidationError whose every issue names a field and a
// limit, or accepted; an accepted one must write back as finite JSON that
// parses again to the same document (what a saved preset relies on), and
// its laws run briefly without producing a non-finite number. Any other
// exception, a crash or a leak is a failure.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "flextune/api/document.hpp"
#include "flextune/api/result_json.hpp"
#include "flextune/api/scenario_json.hpp"
#include "flextune/errors.hpp"
#include "flextune/simulation.hpp"
#include "fuzz_support.hpp"

namespace flextune::fuzz {
namespace {

/// Simulated time and wall-clock budget of the short run (s): enough for a
/// few hundred control ticks, short enough for thousands of inputs a minute.
constexpr double kShortRun_s = 0.01;
constexpr double kShortRunBudget_s = 0.2;
constexpr long kShortRunMaxSteps = 20000;

void require_named_issues(const ValidationError& e, std::string_view where) {
  if (e.issues().empty()) fail(std::string(where) + ": ValidationError without issues");
  for (const auto& issue : e.issues()) {
    if (issue.field.empty() || issue.limit.empty()) fail(std::string(where) + ": issue without field or limit: " + issue.message());
  }
}

void check_gains(const Scenario& s) {
  const RobotModel robot(s.robot);
  const PointToPointMove move = resolve_move(s, robot);
  for (std::size_t i = 0; i < s.laws.size(); ++i) {
    const LawSettings& law = s.laws[i];
    const ControllerModel model =
        make_controller_model(robot, resolve_model_error(s, law), law.model_coupling_com_distance_m);
    const std::string field = "laws[" + std::to_string(i) + "]";
    try {
      const Gains gains = resolve_gains(law, model, move, field);
      for (int j = 0; j < 2; ++j) {
        require_finite(gains.kp[j], field + ".kp");
        require_finite(gains.kd[j], field + ".kd");
      }
    } catch (const ValidationError& e) {
      require_named_issues(e, "resolve_gains");  // e.g. a negative Kd from eq. 10
    }
  }
}

void check_round_trip(const Scenario& s) {
  const nlohmann::json written = api::scenario_to_json(s);
  require_finite(written, "scenario_to_json");
  Scenario again;
  try {
    again = api::scenario_from_json(written, {});
  } catch (const ValidationError& e) {
    fail("an accepted scenario does not parse back: " + std::string(e.what()));
  }
  if (api::scenario_to_json(again) != written) fail("scenario_to_json(scenario_from_json(j)) != j");
}

/// The first law for a few milliseconds of simulated time, bounded in steps
/// and wall-clock time: whatever the parameters, it ends ok or diverged.
void check_short_run(Scenario s) {
  s.duration_s = std::min(s.duration_s, kShortRun_s);
  s.wall_clock_budget_s = kShortRunBudget_s;
  s.integrator.max_steps = std::min(s.integrator.max_steps, kShortRunMaxSteps);
  s.output_period_s = std::min(s.output_period_s, s.duration_s);
  LawResult result;
  try {
    result = simulate_law(s, 0, {});
  } catch (const ValidationError& e) {
    require_named_issues(e, "simulate_law");  // the shortened run broke a rule (e.g. the move's start)
    return;
  }
  require_finite(api::law_result_to_json(result, true), "law_result_to_json");
}

}  // namespace
}  // namespace flextune::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flextune;
  Scenario scenario;
  try {
    const nlohmann::json document = api::parse_json_document(fuzz::as_text(data, size));
    scenario = api::scenario_from_json(document, fuzz::repository_robots());
  } catch (const ValidationError& e) {
    fuzz::require_named_issues(e, "scenario_from_json");
    return 0;
  }
  fuzz::check_gains(scenario);
  fuzz::check_round_trip(scenario);
  if (!scenario.laws.empty()) fuzz::check_short_run(scenario);
  return 0;
}
