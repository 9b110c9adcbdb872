#include "flextune/server/context.hpp"

#include <spdlog/sinks/stdout_sinks.h>

#include "flextune/api/robot_directory.hpp"
#include "flextune/server/router.hpp"

namespace flextune::server {

Context::Context(ServerSettings server_settings)
    : settings(std::move(server_settings)),
      robots(api::robots_from_directory(settings.presets_dir / "robots")),
      presets(settings.presets_dir, settings.data_dir.empty() ? std::filesystem::path() : settings.data_dir / "presets"),
      simulation_slots(settings.simulation_capacity()),
      analysis_slots(settings.simulation_capacity()),
      live_slots(settings.max_live_sessions),
      connection_slots(settings.max_connections),
      refusal_slots(kMaxConnectionRefusals),
      preset_write_slots(kMaxQueuedPresetWrites),
      simulation_cache(settings.simulation_cache_bytes),
      // Not registered with spdlog's registry, so several servers (tests) can coexist.
      log(std::make_shared<spdlog::logger>("http", std::make_shared<spdlog::sinks::stderr_sink_mt>())) {
  log->set_pattern("%Y-%m-%dT%H:%M:%S.%e %l %v");
  log->set_level(settings.log_requests ? spdlog::level::info : spdlog::level::warn);
}

}  // namespace flextune::server
