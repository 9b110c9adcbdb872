// Live-protocol messages (api/live-protocol.md) as a client sends them:
// parse_live_command, then what the session does with the result without a
// socket or a simulation. A bad message is refused with a LiveMessageError
// whose error frame (error_message) dumps as the session dumps it; a good
// one yields replies (state, started for a start or an update merged into
// the paper's scenario and validated) that are finite JSON. Any other
// exception, a crash or a leak is a failure.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include "flextune/api/document.hpp"
#include "flextune/api/scenario_json.hpp"
#include "flextune/errors.hpp"
#include "flextune/server/live_messages.hpp"
#include "flextune/server/live_replies.hpp"
#include "fuzz_support.hpp"

namespace flextune::fuzz {
namespace {

namespace live = server::live;

/// The scenario an update is merged into: the paper's comparison.
const nlohmann::json& session_document() {
  static const nlohmann::json document = [] {
    std::ifstream in(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "paper-table4.json");
    return api::parse_json_document(std::string(std::istreambuf_iterator<char>(in), {}));
  }();
  return document;
}

/// What the session sends: live::to_text, which replaces invalid UTF-8 (a
/// parser message quoting the raw bytes of a bad message has some) instead
/// of throwing; the text must be valid JSON again.
void check_frame(const nlohmann::json& message, std::string_view what) {
  require_finite(message, what);
  try {
    if (!nlohmann::json::accept(live::to_text(message))) fail(std::string(what) + " is not valid JSON text");
  } catch (const nlohmann::json::exception& e) {
    fail(std::string(what) + " does not dump: " + e.what());
  }
}

void check_scenario(const nlohmann::json& document, const live::LiveCommand& command) {
  std::optional<ValidatedScenario> scenario;
  try {
    scenario.emplace(api::validated_scenario_from_json(document, repository_robots()));
  } catch (const ValidationError& e) {
    check_frame(live::error_message(command.id, "Invalid update", "the scenario is not valid", e.issues()),
                "error_message(scenario)");
    return;
  }
  const live::PlaybackSpeed speed = command.speed.value_or(live::PlaybackSpeed{});
  try {
    // As LivePlayer does: the run is prepared (its gains resolved), then written.
    check_frame(live::started_message(1, command.id, document, prepare_run(std::move(*scenario)), speed, false),
                "started_message");
  } catch (const ValidationError& e) {
    // A valid scenario whose gains cannot be resolved (eq. 10 gives Kd < 0
    // for a long feedforward tr5): LivePlayer catches this and replies with
    // an error, keeping the run in force (server.LiveProtocol tests it).
    check_frame(live::error_message(command.id, "Invalid update", "the gains cannot be resolved", e.issues()),
                "error_message(gains)");
  }
}

}  // namespace
}  // namespace flextune::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flextune;
  namespace live = server::live;
  live::LiveCommand command;
  try {
    command = live::parse_live_command(fuzz::as_text(data, size));
  } catch (const live::LiveMessageError& e) {
    for (const auto& issue : e.issues()) {
      if (issue.field.empty() || issue.limit.empty()) fuzz::fail("issue without field or limit: " + issue.message());
    }
    fuzz::check_frame(live::error_message(e.id(), "Invalid message", "the message was ignored", e.issues()),
                      "error_message");
    return 0;
  }
  if (command.speed) {
    fuzz::require_finite(command.speed->factor, "speed");
    fuzz::check_frame(live::state_message(command.id, 1, "running", *command.speed), "state_message");
  }
  if (command.scenario) fuzz::check_scenario(*command.scenario, command);
  if (command.patch) {
    nlohmann::json merged = fuzz::session_document();
    merged.merge_patch(*command.patch);
    fuzz::check_scenario(merged, command);
  }
  return 0;
}
