// The live protocol's server messages (api/live-protocol.md) as JSON: hello,
// started, frame, finished, state and error. Every number goes through
// api::number_or_null, so no frame carries NaN or infinity.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flextune/errors.hpp"
#include "flextune/scenario.hpp"
#include "flextune/server/live_messages.hpp"
#include "flextune/server/live_run.hpp"
#include "flextune/simulation.hpp"

namespace flextune::server::live {

nlohmann::json hello_message(std::uint64_t session_id);

/// A new run: the scenario in force (the document as merged) and what `run`
/// derived from it (the move, the robot, each law's gains). It only writes.
nlohmann::json started_message(int run_number, const std::string& in_reply_to, const nlohmann::json& document,
                               const PreparedRun& run, const PlaybackSpeed& speed, bool paused);

/// One law's part of a frame.
struct FrameLaw {
  std::string label;
  LawProgress progress;  ///< none: running
  std::vector<Sample> samples;  ///< already decimated
  const Sample* pose = nullptr; ///< the law's latest sample; null before the first
  bool spatial = false;         ///< the robot's tip leaves the x-y plane: frames carry z
  /// The pose's joint positions (ArmModel::joint_positions, base frame, m) at
  /// qd, qe and qe_est, which the page's top and side views draw; empty before the first sample.
  std::vector<Point3> desired_points, link_points, estimate_points;
};

nlohmann::json frame_message(int run, std::uint64_t seq, double t_s, const PlaybackSpeed& speed,
                             std::uint64_t coalesced, const std::vector<FrameLaw>& laws);

nlohmann::json finished_message(int run, const std::vector<LawResult>& results);

/// `state`: idle, running, paused, finished or stopped.
nlohmann::json state_message(const std::string& in_reply_to, int run, const char* state, const PlaybackSpeed& speed);

nlohmann::json error_message(const std::string& in_reply_to, const std::string& title, const std::string& detail,
                             const std::vector<ValidationIssue>& issues);

/// A message as the text of one frame. Invalid UTF-8 (from a value cut in
/// the middle of a character somewhere upstream) is replaced, not thrown.
std::string to_text(const nlohmann::json& message);

/// The speed as the protocol writes it: a number, or "max".
nlohmann::json speed_json(const PlaybackSpeed& speed);

}  // namespace flextune::server::live
