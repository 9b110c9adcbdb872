// The live protocol's messages (api/live-protocol.md): the client's commands
// parsed and checked into LiveCommand, with no socket and no simulation, so
// the parser can be unit-tested and fuzzed on its own.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "flextune/errors.hpp"

namespace flextune::server::live {

inline constexpr int kProtocolVersion = 1;

/// The protocol's limits, sent to the client in `hello`.
struct LiveLimits {
  static constexpr int kMinFps = 30;
  static constexpr int kMaxFps = 60;
  static constexpr int kDefaultFps = 50;
  static constexpr double kMinSpeed = 0.1;  ///< times real time
  static constexpr double kMaxSpeed = 10.0; ///< times real time
  static constexpr int kMinPointsPerFrame = 2;
  static constexpr int kMaxPointsPerFrame = 200;
  static constexpr int kDefaultPointsPerFrame = 20;
  /// duration_s / output_period_s of a live scenario (30 s at the default
  /// 1 ms), and that times its laws: a session's sample buffers hold at most
  /// kMaxSamplesPerSession samples of 136 bytes (13.1 MB) for two joints, whatever the
  /// number of laws (32 sessions of 16 laws reached 1.9 GB when only the law
  /// was bounded). Samples are dropped once sent.
  static constexpr double kMaxSamplesPerLaw = 30000;
  static constexpr double kMaxSamplesPerSession = 96000;
  static constexpr std::size_t kMaxMessageBytes = std::size_t{1} << 20;
  static constexpr std::size_t kMaxIdLength = 64;
};

enum class CommandKind { start, update, pause, resume, restart, stop, speed };

/// How fast the playback clock runs.
struct PlaybackSpeed {
  bool as_fast_as_possible = false;
  double factor = 1.0;  ///< times real time, in [kMinSpeed, kMaxSpeed]; ignored when as fast as possible
};

/// One client message, checked.
struct LiveCommand {
  CommandKind kind = CommandKind::pause;
  std::string id;                           ///< echoed as in_reply_to; empty: none
  std::optional<nlohmann::json> scenario;   ///< start: an inline scenario document
  std::optional<std::string> preset;        ///< start: a preset's name instead
  std::optional<nlohmann::json> patch;      ///< update: a JSON Merge Patch (RFC 7386) of the scenario
  std::optional<PlaybackSpeed> speed;       ///< speed (required) and start (optional)
  std::optional<int> fps;                   ///< start: frames a second
  std::optional<int> max_points_per_frame;  ///< start: samples per law per frame
};

/// A bad client message: every issue, and the message's id when it could be
/// read (so the error frame can answer it).
class LiveMessageError : public ValidationError {
 public:
  LiveMessageError(std::vector<ValidationIssue> issues, std::string id)
      : ValidationError(std::move(issues)), id_(std::move(id)) {}
  [[nodiscard]] const std::string& id() const { return id_; }

 private:
  std::string id_;
};

/// Parses one text frame. Throws LiveMessageError naming the key, the value
/// and the rule for invalid JSON, a wrong `v`, an unknown `type` or key, or
/// a value out of range. The scenario and patch are checked later, against
/// the session's scenario.
LiveCommand parse_live_command(std::string_view text);

const char* command_name(CommandKind kind);

}  // namespace flextune::server::live
