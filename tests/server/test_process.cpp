// The flextune binary as a user runs it: `flextune serve --port 0` prints its
// address, stops cleanly on SIGTERM, and a kill -9 in the middle of a stream
// of preset writes leaves every preset file whole and valid.
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "flextune/api/document.hpp"
#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_json.hpp"
#include "http_client.hpp"
#include "server_process.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using nlohmann::json;
using http::status;
using http::verb;

std::string scenario_text(double duration_s, const std::string& description) {
  json scenario = json::parse(preset_text("paper-table4"));
  scenario["duration_s"] = duration_s;
  // A long description makes each write take long enough to be cut in the middle.
  scenario["description"] = description;
  return scenario.dump();
}

TEST(ServerProcess, PrintsItsAddressAndStopsCleanlyOnSigterm) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  EXPECT_EQ(send(server.port(), verb::get, "/api/v1/health").result(), status::ok);
  const int wait_status = server.signal_and_wait(SIGTERM);
  ASSERT_TRUE(WIFEXITED(wait_status));
  EXPECT_EQ(WEXITSTATUS(wait_status), 0);
}

TEST(ServerProcess, StopsCleanlyOnSigint) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  const int wait_status = server.signal_and_wait(SIGINT);
  ASSERT_TRUE(WIFEXITED(wait_status));
  EXPECT_EQ(WEXITSTATUS(wait_status), 0);
}

TEST(ServerProcess, KillNineDuringWritesLeavesEveryPresetValid) {
  TemporaryDirectory data;
  constexpr int kWriters = 4;
  std::atomic<int> acknowledged{0};
  {
    ServerProcess server(data.path(), {"--threads", "2"});
    std::atomic<bool> stop{false};
    std::vector<std::thread> writers;
    for (int w = 0; w < kWriters; ++w) {
      writers.emplace_back([&, w] {
        // Bounded: at most 400 PUTs per writer, and they stop at the kill.
        for (int i = 0; i < 400 && !stop; ++i) {
          const std::string body = scenario_text(1.0 + 0.001 * i, std::string(20000 + 97 * i, static_cast<char>('a' + i % 26)));
          try {
            const Response r = send_request(server.port(),
                                            make_request(verb::put, "/api/v1/presets/crash-" + std::to_string(w), body),
                                            std::chrono::seconds(5));
            if (r.result() == status::ok || r.result() == status::created) ++acknowledged;
          } catch (const std::exception&) {
            break;  // the server is gone
          }
        }
      });
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    const int wait_status = server.signal_and_wait(SIGKILL);
    EXPECT_TRUE(WIFSIGNALED(wait_status));
    stop = true;
    for (auto& t : writers) t.join();
  }
  ASSERT_GT(acknowledged.load(), kWriters);  // the kill came in the middle of a stream of writes

  // Every preset file on disk parses and validates as a scenario.
  const auto robots = api::robots_from_directory(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "robots");
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(data.path() / "presets")) {
    if (entry.path().extension() != ".json" || entry.path().filename().string()[0] == '.') continue;
    names.push_back(entry.path().stem().string());
    EXPECT_NO_THROW(api::scenario_from_json(api::read_json_file(entry.path()), robots)) << entry.path();
  }
  EXPECT_GE(names.size(), 1u);
  EXPECT_LE(names.size(), static_cast<std::size_t>(kWriters));

  // A restart serves each of them (and clears any leftover temporary file).
  ServerProcess again(data.path(), {"--threads", "2"});
  for (const auto& name : names) {
    const Response r = send(again.port(), verb::get, "/api/v1/presets/" + name);
    ASSERT_EQ(r.result(), status::ok);
    EXPECT_TRUE(json::accept(r.body()));
  }
  for (const auto& entry : std::filesystem::directory_iterator(data.path() / "presets")) {
    EXPECT_NE(entry.path().filename().string()[0], '.') << entry.path();
  }
}

}  // namespace
}  // namespace flextune::server::test
