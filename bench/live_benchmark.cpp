// The live dashboard's load target (issue 5): N live sessions at 1x on the
// real `flextune serve` binary. Reports the server's CPU (user + system
// time from /proc/<pid>/stat over the window, in cores) and the time from an
// `update` to the first frame of the run it started (percentiles), while
// every session retunes every `--update-every` seconds.
//
//   flextune_live_benchmark [--sessions 20] [--seconds 10] [--update-every 0.25]
// (the flextune binary of the same build, started by tests/load's ServerProcess)
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "live_client.hpp"
#include "server_process.hpp"
#include "test_support.hpp"

namespace {

using flextune::server::test::live_message;
using flextune::server::test::LiveClient;
using flextune::server::test::ServerProcess;
using flextune::server::test::TemporaryDirectory;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

/// User + system CPU time of `pid` (s).
double cpu_seconds(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string skip;
  for (int i = 3; i < 14; ++i) fields >> skip;  // fields 3..13
  double utime = 0, stime = 0;
  fields >> utime >> stime;
  return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(p * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(index, values.size() - 1)];
}

struct SessionStats {
  std::vector<double> latencies_ms;
  long frames = 0;
  long coalesced = 0;
  std::string error;
};

/// One session: plays at 1x, retunes every `update_every_s` (alternating the
/// stiffness error), and restarts a run that finishes.
SessionStats run_session(unsigned short port, int index, double seconds, double update_every_s) {
  SessionStats stats;
  try {
    LiveClient client(port);
    client.send(live_message("start", {{"preset", "paper-table4"}, {"speed", 1}}));
    int awaited_run = 0;  // the run whose first frame we wait for (0: none)
    int next_run = 1;
    Clock::time_point sent_at = Clock::now();
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    auto next_update = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(update_every_s * (1 + index % 5) / 5.0));
    int updates = 0;
    while (Clock::now() < end) {
      if (awaited_run == 0 && Clock::now() >= next_update) {
        const double stiffness = (++updates % 2) ? -10.0 : 0.0;
        client.send(live_message("update", {{"patch", {{"model_error_percent", {{"stiffness", stiffness}}}}}}));
        sent_at = Clock::now();
        awaited_run = ++next_run;
        next_update += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(update_every_s));
      }
      auto message = client.read(std::chrono::milliseconds(200));
      if (!message) continue;
      const std::string type = (*message)["type"];
      if (type == "frame") {
        ++stats.frames;
        stats.coalesced += (*message)["coalesced"].get<long>();
        if (awaited_run != 0 && (*message)["run"] == awaited_run) {
          stats.latencies_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - sent_at).count());
          awaited_run = 0;
        }
      } else if (type == "finished" && awaited_run == 0) {
        client.send(live_message("restart"));
        ++next_run;
      } else if (type == "error") {
        stats.error = message->dump();
        return stats;
      }
    }
  } catch (const std::exception& e) {
    stats.error = e.what();
  }
  return stats;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Live sessions against flextune serve: server CPU and update-to-frame latency");
  int sessions = 20;
  double seconds = 10;
  double update_every_s = 0.25;
  unsigned threads = 2;
  app.add_option("--sessions", sessions, "Live sessions at once")->check(CLI::Range(1, 200));
  app.add_option("--seconds", seconds, "Measurement window (s)")->check(CLI::Range(1.0, 120.0));
  app.add_option("--update-every", update_every_s, "Seconds between updates of each session")
      ->check(CLI::Range(0.05, 10.0));
  app.add_option("--threads", threads, "flextune serve --threads")->check(CLI::Range(1u, 64u));
  CLI11_PARSE(app, argc, argv);

  const TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", std::to_string(threads)});
  const long rss_before = server.rss_kib();
  const double cpu_before = cpu_seconds(server.pid());
  const auto began = Clock::now();
  std::vector<SessionStats> results(static_cast<std::size_t>(sessions));
  std::vector<std::thread> clients;
  std::atomic<long> rss_peak{rss_before};
  for (int i = 0; i < sessions; ++i) {
    clients.emplace_back([&, i] { results[static_cast<std::size_t>(i)] = run_session(server.port(), i, seconds, update_every_s); });
  }
  std::thread sampler([&] {
    while (Clock::now() - began < std::chrono::duration<double>(seconds)) {
      rss_peak = std::max(rss_peak.load(), server.rss_kib());
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  for (auto& t : clients) t.join();
  sampler.join();
  const double wall_s = std::chrono::duration<double>(Clock::now() - began).count();
  const double cpu_s = cpu_seconds(server.pid()) - cpu_before;
  const long rss_after = server.rss_kib();
  server.signal_and_wait(SIGTERM);

  std::vector<double> latencies;
  long frames = 0, coalesced = 0;
  int failed = 0;
  for (const auto& r : results) {
    latencies.insert(latencies.end(), r.latencies_ms.begin(), r.latencies_ms.end());
    frames += r.frames;
    coalesced += r.coalesced;
    if (!r.error.empty()) {
      ++failed;
      std::cerr << "session failed: " << r.error << "\n";
    }
  }
  std::printf("sessions %d, window %.1f s, server threads %u, update every %.3f s\n", sessions, wall_s, threads,
              update_every_s);
  std::printf("server CPU: %.2f s in %.1f s = %.3f cores\n", cpu_s, wall_s, cpu_s / wall_s);
  std::printf("frames received: %ld (%.1f per session per second), coalesced ticks: %ld\n", frames,
              static_cast<double>(frames) / sessions / wall_s, coalesced);
  std::printf("update -> first frame of its run (%zu updates): median %.1f ms, p95 %.1f ms, max %.1f ms\n",
              latencies.size(), percentile(latencies, 0.5), percentile(latencies, 0.95),
              latencies.empty() ? 0.0 : *std::max_element(latencies.begin(), latencies.end()));
  std::printf("server RSS: %ld KiB before, %ld KiB peak, %ld KiB after\n", rss_before, rss_peak.load(), rss_after);
  std::printf("failed sessions: %d\n", failed);
  return failed == 0 ? 0 : 1;
}
