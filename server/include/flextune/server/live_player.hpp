// The state of one live session, with no socket: the scenario in force, its
// run, and the playback clock that paces frames (speed, pause, stop). The
// WebSocket session feeds it commands and clock ticks and sends what it
// returns; tests drive it with a clock of their own.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <boost/asio/thread_pool.hpp>
#include <nlohmann/json.hpp>

#include "flextune/arm_model.hpp"
#include "flextune/server/context.hpp"
#include "flextune/server/live_messages.hpp"
#include "flextune/server/live_run.hpp"

namespace flextune::server::live {

enum class PlayerState { idle, running, paused, finished, stopped };
const char* player_state_name(PlayerState state);

class LivePlayer {
 public:
  using Clock = std::chrono::steady_clock;

  LivePlayer(Context& context, boost::asio::thread_pool& workers);

  /// Told (on a worker thread) when the current run has new samples or a
  /// law ends; applies to the runs started after the call.
  void set_progress_listener(LiveRun::ProgressListener on_progress);
  /// Re-arms the listener: call it before tick() after being told.
  void progress_seen();

  /// Applies a command; returns the replies to send (started, state or error).
  std::vector<nlohmann::json> handle(const LiveCommand& command, Clock::time_point now);

  /// Advances the playback clock to `now`; returns a frame when there are
  /// new samples (and `finished` after the last one). `coalesced` is the
  /// number of ticks skipped since the previous call because the client had
  /// not read the previous frame; it is reported in the frame.
  std::vector<nlohmann::json> tick(Clock::time_point now, std::uint64_t coalesced = 0);

  [[nodiscard]] PlayerState state() const { return state_; }
  [[nodiscard]] int run_number() const { return run_number_; }
  [[nodiscard]] int fps() const { return fps_; }
  [[nodiscard]] double playback_time_s() const { return playback_s_; }
  /// True while the current run plays and has sent no frame yet: the
  /// session then sends one as soon as the run reports samples, so an
  /// update shows without waiting for the next frame time.
  [[nodiscard]] bool awaiting_first_frame() const { return state_ == PlayerState::running && frames_in_run_ == 0; }
  /// True when the current run has finished computing (or there is none).
  [[nodiscard]] bool computed() const { return !run_ || run_->computed(); }

 private:
  /// Checks a scenario document for a live run (ValidationError on failure).
  ValidatedScenario scenario_for_live(const nlohmann::json& document) const;
  /// Replaces the run with a new one of `document` from t = 0.
  nlohmann::json start_run(nlohmann::json document, PreparedRun prepared, const std::string& in_reply_to,
                           Clock::time_point now);
  nlohmann::json state_reply(const std::string& in_reply_to) const;

  Context& context_;
  boost::asio::thread_pool& workers_;
  nlohmann::json document_;           ///< the scenario in force, as the client wrote it (merged)
  std::optional<PreparedRun> prepared_;  ///< the same, parsed, validated and prepared (a restart reuses it)
  std::shared_ptr<const ArmModel> arm_;  ///< its robot's links, for the poses' joint positions
  LiveRun::ProgressListener on_progress_;
  std::unique_ptr<LiveRun> run_;
  int run_number_ = 0;
  std::uint64_t seq_ = 0;
  std::uint64_t frames_in_run_ = 0;
  PlayerState state_ = PlayerState::idle;
  PlaybackSpeed speed_;
  int fps_ = LiveLimits::kDefaultFps;
  int max_points_ = LiveLimits::kDefaultPointsPerFrame;
  double playback_s_ = 0;  ///< every sample up to here has been sent (s)
  Clock::time_point last_tick_;
  std::vector<std::optional<Sample>> last_sample_;  ///< per law, for its pose
  std::vector<std::string> labels_;
};

}  // namespace flextune::server::live
