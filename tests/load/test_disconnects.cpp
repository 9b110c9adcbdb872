// Clients that vanish: a reset right after sending a simulation (the server
// simulates, then fails to write), a reset in the middle of a request body,
// and a reset after the first bytes of a large response. The server stays
// up, frees its simulation slots (a later simulation is not refused with
// 429) and its memory stays bounded.
#include <sstream>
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

/// The paper's comparison shortened to `duration_s` of simulated time.
std::string short_scenario(double duration_s) {
  nlohmann::json scenario = nlohmann::json::parse(preset_text("paper-table4"));
  scenario["duration_s"] = duration_s;
  return scenario.dump();
}

std::string wire_bytes(const Request& request) {
  std::ostringstream out;
  out << request;
  return out.str();
}

TEST(Faults, AbruptDisconnectsLeaveTheServerUpWithItsSlotsFree) {
  TemporaryDirectory data;
  // Two simulation slots: a slot leaked by a vanished client would show as 429.
  ServerProcess server(data.path(), {"--threads", "2", "--max-simulations", "2"});
  RssMonitor rss(server);
  HealthProbe probe(server.port(), std::chrono::milliseconds(100));
  const std::string body = short_scenario(0.3);
  const std::string request = wire_bytes(make_request(verb::post, "/api/v1/simulations?points=2000", body));

  // 1. Send a whole simulation request, then reset before the answer.
  for (int i = 0; i < 20; ++i) {
    Connection c(server.port());
    ASSERT_TRUE(c.send_raw(request));
    c.reset();
  }
  // 2. Reset in the middle of the body.
  for (int i = 0; i < 20; ++i) {
    Connection c(server.port());
    ASSERT_TRUE(c.send_raw(std::string_view(request).substr(0, request.size() / 2)));
    c.reset();
  }
  // 3. Reset after the first bytes of a large answer (all series points).
  const std::string full_series = wire_bytes(make_request(verb::post, "/api/v1/simulations?points=20000", body));
  for (int i = 0; i < 5; ++i) {
    Connection c(server.port(), std::chrono::seconds(60));
    ASSERT_TRUE(c.send_raw(full_series));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    c.reset();
  }
  // The slots come back once the abandoned simulations end (each well under 10 s).
  Response answer;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  do {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    Connection c(server.port(), std::chrono::seconds(60));
    answer = c.round_trip(make_request(verb::post, "/api/v1/simulations?points=0", body));
  } while (answer.result() == status::too_many_requests && std::chrono::steady_clock::now() < deadline);
  EXPECT_EQ(answer.result(), status::ok) << answer.body();
  probe.stop();
  rss.report("45 abrupt disconnects (after a request, mid-body, mid-response)");
  EXPECT_TRUE(server.running());
  EXPECT_EQ(probe.failed(), 0);
  EXPECT_GE(probe.answered(), 1);
  EXPECT_LT(rss.max_kib() - rss.before_kib(), kRssGrowthBoundKib);
}

}  // namespace
}  // namespace flextune::server::test
