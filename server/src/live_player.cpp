#include "flextune/server/live_player.hpp"

#include <algorithm>

#include "flextune/api/document.hpp"
#include "flextune/arm_model.hpp"
#include "flextune/server/live_replies.hpp"
#include "flextune/server/series_decimation.hpp"
#include "scenario_input.hpp"

namespace flextune::server::live {

namespace {

using nlohmann::json;

json invalid_scenario_error(const std::string& in_reply_to, const std::string& title, const std::string& detail,
                            const ValidationError& e) {
  return error_message(in_reply_to, title, detail, e.issues());
}

}  // namespace

const char* player_state_name(PlayerState state) {
  switch (state) {
    case PlayerState::idle:
      return "idle";
    case PlayerState::running:
      return "running";
    case PlayerState::paused:
      return "paused";
    case PlayerState::finished:
      return "finished";
    case PlayerState::stopped:
      return "stopped";
  }
  return "idle";
}

LivePlayer::LivePlayer(Context& context, boost::asio::thread_pool& workers) : context_(context), workers_(workers) {}

void LivePlayer::set_progress_listener(LiveRun::ProgressListener on_progress) { on_progress_ = std::move(on_progress); }

void LivePlayer::progress_seen() {
  if (run_) run_->progress_seen();
}

ValidatedScenario LivePlayer::scenario_for_live(const json& document) const {
  ValidatedScenario validated = scenario_from_request_json(document, context_);
  const Scenario& scenario = *validated;
  const double samples = scenario.duration_s / scenario.output_period_s;
  const auto laws = static_cast<double>(scenario.laws.size());
  if (samples > LiveLimits::kMaxSamplesPerLaw) {
    throw ValidationError("duration_s", format_number(scenario.duration_s),
                          "must be at most " + format_number(LiveLimits::kMaxSamplesPerLaw * scenario.output_period_s) +
                              " s in a live session with output_period_s = " + format_number(scenario.output_period_s) +
                              " (at most " + format_number(LiveLimits::kMaxSamplesPerLaw) + " samples per law)");
  }
  if (samples * laws > LiveLimits::kMaxSamplesPerSession) {
    throw ValidationError("duration_s", format_number(scenario.duration_s),
                          "must be at most " +
                              format_number(LiveLimits::kMaxSamplesPerSession / laws * scenario.output_period_s) +
                              " s in a live session of " + format_number(laws) + " laws with output_period_s = " +
                              format_number(scenario.output_period_s) + " (at most " +
                              format_number(LiveLimits::kMaxSamplesPerSession) + " samples per session)");
  }
  return validated;
}

json LivePlayer::start_run(json document, PreparedRun prepared, const std::string& in_reply_to, Clock::time_point now) {
  json started = started_message(run_number_ + 1, in_reply_to, document, prepared, speed_,
                                 state_ == PlayerState::paused);
  run_.reset();  // cancels the previous computation
  ++run_number_;
  document_ = std::move(document);
  prepared_ = std::move(prepared);
  arm_ = make_arm(prepared_->robot.parameters());
  run_ = std::make_unique<LiveRun>(prepared_->scenario, workers_, context_.live_load, on_progress_);
  labels_.clear();
  for (const auto& law : started["laws"]) labels_.push_back(law["label"].get<std::string>());
  last_sample_.assign(prepared_->laws.size(), std::nullopt);
  playback_s_ = 0;
  frames_in_run_ = 0;
  last_tick_ = now;
  if (state_ != PlayerState::paused) state_ = PlayerState::running;
  return started;
}

json LivePlayer::state_reply(const std::string& in_reply_to) const {
  return state_message(in_reply_to, run_number_, player_state_name(state_), speed_);
}

std::vector<json> LivePlayer::handle(const LiveCommand& command, Clock::time_point now) {
  const std::string& id = command.id;
  try {
    switch (command.kind) {
      case CommandKind::start: {
        json document;
        if (command.preset) {
          const auto preset = context_.presets.find(*command.preset);
          if (!preset) {
            return {error_message(id, "Unknown preset", "no preset named \"" + *command.preset + "\"",
                                  {{"preset", *command.preset, "must name a preset (GET /api/v1/presets lists them)"}})};
          }
          document = api::parse_json_document(preset->content, "preset");
        } else {
          document = *command.scenario;
        }
        // Prepared first: a law whose gains cannot be resolved must not replace the run in force.
        PreparedRun prepared = prepare_run(scenario_for_live(document));
        if (command.speed) speed_ = *command.speed;
        if (command.fps) fps_ = *command.fps;
        if (command.max_points_per_frame) max_points_ = *command.max_points_per_frame;
        if (state_ == PlayerState::paused) state_ = PlayerState::running;  // a start plays
        return {start_run(std::move(document), std::move(prepared), id, now)};
      }
      case CommandKind::update: {
        if (!prepared_) {
          return {error_message(id, "Nothing to update", "no scenario yet: send start first",
                                {{"type", "\"update\"", "must follow a start"}})};
        }
        json merged = document_;
        merged.merge_patch(*command.patch);
        try {
          PreparedRun prepared = prepare_run(scenario_for_live(merged));
          return {start_run(std::move(merged), std::move(prepared), id, now)};
        } catch (const ValidationError& e) {
          return {invalid_scenario_error(id, "Invalid update", "the scenario after this patch is not valid; the current run goes on", e)};
        }
      }
      case CommandKind::restart:
        if (!prepared_) {
          return {error_message(id, "Nothing to restart", "no scenario yet: send start first",
                                {{"type", "\"restart\"", "must follow a start"}})};
        }
        return {start_run(document_, *prepared_, id, now)};
      case CommandKind::pause:
        if (state_ == PlayerState::running) state_ = PlayerState::paused;
        return {state_reply(id)};
      case CommandKind::resume:
        if (state_ == PlayerState::paused) {
          state_ = PlayerState::running;
          last_tick_ = now;  // the pause does not count as played time
        }
        return {state_reply(id)};
      case CommandKind::stop:
        run_.reset();
        if (state_ != PlayerState::idle) state_ = PlayerState::stopped;
        return {state_reply(id)};
      case CommandKind::speed:
        speed_ = *command.speed;
        return {state_reply(id)};
    }
  } catch (const ValidationError& e) {
    return {invalid_scenario_error(id, "Invalid scenario", "the scenario is not valid; nothing was started", e)};
  }
  return {};
}

std::vector<json> LivePlayer::tick(Clock::time_point now, std::uint64_t coalesced) {
  if (state_ != PlayerState::running || !run_) {
    last_tick_ = now;
    return {};
  }
  const double elapsed_s = std::chrono::duration<double>(now - last_tick_).count();
  last_tick_ = now;
  // The clock never runs ahead of the computation: when a run computes
  // slower than the chosen speed, playback goes at the computation's pace.
  const double computed_s = run_->computed_until_s();
  playback_s_ = speed_.as_fast_as_possible ? computed_s
                                           : std::min(playback_s_ + elapsed_s * speed_.factor, computed_s);

  std::vector<std::vector<Sample>> taken;
  const std::vector<LawProgress> progress = run_->take(playback_s_, taken);
  bool any_new = false;
  std::vector<FrameLaw> laws(taken.size());
  for (std::size_t i = 0; i < taken.size(); ++i) {
    if (!taken[i].empty()) {
      any_new = true;
      last_sample_[i] = taken[i].back();
    }
    laws[i].label = labels_[i];
    laws[i].progress = progress[i];
    laws[i].samples = decimate_keeping_peaks(taken[i], static_cast<std::size_t>(max_points_));
    laws[i].pose = last_sample_[i] ? &*last_sample_[i] : nullptr;
    laws[i].spatial = prepared_->spatial;
    if (const Sample* pose = laws[i].pose) {
      laws[i].desired_points = arm_->joint_positions(pose->qd);
      laws[i].link_points = arm_->joint_positions(pose->qe);
      laws[i].estimate_points = arm_->joint_positions(pose->qe_estimate);
    }
  }
  const bool all_ended = std::none_of(progress.begin(), progress.end(),
                                      [](const LawProgress& p) { return !p.has_value(); });
  std::vector<json> out;
  if (any_new || all_ended) {
    out.push_back(frame_message(run_number_, ++seq_, playback_s_, speed_, coalesced, laws));
    ++frames_in_run_;
  }
  if (all_ended) {
    out.push_back(finished_message(run_number_, run_->results()));
    state_ = PlayerState::finished;
  }
  return out;
}

}  // namespace flextune::server::live
