// kill -9 in the middle of a stream of preset writes, then a restart: every
// preset whose PUT was acknowledged is served again byte for byte (same
// ETag), every built-in preset is still listed, an unacknowledged write is
// either absent or whole and valid, and no temporary file is left behind.
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "fault_support.hpp"
#include "flextune/api/document.hpp"
#include "flextune/api/robot_directory.hpp"
#include "flextune/api/scenario_json.hpp"
#include "server_process.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using http::status;
using http::verb;

std::string preset_body(int writer, int index) {
  nlohmann::json scenario = nlohmann::json::parse(preset_text("paper-table4"));
  scenario["duration_s"] = 1.0 + 0.001 * index;
  // Tens of KB so that the kill often lands inside a write.
  scenario["description"] = std::string(20000 + 131 * index, static_cast<char>('a' + (writer + index) % 26));
  return scenario.dump();
}

TEST(Faults, KillNineAndRestartKeepEveryAcknowledgedPreset) {
  TemporaryDirectory data;
  std::mutex mutex;
  std::map<std::string, std::string> acknowledged;  // name -> ETag of the acknowledged PUT
  std::vector<std::string> builtins;
  {
    ServerProcess server(data.path(), {"--threads", "2"});
    const nlohmann::json list = body_json(Connection(server.port()).round_trip(make_request(verb::get, "/api/v1/presets")));
    for (const auto& p : list["presets"]) {
      if (p["builtin"]) builtins.push_back(p["name"]);
    }
    constexpr int kWriters = 4;
    std::atomic<bool> stop{false};
    std::vector<std::thread> writers;
    for (int w = 0; w < kWriters; ++w) {
      writers.emplace_back([&, w] {
        // Bounded: at most 300 PUTs per writer, each to a new name.
        for (int i = 0; i < 300 && !stop; ++i) {
          const std::string name = "w" + std::to_string(w) + "-" + std::to_string(i);
          try {
            Connection c(server.port(), std::chrono::seconds(5));
            const Response r = c.round_trip(make_request(verb::put, "/api/v1/presets/" + name, preset_body(w, i)));
            if (r.result() == status::created) {
              const std::lock_guard lock(mutex);
              acknowledged[name] = std::string(r[http::field::etag]);
            }
          } catch (const std::exception&) {
            return;  // the server is gone
          }
        }
      });
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    const int wait_status = server.signal_and_wait(SIGKILL);
    EXPECT_TRUE(WIFSIGNALED(wait_status));
    stop = true;
    for (auto& t : writers) t.join();
  }
  ASSERT_GT(acknowledged.size(), 4u) << "the kill must come in the middle of a stream of writes";
  ASSERT_FALSE(builtins.empty());

  ServerProcess again(data.path(), {"--threads", "2"});
  Connection c(again.port());
  for (const auto& [name, etag] : acknowledged) {
    const Response r = c.round_trip(make_request(verb::get, "/api/v1/presets/" + name));
    ASSERT_EQ(r.result(), status::ok) << name;
    EXPECT_EQ(std::string(r[http::field::etag]), etag) << name;
  }
  std::size_t listed_builtins = 0;
  const nlohmann::json list = body_json(c.round_trip(make_request(verb::get, "/api/v1/presets")));
  for (const auto& p : list["presets"]) {
    if (p["builtin"]) ++listed_builtins;
  }
  EXPECT_EQ(listed_builtins, builtins.size());
  // Files the kill may have cut: present only whole and valid.
  const auto robots = api::robots_from_directory(std::filesystem::path(FLEXTUNE_PRESET_DIR) / "robots");
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(data.path() / "presets")) {
    EXPECT_NE(entry.path().filename().string()[0], '.') << "temporary file left: " << entry.path();
    if (entry.path().extension() != ".json") continue;
    ++files;
    EXPECT_NO_THROW(api::scenario_from_json(api::read_json_file(entry.path()), robots)) << entry.path();
  }
  EXPECT_GE(files, acknowledged.size());
  EXPECT_LE(files, acknowledged.size() + 4);  // at most one unacknowledged write per writer
  std::cout << "[kill -9] " << acknowledged.size() << " acknowledged presets, " << files
            << " files after the restart, all served with their ETag" << std::endl;
}

}  // namespace
}  // namespace flextune::server::test
