// Slowloris: clients that send their headers a byte every 100 ms. The
// server (started with --io-timeout 2) closes each of them once its read
// has taken 2 s, while health checks from other clients keep succeeding.
#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "fault_support.hpp"
#include "rss_monitor.hpp"
#include "server_process.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

constexpr int kSlowClients = 50;
constexpr int kIoTimeout_s = 2;

TEST(Faults, SlowHeadersAreCutAtTheIoTimeoutWhileHealthChecksSucceed) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2", "--io-timeout", std::to_string(kIoTimeout_s)});
  RssMonitor rss(server);
  HealthProbe probe(server.port(), std::chrono::milliseconds(100));
  std::atomic<int> cut{0};
  std::atomic<double> longest_s{0};
  std::vector<std::thread> slow;
  for (int i = 0; i < kSlowClients; ++i) {
    slow.emplace_back([&] {
      Connection connection(server.port());
      // A header that would take 60 s at this pace; bounded by the loop.
      const std::string header = "GET /api/v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: " + std::string(600, 'a');
      const auto start = std::chrono::steady_clock::now();
      for (const char c : header) {
        if (!connection.send_raw(std::string_view(&c, 1)) || connection.ended_within(std::chrono::milliseconds(100))) {
          const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          if (s > longest_s) longest_s = s;
          ++cut;
          return;
        }
        if (std::chrono::steady_clock::now() - start > std::chrono::seconds(4 * kIoTimeout_s)) return;  // not cut: fails below
      }
    });
  }
  for (auto& t : slow) t.join();
  probe.stop();
  rss.report(std::to_string(kSlowClients) + " slowloris clients (one header byte per 100 ms, --io-timeout 2)");
  EXPECT_EQ(cut.load(), kSlowClients);
  EXPECT_LE(longest_s.load(), kIoTimeout_s + 1.0);
  EXPECT_GE(probe.answered(), 10);
  EXPECT_EQ(probe.failed(), 0);
  std::cout << "[slowloris] slow clients cut after at most " << longest_s.load() << " s; " << probe.answered()
            << " health checks answered meanwhile, slowest " << probe.slowest_ms() << " ms" << std::endl;
  EXPECT_TRUE(server.running());
}

}  // namespace
}  // namespace flextune::server::test
