// Preset documents: each input is tried as a robot file (presets/robots/*.json,
// robot_from_json) and as the body of PUT /api/v1/presets/{name} through the
// server's router. A robot is refused with named issues or accepted and
// written back as finite JSON that reads to the same robot. The PUT answers
// 400, 415 or 422 with a problem+json body for a bad document, and 503 (this
// server has no data folder, so nothing touches the disk) for a good one;
// never 500. What the store would save (the document re-dumped) must again
// be an accepted scenario, so a restart finds every preset valid.
#include <cstddef>
#include <cstdint>

#include "flextune/api/document.hpp"
#include "flextune/api/robot_json.hpp"
#include "flextune/api/scenario_json.hpp"
#include "flextune/errors.hpp"
#include "flextune/robot.hpp"
#include "flextune/server/context.hpp"
#include "flextune/server/router.hpp"
#include "fuzz_support.hpp"

namespace flextune::fuzz {
namespace {

using server::http::status;

server::Context& read_only_server() {
  static server::Context context = [] {
    server::ServerSettings settings;
    settings.presets_dir = FLEXTUNE_PRESET_DIR;
    settings.web_dir = FLEXTUNE_WEB_DIR;
    settings.log_requests = false;
    return server::Context(settings);
  }();
  return context;
}

void check_robot(const nlohmann::json& document) {
  RobotParameters robot;
  try {
    robot = api::robot_from_json(document);
  } catch (const ValidationError& e) {
    for (const auto& issue : e.issues()) {
      if (issue.field.empty() || issue.limit.empty()) fail("robot issue without field or limit: " + issue.message());
    }
    return;
  }
  const RobotModel model(robot);  // validated parameters must build a model
  const nlohmann::json written = api::robot_to_json(robot);
  require_finite(written, "robot_to_json");
  try {
    if (api::robot_to_json(api::robot_from_json(written)) != written) fail("robot_to_json round trip differs");
  } catch (const ValidationError& e) {
    fail("an accepted robot does not parse back: " + std::string(e.what()));
  }
}

void check_put(std::string_view text, bool valid_scenario) {
  server::Request request(server::http::verb::put, "/api/v1/presets/fuzz", 11);
  request.set(server::http::field::content_type, "application/json");
  request.body() = std::string(text);
  request.prepare_payload();
  const server::Response response = server::handle_request(request, read_only_server());
  const status s = response.result();
  if (s == status::internal_server_error) fail("PUT answered 500: " + response.body());
  if (valid_scenario != (s == status::service_unavailable)) {
    fail("PUT answered " + std::to_string(response.result_int()) + " for a document the api " +
         (valid_scenario ? "accepts" : "refuses"));
  }
  if (!nlohmann::json::accept(response.body())) fail("PUT's answer is not JSON: " + response.body());
}

}  // namespace
}  // namespace flextune::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flextune;
  const std::string_view text = fuzz::as_text(data, size);
  nlohmann::json document;
  try {
    document = api::parse_json_document(text);
  } catch (const ValidationError&) {
    fuzz::check_put(text, false);
    return 0;
  }
  fuzz::check_robot(document);
  bool valid_scenario = true;
  try {
    (void)api::scenario_from_json(document, fuzz::repository_robots());
  } catch (const ValidationError&) {
    valid_scenario = false;
  }
  fuzz::check_put(text, valid_scenario);
  if (valid_scenario) {
    // As PresetStore saves it (preset_handlers.cpp) and a restart reads it.
    const std::string stored = document.dump(2) + "\n";
    try {
      (void)api::scenario_from_json(api::parse_json_document(stored), fuzz::repository_robots());
    } catch (const ValidationError& e) {
      fuzz::fail("a stored preset would not load after a restart: " + std::string(e.what()));
    }
  }
  return 0;
}
