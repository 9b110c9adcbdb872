// The live protocol over real WebSockets against a server in this process:
// a run played to its end, updates, pause and stop, bad messages that leave
// the connection up, Origin and capacity refusals, and 20 sessions at once.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <thread>

#include <gtest/gtest.h>

#include "http_client.hpp"
#include "live_client.hpp"
#include "live_server.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

class LiveSessions : public ::testing::Test {
 protected:
  TemporaryDirectory data_;
  std::unique_ptr<LiveServer> server_;

  void SetUp() override { start_server(test_settings(data_.path())); }
  void start_server(ServerSettings settings) {
    server_.reset();
    server_ = std::make_unique<LiveServer>(std::move(settings));
  }
  [[nodiscard]] unsigned short port() const { return server_->port(); }
};

/// Reads frames of `run` until `finished`; returns the finished message and
/// collects the frames.
json play_to_end(LiveClient& client, int run, std::vector<json>& frames) {
  std::vector<json> seen;
  json finished = client.read_until("finished", 60s, &seen);
  for (auto& m : seen) {
    if (m["type"] == "frame" && m["run"] == run) frames.push_back(std::move(m));
  }
  EXPECT_EQ(finished["run"], run);
  return finished;
}

TEST_F(LiveSessions, PlaysThePaperPresetToItsEnd) {
  LiveClient client(port());
  const json hello = *client.read();
  EXPECT_EQ(hello["type"], "hello");
  EXPECT_EQ(hello["limits"]["fps"], json({30, 60}));
  client.send(live_message("start", {{"preset", "paper-table4"}, {"speed", "max"}, {"id", "s"}}));
  const json started = client.read_until("started");
  EXPECT_EQ(started["in_reply_to"], "s");
  EXPECT_EQ(started["laws"].size(), 3u);
  EXPECT_NEAR(started["robot"]["lengths_m"][0].get<double>(), 0.3245, 1e-4);  // L1 as identified
  std::vector<json> frames;
  const json finished = play_to_end(client, 1, frames);
  ASSERT_FALSE(frames.empty());
  EXPECT_DOUBLE_EQ(frames.back()["t_s"].get<double>(), 2.0);
  std::uint64_t previous_seq = 0;
  for (const auto& frame : frames) {
    EXPECT_GT(frame["seq"].get<std::uint64_t>(), previous_seq);
    previous_seq = frame["seq"].get<std::uint64_t>();
    ASSERT_EQ(frame["laws"].size(), 3u);
    for (const auto& law : frame["laws"]) {
      const auto& samples = law["samples"];
      EXPECT_LE(samples["t_s"].size(), 20u);
      // Exactly these columns, named as in the REST API's series.
      std::vector<std::string> names;
      for (const auto& [name, column] : samples.items()) names.push_back(name);
      std::sort(names.begin(), names.end());
      EXPECT_EQ(names, (std::vector<std::string>{"deflection1_rad", "deflection2_rad", "e1_rad", "e2_rad", "ex_m",
                                                 "ey_m", "t_s", "torque1_N_m", "torque2_N_m", "x_m", "xd_m", "y_m",
                                                 "yd_m"}));
      for (const auto& [name, column] : samples.items()) {
        EXPECT_EQ(column.size(), samples["t_s"].size()) << name;
      }
      // The true and desired tips are the tip error's two sides.
      for (std::size_t i = 0; i < samples["t_s"].size(); ++i) {
        EXPECT_NEAR(samples["x_m"][i].get<double>() - samples["xd_m"][i].get<double>(),
                    samples["ex_m"][i].get<double>(), 1e-12);
        EXPECT_NEAR(samples["y_m"][i].get<double>() - samples["yd_m"][i].get<double>(),
                    samples["ey_m"][i].get<double>(), 1e-12);
      }
    }
  }
  const auto& pose = frames.back()["laws"][0]["pose"];
  EXPECT_DOUBLE_EQ(pose["t_s"].get<double>(), 2.0);
  EXPECT_EQ(pose["qe_est_rad"].size(), 2u);
  ASSERT_EQ(finished["laws"].size(), 3u);
  for (const auto& law : finished["laws"]) {
    EXPECT_EQ(law["status"], "ok") << law["label"];
    EXPECT_TRUE(law["metrics"]["max_abs_ex_m"].is_number());
  }
}

TEST_F(LiveSessions, PlaysInRealTimeAtSpeedOne) {
  LiveClient client(port());
  // The server's clock starts when it receives the start: after this.
  const auto begun = std::chrono::steady_clock::now();
  client.send(live_message("start", {{"preset", "paper-table4"}}));
  client.read_until("started");
  const json first = client.read_until("frame");
  json latest = first;
  while (std::chrono::steady_clock::now() - begun < 300ms) latest = client.read_until("frame");
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
  // Playback never runs ahead of the wall clock (plus one frame period).
  EXPECT_LE(latest["t_s"].get<double>(), wall_s + 0.03);
  EXPECT_GT(latest["t_s"].get<double>(), first["t_s"].get<double>());
}

TEST_F(LiveSessions, UpdatePauseResumeStopAndSpeed) {
  LiveClient client(port());
  client.send(live_message("start", {{"preset", "paper-table4"}}));
  client.read_until("started");
  client.read_until("frame");

  client.send(live_message("update", {{"id", "u1"}, {"patch", {{"model_error_percent", {{"damping", -10}}}}}}));
  std::vector<json> skipped;
  const json restarted = client.read_until("started", 30s, &skipped);
  EXPECT_EQ(restarted["run"], 2);
  EXPECT_EQ(restarted["in_reply_to"], "u1");
  json frame = client.read_until("frame");
  while (frame["run"] != 2) frame = client.read_until("frame");
  EXPECT_LT(frame["t_s"].get<double>(), 0.5);  // the new run plays from t = 0

  client.send(live_message("pause", {{"id", "p"}}));
  json state = client.read_until("state");
  EXPECT_EQ(state["state"], "paused");
  EXPECT_EQ(state["in_reply_to"], "p");
  // Paused: no frame at all for a while.
  EXPECT_FALSE(client.read(300ms).has_value());

  client.send(live_message("resume"));
  EXPECT_EQ(client.read_until("state")["state"], "running");
  EXPECT_EQ(client.read_until("frame")["run"], 2);

  client.send(live_message("speed", {{"speed", "max"}}));
  EXPECT_EQ(client.read_until("state")["speed"], "max");
  std::vector<json> frames;
  play_to_end(client, 2, frames);

  client.send(live_message("restart"));
  EXPECT_EQ(client.read_until("started")["run"], 3);
  client.send(live_message("stop"));
  EXPECT_EQ(client.read_until("state")["state"], "stopped");
  // Nothing after stop but what was already on the way.
  auto late = client.read(300ms);
  while (late && (*late)["type"] == "frame") late = client.read(300ms);
  EXPECT_FALSE(late.has_value());
}

TEST_F(LiveSessions, ABadMessageGetsAnErrorAndTheConnectionStaysUp) {
  LiveClient client(port());
  client.read_until("hello");
  client.send_text("not json");
  json error = client.read_until("error");
  EXPECT_EQ(error["errors"][0]["limit"], "must be valid JSON");
  client.send(live_message("start", {{"id", "b"}, {"preset", "paper-table4"}, {"fps", 100}}));
  error = client.read_until("error");
  EXPECT_EQ(error["in_reply_to"], "b");
  EXPECT_EQ(error["errors"][0]["field"], "fps");
  client.send(json{{"v", 1}, {"type", "start"}, {"scenario", {{"robot", "scara-s600"}}}});
  error = client.read_until("error");
  EXPECT_EQ(error["title"], "Invalid scenario");
  EXPECT_FALSE(error["errors"].empty());
  // Still up: a good start works.
  client.send(live_message("start", {{"preset", "paper-table4"}, {"speed", "max"}}));
  EXPECT_EQ(client.read_until("started")["run"], 1);
  client.read_until("finished");
}

TEST_F(LiveSessions, TheRigidLawAtMbcsResponseTimeDivergesUnderSampledControl) {
  // docs/reproduction.md (F3): with continuous control (paper-table4) the
  // rigid law settles at tr5 = 0.0143 s; sampled at 10 kHz it diverges.
  LiveClient client(port());
  json laws = json::array({{{"law", "rigid"}, {"label", "Rigid"}, {"tr5_s", 0.0143}}});
  client.send(live_message("start", {{"preset", "paper-table4-sampled"}, {"speed", "max"}}));
  client.read_until("started");
  client.send(live_message("update", {{"patch", {{"laws", laws}}}}));
  EXPECT_EQ(client.read_until("started")["run"], 2);
  std::vector<json> frames;
  const json finished = play_to_end(client, 2, frames);
  EXPECT_EQ(finished["laws"][0]["status"], "diverged");
  const double end_time_s = finished["laws"][0]["end_time_s"].get<double>();
  EXPECT_LT(end_time_s, 0.01);
  EXPECT_EQ(frames.back()["laws"][0]["status"], "diverged");
  // CVODE stops it, with the motion running away: unstable, said plainly.
  EXPECT_EQ(finished["laws"][0]["divergence"]["kind"], "unstable");
  EXPECT_NE(finished["laws"][0]["divergence"]["summary"].get<std::string>().find("unstable at these settings"),
            std::string::npos)
      << finished["laws"][0]["divergence"];
  // The frames' trace reaches the divergence: the last sample sent is at
  // end_time_s, between two output samples, and the pose is that state.
  double last_t_s = -1;
  for (const auto& frame : frames) {
    const auto& t = frame["laws"][0]["samples"]["t_s"];
    if (!t.empty()) last_t_s = t.back().get<double>();
  }
  EXPECT_DOUBLE_EQ(last_t_s, end_time_s);
  EXPECT_GT(std::fmod(end_time_s, 1e-3), 1e-6);
  EXPECT_DOUBLE_EQ(frames.back()["laws"][0]["pose"]["t_s"].get<double>(), end_time_s);
}

TEST_F(LiveSessions, RefusesForeignOriginsPlainHttpAndSessionsBeyondTheCap) {
  const std::string own = "http://127.0.0.1:" + std::to_string(port());
  EXPECT_EQ(refused_upgrade_status(port(), "http://evil.example"), 403u);
  EXPECT_EQ(refused_upgrade_status(port(), own), 0u);
  EXPECT_EQ(refused_upgrade_status(port(), ""), 0u);
  const Response plain = test::send(port(), http::verb::get, "/api/v1/live");
  EXPECT_EQ(plain.result(), http::status::upgrade_required);

  ServerSettings settings = test_settings(data_.path());
  settings.max_live_sessions = 2;
  settings.allowed_origins = {"http://tuning.example:9000"};
  start_server(settings);
  // A listed origin is let in. An upgrade probe here would hold one of the
  // two places until the server noticed its close (slow under ASan), so the
  // listed origin opens the first of the two sessions that fill the cap.
  LiveClient first(port(), "http://tuning.example:9000");
  LiveClient second(port());
  first.read_until("hello");
  second.read_until("hello");
  EXPECT_EQ(refused_upgrade_status(port(), ""), 503u);
  second.drop();
  // The place comes back when the session ends.
  unsigned status = 503;
  for (int i = 0; i < 100 && status != 0; ++i) {
    std::this_thread::sleep_for(20ms);
    status = refused_upgrade_status(port(), "");
  }
  EXPECT_EQ(status, 0u);
}

TEST_F(LiveSessions, WithATokenAnUpgradeWithoutItIsRefused) {
  const std::string token = "live-session-token-0123456789";
  ServerSettings settings = test_settings(data_.path());
  settings.access_token = token;
  start_server(settings);
  EXPECT_EQ(refused_upgrade_status(port(), ""), 401u);
  EXPECT_EQ(refused_upgrade_status(port(), "", "/api/v1/live?token=wrong-token-0123456789"), 401u);
  EXPECT_EQ(refused_upgrade_status(port(), "", "/api/v1/live?token=" + token), 0u);
  LiveClient client(port(), "", "/api/v1/live?token=" + token);
  EXPECT_EQ(client.read_until("hello")["type"], "hello");
}

TEST_F(LiveSessions, TwentySessionsAtOnceEachPlayToTheirEnd) {
  constexpr int kSessions = 20;
  std::vector<std::future<std::string>> outcomes;
  for (int i = 0; i < kSessions; ++i) {
    outcomes.push_back(std::async(std::launch::async, [this, i]() -> std::string {
      LiveClient client(port());
      json patch = {{"model_error_percent", {{"stiffness", -i}}}};
      client.send(live_message("start", {{"preset", "paper-table4"}, {"speed", 10}}));
      client.read_until("started");
      client.send(live_message("update", {{"patch", patch}}));
      std::vector<json> frames;
      const json finished = play_to_end(client, 2, frames);
      if (finished["laws"].size() != 3) return "session " + std::to_string(i) + ": not 3 laws";
      if (frames.empty()) return "session " + std::to_string(i) + ": no frame";
      return "";
    }));
  }
  for (auto& outcome : outcomes) EXPECT_EQ(outcome.get(), "");
}

TEST_F(LiveSessions, AClientThatDropsMidStreamLeavesTheServerServing) {
  {
    LiveClient client(port());
    client.send(live_message("start", {{"preset", "paper-table4"}}));
    client.read_until("frame");
    client.drop();
  }
  const Response health = test::send(port(), http::verb::get, "/api/v1/health");
  EXPECT_EQ(health.result(), http::status::ok);
  LiveClient next(port());
  next.send(live_message("start", {{"preset", "paper-table4"}, {"speed", "max"}}));
  next.read_until("finished");
}

}  // namespace
}  // namespace flextune::server::test
