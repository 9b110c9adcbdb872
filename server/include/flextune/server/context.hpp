// What the handlers share: the settings, the robots, the presets and the
// admission counter for simulations. One per server; handlers receive it by
// reference, tests build one without any socket.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "flextune/api/scenario_json.hpp"
#include "flextune/run_control.hpp"
#include "flextune/server/live_load.hpp"
#include "flextune/server/preset_store.hpp"
#include "flextune/server/result_cache.hpp"
#include "flextune/server/simulation_slots.hpp"

namespace flextune::server {

/// Connections over max_connections being read and answered 503 at once;
/// each holds its descriptor for at most kRefusalReadTimeout.
inline constexpr std::size_t kMaxConnectionRefusals = 64;
inline constexpr std::chrono::seconds kRefusalReadTimeout{2};
/// File descriptors the server needs beside its connections: the listener,
/// stdio, the event loop's, files read (static, presets) and written.
inline constexpr std::size_t kDescriptorsBesideConnections = 64;

struct ServerSettings {
  std::string host = "127.0.0.1";  ///< address to bind; loopback unless told otherwise
  unsigned short port = 8080;      ///< 0: any free port (read it back with Server::port())
  std::filesystem::path presets_dir;  ///< built-in presets (*.json) and robots/ below it
  std::filesystem::path data_dir;     ///< user presets go to <data_dir>/presets; empty: read-only
  std::filesystem::path web_dir;      ///< static files
  /// The repository's docs/, served read-only under /docs/ (the page links
  /// the reproduction report); empty: not served.
  std::filesystem::path docs_dir;
  unsigned threads = 2;               ///< I/O threads and simulation workers (each)
  std::size_t max_concurrent_simulations = 0;  ///< 0: 2 x threads
  /// Wall-clock budget of each simulated law (s); a request asking for none
  /// or more gets this one.
  double simulation_budget_s = 10.0;
  /// Wall-clock budget of a whole request (s): every law, scenario and sweep
  /// point of one POST shares it (RunControl); 0: none.
  double request_budget_s = 60.0;
  std::chrono::seconds io_timeout{30};  ///< each read and each write (s)
  bool log_requests = true;
  /// Allows a --host beyond loopback (then access_token is required); see access_token.hpp.
  bool expose = false;
  /// Non-empty: every /api request needs "Authorization: Bearer <token>".
  std::string access_token;
  std::size_t max_live_sessions = 32;  ///< WebSocket live sessions at once; one more gets 503
  /// HTTP and live connections open at once, each holding a file
  /// descriptor. One more is read and answered 503 (at most
  /// kMaxConnectionRefusals at a time, closed unanswered beyond); keep it
  /// below the open-file limit less kMaxConnectionRefusals and
  /// kDescriptorsBesideConnections (flextune serve checks).
  std::size_t max_connections = 1000;
  /// Recent POST /simulations responses kept (bytes; 0: none), see result_cache.hpp.
  std::size_t simulation_cache_bytes = 64u << 20;
  /// Origins allowed to open a live session besides the page's own
  /// ("http://host:port", compared exactly).
  std::vector<std::string> allowed_origins;

  [[nodiscard]] std::size_t simulation_capacity() const {
    return max_concurrent_simulations ? max_concurrent_simulations : 2 * static_cast<std::size_t>(threads);
  }
};

struct Context {
  explicit Context(ServerSettings server_settings);

  ServerSettings settings;
  api::RobotResolver robots;
  PresetStore presets;
  SimulationSlots simulation_slots;
  SimulationSlots analysis_slots;  ///< POST /analysis running or queued (simulation_capacity())
  SimulationSlots live_slots;  ///< places for live sessions (max_live_sessions)
  SimulationSlots connection_slots;  ///< places for open HTTP and live connections (max_connections)
  SimulationSlots refusal_slots;     ///< connections over the cap being answered 503 (kMaxConnectionRefusals)
  SimulationSlots preset_write_slots;  ///< preset PUTs and DELETEs running or queued (kMaxQueuedPresetWrites)
  ResultCache simulation_cache;  ///< recent simulation responses (simulation_cache_bytes)
  /// Hands a sweep's extra tasks to the server's worker pool (set by
  /// Server); empty (a Context without a server): the sweep's own threads.
  TaskPoster post_work;
  live::LiveLoad live_load;  ///< live laws waiting and computing, for /health
  std::shared_ptr<spdlog::logger> log;
};

}  // namespace flextune::server
