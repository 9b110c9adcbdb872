// 200 connections open at once against the real binary, each asking for
// health and a preset over keep-alive: every request is answered, and the
// server's resident memory stays bounded (before, during and after are
// printed for docs/reliability.md). FLEXTUNE_LOAD_ROUNDS repeats the wave
// (default 1) to show that memory does not grow with the number of waves.
#include <cstdlib>
#include <latch>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "fault_support.hpp"
#include "rss_monitor.hpp"
#include "server_process.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using http::status;
using http::verb;

constexpr int kConnections = 200;

int rounds() {
  const char* text = std::getenv("FLEXTUNE_LOAD_ROUNDS");
  const int n = text ? std::atoi(text) : 1;
  return n >= 1 && n <= 1000 ? n : 1;
}

/// One wave: every client connects, waits for all the others, then sends
/// its two requests. Returns how many clients got both answers right.
int wave(unsigned short port) {
  std::latch connected(kConnections);
  std::atomic<int> succeeded{0};
  std::vector<std::thread> clients;
  clients.reserve(kConnections);
  for (int i = 0; i < kConnections; ++i) {
    clients.emplace_back([&] {
      std::optional<Connection> connection;
      try {
        connection.emplace(port, std::chrono::seconds(30));
      } catch (const std::exception&) {
      }
      connected.arrive_and_wait();  // all 200 are open at this point
      if (!connection) return;
      try {
        const Response health = connection->round_trip(make_request(verb::get, "/api/v1/health"));
        const Response preset = connection->round_trip(make_request(verb::get, "/api/v1/presets/paper-table4"));
        if (health.result() == status::ok && preset.result() == status::ok && nlohmann::json::accept(preset.body())) {
          ++succeeded;
        }
      } catch (const std::exception&) {
      }
    });
  }
  for (auto& t : clients) t.join();
  return succeeded;
}

TEST(Load, TwoHundredConcurrentConnectionsAreAllAnsweredWithBoundedMemory) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  ASSERT_TRUE(health_ok(server.port()));
  RssMonitor rss(server);
  const int n = rounds();
  int succeeded = 0;
  for (int r = 0; r < n; ++r) succeeded += wave(server.port());
  EXPECT_EQ(succeeded, n * kConnections);
  const long after = rss.report(std::to_string(n) + " wave(s) of " + std::to_string(kConnections) +
                                " concurrent connections (health + preset GET)");
  EXPECT_TRUE(server.running());
  EXPECT_TRUE(health_ok(server.port()));
  EXPECT_LT(rss.max_kib() - rss.before_kib(), kRssGrowthBoundKib);
  EXPECT_LT(after - rss.before_kib(), kRssGrowthBoundKib);
}

}  // namespace
}  // namespace flextune::server::test
