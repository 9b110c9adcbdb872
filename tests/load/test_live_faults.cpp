// Live (WebSocket) clients that misbehave, against the real binary: clients
// that never read a frame while the server streams at 10x, and clients that
// vanish in the middle of a stream. The server stays up, answers health
// checks, frees each session's place, and its memory stays bounded (frames
// are coalesced, never queued: server/include/flextune/server/live_session.hpp).
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "fault_support.hpp"
#include "live_client.hpp"
#include "rss_monitor.hpp"
#include "server_process.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

/// How much 10 silent live sessions may grow the server (KiB).
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr long kLiveGrowthBoundKib = 800 * 1024;
#else
constexpr long kLiveGrowthBoundKib = 160 * 1024;
#endif
#else
constexpr long kLiveGrowthBoundKib = 160 * 1024;
#endif

/// The paper's comparison over 30 s of simulated time (the live maximum at
/// 1 ms), so a run streams for 3 s at 10x.
json long_run_start() {
  json scenario = json::parse(preset_text("paper-table4"));
  scenario["duration_s"] = 30;
  return live_message("start", {{"scenario", scenario}, {"speed", 10}, {"max_points_per_frame", 200}});
}

TEST(Faults, LiveClientsThatNeverReadKeepTheServersMemoryBounded) {
  constexpr int kSilent = 10;
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  RssMonitor rss(server);
  std::vector<std::unique_ptr<LiveClient>> silent;
  for (int i = 0; i < kSilent; ++i) {
    silent.push_back(std::make_unique<LiveClient>(server.port()));
    silent.back()->send(long_run_start());
  }
  // While they stream to no one, the server answers and a reading client
  // plays a run to its end.
  const auto until = std::chrono::steady_clock::now() + 4s;
  int health_checks = 0;
  while (std::chrono::steady_clock::now() < until) {
    ASSERT_TRUE(health_ok(server.port())) << "after " << health_checks << " health checks";
    ++health_checks;
    std::this_thread::sleep_for(100ms);
  }
  LiveClient reader(server.port());
  reader.send(live_message("start", {{"preset", "paper-table4"}, {"speed", "max"}}));
  EXPECT_EQ(reader.read_until("finished", 60s)["laws"].size(), 3u);
  const long peak = rss.max_kib();
  for (auto& client : silent) client->drop();
  silent.clear();
  const long after = rss.report("10 live clients that never read, 4 s at 10x");
  // Each session's samples are bounded (30000 per law, about 11 MB for three
  // laws) and at most one frame waits per client: 10 sessions stay under
  // 10 x 16 MiB above the start (measured: 123 MiB). AddressSanitizer's
  // redzones and its 256 MiB quarantine raise that (measured: 504 MiB).
  EXPECT_LT(peak - rss.before_kib(), kLiveGrowthBoundKib) << "peak " << peak << " KiB";
  EXPECT_GT(after, 0);
  EXPECT_TRUE(health_ok(server.port()));
  EXPECT_TRUE(server.running());
}

TEST(Faults, LiveClientsThatVanishMidStreamGiveTheirPlaceBack) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2", "--max-live-sessions", "3"});
  RssMonitor rss(server);
  // 30 sessions through 3 places: a place that a vanished client kept would
  // refuse the fourth.
  for (int i = 0; i < 30; ++i) {
    std::unique_ptr<LiveClient> client;
    for (int attempt = 0; attempt < 200 && !client; ++attempt) {
      try {
        client = std::make_unique<LiveClient>(server.port());
      } catch (const std::exception&) {
        std::this_thread::sleep_for(10ms);  // the previous session is still closing
      }
    }
    ASSERT_TRUE(client) << "session " << i << " refused: a place was not given back";
    client->send(long_run_start());
    client->read_until("frame", 30s);
    client->drop();
  }
  rss.report("30 live clients dropped mid-stream, 3 places");
  EXPECT_TRUE(health_ok(server.port()));
  EXPECT_TRUE(server.running());
}

}  // namespace
}  // namespace flextune::server::test
