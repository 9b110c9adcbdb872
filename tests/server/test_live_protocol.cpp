// The live protocol without sockets: message parsing (every rule named),
// peak-keeping decimation, and the player's clock (speed, pause, stop,
// update, restart) driven by a clock of the test's own.
#include <atomic>
#include <chrono>
#include <thread>

#include <boost/asio/thread_pool.hpp>
#include <gtest/gtest.h>

#include "flextune/server/live_messages.hpp"
#include "flextune/api/scenario_json.hpp"
#include "flextune/server/live_player.hpp"
#include "flextune/server/live_replies.hpp"
#include "flextune/server/request_log.hpp"
#include "flextune/server/series_decimation.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using live::CommandKind;
using live::LiveCommand;
using live::LiveMessageError;
using live::parse_live_command;
using nlohmann::json;

/// The issues of the error `text` raises, as "field = value: limit" lines.
std::vector<std::string> issues_of(const std::string& text, std::string* id = nullptr) {
  try {
    parse_live_command(text);
  } catch (const LiveMessageError& e) {
    if (id) *id = e.id();
    std::vector<std::string> lines;
    for (const auto& issue : e.issues()) lines.push_back(issue.message());
    return lines;
  }
  return {};
}

TEST(LiveMessages, ParsesEveryCommand) {
  const LiveCommand start = parse_live_command(
      R"({"v": 1, "type": "start", "preset": "paper-table4", "speed": 2.5, "fps": 30, "max_points_per_frame": 8, "id": "s1"})");
  EXPECT_EQ(start.kind, CommandKind::start);
  EXPECT_EQ(start.id, "s1");
  EXPECT_EQ(*start.preset, "paper-table4");
  EXPECT_DOUBLE_EQ(start.speed->factor, 2.5);
  EXPECT_EQ(*start.fps, 30);
  EXPECT_EQ(*start.max_points_per_frame, 8);
  const LiveCommand update = parse_live_command(R"({"v": 1, "type": "update", "patch": {"duration_s": 1}})");
  EXPECT_EQ(update.kind, CommandKind::update);
  EXPECT_EQ((*update.patch)["duration_s"], 1);
  const LiveCommand fastest = parse_live_command(R"({"v": 1, "type": "speed", "speed": "max"})");
  EXPECT_TRUE(fastest.speed->as_fast_as_possible);
  for (const char* type : {"pause", "resume", "restart", "stop"}) {
    EXPECT_EQ(live::command_name(parse_live_command(json{{"v", 1}, {"type", type}}.dump()).kind), std::string(type));
  }
}

TEST(LiveMessages, NamesTheFieldTheValueAndTheLimit) {
  EXPECT_EQ(issues_of(R"({"v": 2, "type": "pause"})"),
            std::vector<std::string>{"v = 2: must be 1 (the protocol version)"});
  EXPECT_EQ(issues_of(R"({"type": "pause"})"),
            std::vector<std::string>{"v = (missing): is required (the protocol version, 1)"});
  EXPECT_EQ(issues_of(R"({"v": 1, "type": "jump"})"),
            std::vector<std::string>{"type = \"jump\": must be one of: start, update, pause, resume, restart, stop, speed"});
  EXPECT_EQ(issues_of(R"({"v": 1, "type": "speed", "speed": 20})"),
            std::vector<std::string>{"speed = 20: must be a number in [0.1, 10] (times real time) or \"max\""});
  EXPECT_EQ(issues_of(R"({"v": 1, "type": "start", "preset": "p", "fps": 61})"),
            std::vector<std::string>{"fps = 61: must be an integer in [30, 60]"});
  EXPECT_EQ(issues_of(R"({"v": 1, "type": "start", "preset": "p", "max_points_per_frame": 2.5})"),
            std::vector<std::string>{"max_points_per_frame = 2.5: must be an integer in [2, 200]"});
  EXPECT_EQ(issues_of(R"({"v": 1, "type": "start"})"),
            std::vector<std::string>{"scenario = (missing): give exactly one of scenario and preset"});
  EXPECT_EQ(issues_of(R"({"v": 1, "type": "update", "patch": [1]})"),
            std::vector<std::string>{"patch = [1]: must be an object (a JSON Merge Patch of the scenario)"});
  EXPECT_EQ(issues_of(R"({"v": 1, "type": "pause", "gains": 1})"),
            std::vector<std::string>{"gains = gains: unknown field for \"pause\"; allowed: v, type, id"});
  EXPECT_EQ(issues_of(R"([1, 2])"), std::vector<std::string>{"(message) = [1,2]: must be a JSON object"});
  const auto syntax = issues_of("{\"v\": 1,");
  ASSERT_EQ(syntax.size(), 1u);
  EXPECT_NE(syntax[0].find("must be valid JSON"), std::string::npos) << syntax[0];
  // A repeated key would otherwise let the last one win silently.
  const auto repeated = issues_of(R"({"v": 1, "type": "update", "patch": {"duration_s": 2, "duration_s": 60}})");
  ASSERT_EQ(repeated.size(), 1u);
  EXPECT_EQ(repeated[0].rfind("patch.duration_s = duration_s: must not repeat a key", 0), 0u) << repeated[0];
}

TEST(LiveMessages, AValueCutForTheErrorStaysValidUtf8) {
  // An id too long (65 bytes): the quote and 55 ASCII characters, then "é"
  // (2 bytes) at bytes 56 and 57, where a cut at 57 would split it (found by
  // fuzz_live: the error reply's dump threw type_error.316).
  const std::string id = std::string(55, 'a') + "\u00e9\u00e9\u00e9\u00e9\u00e9";
  const auto lines = issues_of(R"({"v": 1, "type": "pause", "id": ")" + id + R"("})");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NO_THROW(json(lines[0]).dump());
  EXPECT_NE(lines[0].find("id = \"" + std::string(55, 'a') + "...: must be a string"), std::string::npos) << lines[0];
}

TEST(RequestLog, TheLiveTokenIsRedacted) {
  EXPECT_EQ(redact_token("/api/v1/live?token=s3cret-s3cret-s3cret&x=1"), "/api/v1/live?token=REDACTED&x=1");
  EXPECT_EQ(redact_token("/api/v1/live?a=1&token=abc"), "/api/v1/live?a=1&token=REDACTED");
  EXPECT_EQ(redact_token("/api/v1/live?mytoken=abc"), "/api/v1/live?mytoken=abc");
  EXPECT_EQ(redact_token("/token=abc"), "/token=abc");
}

TEST(LiveMessages, AnErrorKeepsTheIdItCouldRead) {
  std::string id;
  issues_of(R"({"v": 1, "type": "speed", "speed": 0, "id": "u7"})", &id);
  EXPECT_EQ(id, "u7");
  const auto too_long = issues_of(json{{"v", 1}, {"type", "pause"}, {"id", std::string(65, 'x')}}.dump(), &id);
  EXPECT_EQ(id, "");
  ASSERT_EQ(too_long.size(), 1u);
  EXPECT_NE(too_long[0].find("must be a string of at most 64 characters"), std::string::npos);
}

Sample sample_at(double t, double tip_error_m) {
  Sample s(kJoints);
  s.t_s = t;
  s.tip = Point3(tip_error_m, 0, 0);
  return s;
}

TEST(LiveDecimation, KeepsEachRunsPeakAndTheLastSample) {
  std::vector<Sample> samples;
  for (int i = 0; i < 100; ++i) samples.push_back(sample_at(i * 1e-3, i == 37 ? 5.0 : 1e-6 * i));
  const auto kept = decimate_keeping_peaks(samples, 10);
  ASSERT_EQ(kept.size(), 10u);
  // Run 3 is samples [30, 40): its peak is the spike at 37.
  EXPECT_DOUBLE_EQ(kept[3].t_s, 0.037);
  EXPECT_DOUBLE_EQ(kept.back().t_s, 0.099);
  for (std::size_t k = 0; k + 1 < kept.size(); ++k) EXPECT_LT(kept[k].t_s, kept[k + 1].t_s);
  EXPECT_EQ(decimate_keeping_peaks(samples, 200).size(), 100u);
}

/// A player over the repository's presets with its own workers and clock.
class LivePlayerTest : public ::testing::Test {
 protected:
  using Clock = live::LivePlayer::Clock;

  TemporaryDirectory data_;
  Context context_{test_settings(data_.path())};
  boost::asio::thread_pool workers_{2};
  live::LivePlayer player_{context_, workers_};
  Clock::time_point t0_ = Clock::now();

  std::vector<json> command(const std::string& text, double at_s = 0) {
    return player_.handle(parse_live_command(text), at(at_s));
  }
  [[nodiscard]] Clock::time_point at(double s) const {
    return t0_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }
  void wait_until_computed() {
    for (int i = 0; i < 2000 && !player_.computed(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_TRUE(player_.computed());
  }
};

TEST_F(LivePlayerTest, PlaysAtTheChosenSpeedAndPausesWithoutCountingThePause) {
  const auto started = command(R"({"v": 1, "type": "start", "preset": "paper-table4", "speed": 2})");
  ASSERT_EQ(started.size(), 1u);
  EXPECT_EQ(started[0]["type"], "started");
  EXPECT_EQ(started[0]["run"], 1);
  EXPECT_EQ(started[0]["laws"][0]["gains"]["kp"][0], 122500);
  wait_until_computed();
  auto frames = player_.tick(at(0.1));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_NEAR(frames[0]["t_s"].get<double>(), 0.2, 1e-9);  // 0.1 s of wall time at 2x
  EXPECT_EQ(frames[0]["laws"].size(), 3u);
  EXPECT_LE(frames[0]["laws"][0]["samples"]["t_s"].size(), 20u);
  EXPECT_NEAR(frames[0]["laws"][0]["samples"]["t_s"].back().get<double>(), 0.2, 1e-9);

  EXPECT_EQ(command(R"({"v": 1, "type": "pause", "id": "p"})", 0.1)[0]["state"], "paused");
  EXPECT_TRUE(player_.tick(at(5.0)).empty());
  EXPECT_EQ(command(R"({"v": 1, "type": "resume"})", 5.0)[0]["state"], "running");
  frames = player_.tick(at(5.1));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_NEAR(frames[0]["t_s"].get<double>(), 0.4, 1e-9);

  command(R"({"v": 1, "type": "speed", "speed": "max"})", 5.1);
  frames = player_.tick(at(5.1));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_DOUBLE_EQ(frames[0]["t_s"].get<double>(), 2.0);
  EXPECT_EQ(frames[1]["type"], "finished");
  for (const auto& law : frames[1]["laws"]) EXPECT_EQ(law["status"], "ok") << law["label"];
  EXPECT_EQ(player_.state(), live::PlayerState::finished);
  EXPECT_TRUE(player_.tick(at(6.0)).empty());
}

TEST_F(LivePlayerTest, TheStartedMessageWritesWhatThePreparedRunHolds) {
  // The writer only writes (issue 14 point 1): gains, tips and the move's
  // duration come from the prepared run, not from a second derivation.
  PreparedRun run = prepare_run(api::validated_scenario_from_json(json::parse(preset_text("paper-table4")), context_.robots));
  EXPECT_EQ(run.laws.size(), 3u);
  EXPECT_EQ(run.laws[1].label, "Rigid");
  EXPECT_EQ(run.laws[1].gains.kp(0), 169);
  const Gains resolved = resolve_law_gains(run.scenario, 1);
  EXPECT_TRUE(run.laws[1].gains.kp == resolved.kp && run.laws[1].gains.kd == resolved.kd);
  run.laws[1].gains.kp = Vec2(1, 2);
  run.goal_tip_m = Point3(0.5, -0.25, 0.0);  // a planar robot's: x and y only
  const json m = live::started_message(7, "s1", json::object(), run, live::PlaybackSpeed{}, false);
  EXPECT_EQ(m["run"], 7);
  EXPECT_EQ(m["laws"][1]["gains"]["kp"], json::array({1.0, 2.0}));
  EXPECT_EQ(m["goal_tip_m"], json::array({0.5, -0.25}));
  EXPECT_DOUBLE_EQ(m["move_duration_s"].get<double>(), run.move.duration_s());
}

TEST_F(LivePlayerTest, AStartValidatesItsScenarioOnce) {
  // The preset is parsed and validated once; the started message's gains and
  // every law's run on the workers take the validated scenario as it is.
  const long before = scenario_validations();
  const auto started = command(R"({"v": 1, "type": "start", "preset": "paper-table4"})");
  ASSERT_EQ(started[0]["type"], "started");
  wait_until_computed();
  EXPECT_EQ(scenario_validations() - before, 1);
}

TEST_F(LivePlayerTest, TellsItsListenerOfNewSamplesOnceUntilSeen) {
  // The session is told instead of polling (issue 14 point 3); between two
  // looks it is told once however many batches arrive, so a fast run does
  // not flood its strand.
  std::atomic<int> told{0};
  player_.set_progress_listener([&told] { ++told; });
  command(R"({"v": 1, "type": "start", "preset": "paper-table4"})");
  wait_until_computed();
  EXPECT_EQ(told.load(), 1);  // 3 laws x 2000 samples in batches of 16, never looked at
  player_.progress_seen();
  EXPECT_EQ(told.load(), 1);  // nothing new after the look: computed

  command(R"({"v": 1, "type": "restart"})");
  wait_until_computed();
  EXPECT_EQ(told.load(), 2);  // the new run has a listener of its own, told once
}

TEST_F(LivePlayerTest, AValidUpdateRestartsAndABadOneLeavesTheRunAlone) {
  command(R"({"v": 1, "type": "start", "preset": "paper-table4"})");
  const auto bad = command(R"({"v": 1, "type": "update", "id": "u1", "patch": {"laws": [{"law": "mbc", "tr5_s": -1}]}})");
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0]["type"], "error");
  EXPECT_EQ(bad[0]["in_reply_to"], "u1");
  EXPECT_EQ(bad[0]["errors"][0]["field"], "laws[0].tr5_s");
  EXPECT_EQ(player_.run_number(), 1);
  // A valid scenario whose gains cannot be resolved (eq. 10: Kd < 0 for a
  // feedforward tr5 of 100 s; fuzz_live's input): an error, the run goes on.
  const auto no_gains = command(
      R"({"v": 1, "type": "update", "id": "u3", "patch": {"laws": [{"law": "feedforward_pd", "tr5_s": 100}]}})");
  ASSERT_EQ(no_gains.size(), 1u);
  EXPECT_EQ(no_gains[0]["type"], "error");
  EXPECT_EQ(no_gains[0]["errors"][0]["field"], "laws[0].tr5_s");
  EXPECT_EQ(player_.run_number(), 1);

  const auto good = command(R"({"v": 1, "type": "update", "id": "u2", "patch": {"model_error_percent": {"stiffness": -10}}})");
  ASSERT_EQ(good.size(), 1u);
  EXPECT_EQ(good[0]["type"], "started");
  EXPECT_EQ(good[0]["run"], 2);
  EXPECT_EQ(good[0]["in_reply_to"], "u2");
  EXPECT_EQ(good[0]["scenario"]["model_error_percent"]["stiffness"], -10);
  EXPECT_EQ(good[0]["laws"][1]["model_error_percent"]["stiffness"], -10);
  // The merge kept what the patch did not name.
  EXPECT_EQ(good[0]["scenario"]["timing"]["mode"], "continuous");

  const auto gains_from_tr5 = command(
      R"({"v": 1, "type": "update", "patch": {"laws": [{"law": "rigid", "tr5_s": 0.0143}]}})");
  // Without explicit gains they come from tr5 (eq. 9, tested in core):
  // the reply reports the derived ones, here those of MBC's tr5 in Table 4.
  EXPECT_NEAR(gains_from_tr5[0]["laws"][0]["gains"]["kp"][0].get<double>(), 122500, 1500);
  EXPECT_EQ(player_.run_number(), 3);
}

TEST_F(LivePlayerTest, RefusesASessionWhoseLawsTogetherPassItsSampleBound) {
  // 16 laws of 10000 samples: each within the law's 30000, 160000 in all.
  json scenario = json::parse(preset_text("paper-table4"));
  scenario["duration_s"] = 10;
  json laws = json::array();
  for (int i = 0; i < 16; ++i) laws.push_back(scenario["laws"][static_cast<std::size_t>(i % 3)]);
  for (std::size_t i = 0; i < laws.size(); ++i) laws[i]["label"] = "law " + std::to_string(i);
  scenario["laws"] = laws;
  const auto replies = player_.handle(
      parse_live_command(json{{"v", 1}, {"type", "start"}, {"scenario", scenario}}.dump()), at(0));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0]["errors"][0]["field"], "duration_s");
  EXPECT_EQ(replies[0]["errors"][0]["limit"],
            "must be at most 6 s in a live session of 16 laws with output_period_s = 0.001 (at most 96000 samples "
            "per session)");
  EXPECT_EQ(player_.state(), live::PlayerState::idle);
}

TEST_F(LivePlayerTest, RefusesALiveScenarioTooLongForItsBuffers) {
  json scenario = json::parse(preset_text("paper-table4"));
  scenario["duration_s"] = 40;
  const auto replies = player_.handle(
      parse_live_command(json{{"v", 1}, {"type", "start"}, {"scenario", scenario}}.dump()), at(0));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0]["errors"][0]["field"], "duration_s");
  EXPECT_EQ(replies[0]["errors"][0]["limit"],
            "must be at most 30 s in a live session with output_period_s = 0.001 (at most 30000 samples per law)");
  EXPECT_EQ(player_.state(), live::PlayerState::idle);
}

TEST_F(LivePlayerTest, StopEndsTheFramesAndUpdateBeforeStartIsAnError) {
  const auto early = command(R"({"v": 1, "type": "update", "patch": {}})");
  EXPECT_EQ(early[0]["type"], "error");
  EXPECT_EQ(early[0]["errors"][0]["limit"], "must follow a start");
  const auto unknown = command(R"({"v": 1, "type": "start", "preset": "no-such-preset"})");
  EXPECT_EQ(unknown[0]["errors"][0]["field"], "preset");
  command(R"({"v": 1, "type": "start", "preset": "paper-table4"})");
  EXPECT_EQ(command(R"({"v": 1, "type": "stop"})")[0]["state"], "stopped");
  EXPECT_TRUE(player_.tick(at(1.0)).empty());
  const auto again = command(R"({"v": 1, "type": "restart"})", 1.0);
  EXPECT_EQ(again[0]["run"], 2);
  EXPECT_EQ(player_.state(), live::PlayerState::running);
}

}  // namespace
}  // namespace flextune::server::test
