// Presets under load (issue 12, items 7 and 8), against the real binary. A
// preset write has its own thread and no longer waits behind simulations
// (a 3 KB PUT took 5.7 s under load). The list is kept in memory with
// descriptions cut, so 50 presets near the size limit are listed in
// milliseconds and health is answered meanwhile (50 presets of 1 MB took
// 1.7 to 2.9 s per listing, 48 MiB each, health stalling for seconds).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <future>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "fault_support.hpp"
#include "http_client.hpp"
#include "server_process.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using nlohmann::json;
using http::status;
using http::verb;

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

TEST(Faults, APresetWriteAnswersAtOnceWhileEverySimulationWorkerIsBusy) {
  TemporaryDirectory data;
  // Two workers, both held by runs that the 4 s budget ends.
  ServerProcess server(data.path(), {"--threads", "2", "--max-simulations", "2", "--budget", "4"});
  const auto port = server.port();
  json slow = json::parse(preset_text("paper-table4-sampled"));
  slow["duration_s"] = 60;  // 60 s sampled at 10 kHz with CVODE: far longer than the budget
  slow["integrator"] = {{"method", "cvode"}};  // (the default fixed step takes about 0.4 s)
  slow["laws"] = json::array({slow["laws"][0]});
  std::vector<std::future<Response>> runs;
  for (int i = 0; i < 2; ++i) {
    runs.push_back(std::async(std::launch::async, [port, body = slow.dump()] {
      return send_request(port, make_request(verb::post, "/api/v1/simulations?points=0", body));
    }));
  }
  bool busy = false;
  for (int i = 0; i < 400 && !busy; ++i) {
    busy = body_json(send(port, verb::get, "/api/v1/health"))["simulations_in_progress"] == 2;
    if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(busy) << "the two runs never held both workers";
  auto start = std::chrono::steady_clock::now();
  const Response put = send(port, verb::put, "/api/v1/presets/under-load", preset_text("paper-table4"));
  const double put_ms = ms_since(start);
  start = std::chrono::steady_clock::now();
  const Response removed = send(port, verb::delete_, "/api/v1/presets/under-load");
  const double delete_ms = ms_since(start);
  const bool still_busy = body_json(send(port, verb::get, "/api/v1/health"))["simulations_in_progress"] == 2;
  EXPECT_EQ(put.result(), status::created) << put.body();
  EXPECT_EQ(removed.result(), status::no_content) << removed.body();
  EXPECT_LT(put_ms, 1000);
  EXPECT_LT(delete_ms, 1000);
  EXPECT_TRUE(still_busy) << "the runs ended before the writes: the test proves nothing";
  for (auto& run : runs) EXPECT_EQ(run.get().result(), status::ok);
  std::cout << "[preset-io] both simulation workers busy (4 s budget): PUT of a 1.6 KB preset " << put_ms
            << " ms, DELETE " << delete_ms << " ms" << std::endl;
}

/// A valid scenario of about `bytes` bytes, most of it its description (ASCII
/// with a two-byte character every 100, to cut among them).
std::string large_preset(std::size_t bytes) {
  json scenario = json::parse(preset_text("paper-table4"));
  std::string description;
  while (description.size() < bytes) description += std::string(98, 'x') + "\xC3\xA9";  // U+00E9
  scenario["description"] = description;
  return scenario.dump();
}

constexpr int kLargePresets = 50;
constexpr std::size_t kLargePresetBytes = 250000;  // under the 256 KiB limit as stored
/// Two clients list for this long (bounded in count too), health checked every 20 ms meanwhile.
constexpr std::chrono::milliseconds kListingFor{1500};
constexpr int kMostListingsPerClient = 2000;

TEST(Faults, FiftyLargePresetsAreListedFastAndHealthIsAnsweredMeanwhile) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  const auto port = server.port();
  const std::string body = large_preset(kLargePresetBytes);
  for (int i = 0; i < kLargePresets; ++i) {
    ASSERT_EQ(send(port, verb::put, "/api/v1/presets/large-" + std::to_string(i), body).result(), status::created);
  }
  HealthProbe probe(port, std::chrono::milliseconds(20));
  std::atomic<double> slowest_ms{0};
  std::atomic<std::size_t> largest_bytes{0};
  std::atomic<int> listed{0};
  std::vector<std::thread> clients;
  const auto until = std::chrono::steady_clock::now() + kListingFor;
  for (int c = 0; c < 2; ++c) {
    clients.emplace_back([&] {
      for (int i = 0; i < kMostListingsPerClient && std::chrono::steady_clock::now() < until; ++i) {
        const auto start = std::chrono::steady_clock::now();
        const Response list = send(port, verb::get, "/api/v1/presets");
        const double ms = ms_since(start);
        if (list.result() != status::ok) continue;
        ++listed;
        if (ms > slowest_ms) slowest_ms = ms;
        if (list.body().size() > largest_bytes) largest_bytes = list.body().size();
      }
    });
  }
  for (auto& t : clients) t.join();
  probe.stop();
  EXPECT_GE(listed.load(), 2);
  const json list = body_json(send(port, verb::get, "/api/v1/presets"));
  int large = 0;
  for (const auto& p : list["presets"]) {
    const std::string description = p["description"];
    EXPECT_LE(description.size(), 1024u) << p["name"];
    if (p["name"].get<std::string>().starts_with("large-")) {
      ++large;
      EXPECT_TRUE(description.ends_with("...")) << description.substr(description.size() - 8);
      EXPECT_TRUE(json::accept(json(description).dump())) << "cut inside a character";
    }
  }
  EXPECT_EQ(large, kLargePresets);
  // The whole description is still in the preset itself.
  EXPECT_EQ(body_json(send(port, verb::get, "/api/v1/presets/large-7"))["description"], json::parse(body)["description"]);
  EXPECT_LT(largest_bytes.load(), 128u << 10);
  EXPECT_LT(slowest_ms.load(), 250);
  EXPECT_EQ(probe.failed(), 0);
  EXPECT_GE(probe.answered(), 10);
  EXPECT_LT(probe.slowest_ms(), 250);
  std::cout << "[preset-list] " << kLargePresets << " presets of " << body.size() << " bytes, 2 clients listing for "
            << kListingFor.count() << " ms: " << listed.load() << " listings of " << largest_bytes.load()
            << " bytes at most, slowest " << slowest_ms.load() << " ms; " << probe.answered()
            << " health checks meanwhile, slowest " << probe.slowest_ms() << " ms" << std::endl;
}

TEST(Faults, APresetOverTheSizeLimitIs413NamingTheLimitAndIsNotStored) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  const Response refused = send(server.port(), verb::put, "/api/v1/presets/too-large", large_preset(300000));
  EXPECT_EQ(refused.result(), status::payload_too_large) << refused.body();
  const json problem = body_json(refused);
  ASSERT_EQ(problem["errors"].size(), 1u);
  EXPECT_EQ(problem["errors"][0]["field"], "(body)");
  EXPECT_EQ(problem["errors"][0]["limit"], "must be at most 262144 bytes (a preset)");
  EXPECT_FALSE(std::filesystem::exists(data.path() / "presets" / "too-large.json"));
  // Every built-in is far within it.
  for (const auto& entry : std::filesystem::directory_iterator(FLEXTUNE_PRESET_DIR)) {
    if (entry.path().extension() == ".json") {
      EXPECT_LT(entry.file_size(), 262144u) << entry.path();
    }
  }
}

}  // namespace
}  // namespace flextune::server::test
