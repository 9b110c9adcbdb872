// The bounded totals of issue 12 (items 2 to 4, 6), against the real binary:
// a request's memory follows the points it asks for, a client that leaves
// frees its slot at once, a request ends at its wall-clock budget, a sweep
// runs on the server's threads, live runs do not queue REST work, and a
// live client that sends fast and reads gets every reply.
#include <dirent.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "connection.hpp"
#include "flextune/metrics.hpp"
#include "flextune/sample_rows.hpp"
#include "fault_support.hpp"
#include "live_client.hpp"
#include "rss_monitor.hpp"
#include "server_process.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using namespace std::chrono_literals;
using http::status;
using http::verb;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// The paper's comparison with `laws` of its laws (1 to 3), over
/// `duration_s` of simulated time sampled every `output_period_s`.
json paper_scenario(std::size_t laws, double duration_s, double output_period_s) {
  json scenario = json::parse(preset_text("paper-table4"));
  scenario["laws"].erase(scenario["laws"].begin() + static_cast<std::ptrdiff_t>(laws), scenario["laws"].end());
  scenario["duration_s"] = duration_s;
  scenario["output_period_s"] = output_period_s;
  return scenario;
}

std::string simulation_bytes(const json& scenario, std::size_t points) {
  std::ostringstream out;
  out << make_request(verb::post, "/api/v1/simulations?points=" + std::to_string(points), scenario.dump());
  return out.str();
}

/// Threads of the process (entries of /proc/<pid>/task).
int thread_count(pid_t pid) {
  DIR* dir = opendir(("/proc/" + std::to_string(pid) + "/task").c_str());
  if (!dir) return -1;
  int count = 0;
  while (const dirent* entry = readdir(dir)) count += entry->d_name[0] != '.';
  closedir(dir);
  return count;
}

TEST(RequestBounds, ASimulationsMemoryFollowsThePointsItAsksFor) {
  // Two laws of 20 s at output_period_s 1e-5 (2 million samples each), 2
  // points asked for. Each law runs until its 3 s budget: before the series
  // was thinned while it ran, every sample computed was kept (120 bytes each).
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2", "--budget", "3"});
  RssMonitor rss(server);
  Connection c(server.port(), 60s);
  const auto started = Clock::now();
  const Response answer =
      c.round_trip(make_request(verb::post, "/api/v1/simulations?points=2", paper_scenario(2, 20, 1e-5).dump()));
  const double took_s = seconds_since(started);
  rss.report("2 laws x 2e6 samples at points=2, 3 s budget each (" + std::to_string(took_s) + " s)");
  ASSERT_EQ(answer.result(), status::ok) << answer.body();
  const json body = json::parse(answer.body());
  for (const auto& law : body["laws"]) EXPECT_LE(law["series"]["t_s"].size(), 2u);
  // 96 MiB in a Release build (236 MB before the series was thinned while it ran).
  EXPECT_LT(rss.max_kib() - rss.before_kib(), kRssGrowthBoundKib);
}

TEST(RequestBounds, ARequestOverTheWorkBoundIsRefusedBeforeItRuns) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  json scenario = paper_scenario(3, 20, 1e-5);
  for (int i = 0; i < 13; ++i) {
    json law = scenario["laws"][static_cast<std::size_t>(i % 3)];
    law["label"] = "copy " + std::to_string(i);
    scenario["laws"].push_back(law);
  }
  Connection c(server.port());
  const auto started = Clock::now();
  const Response answer = c.round_trip(make_request(verb::post, "/api/v1/simulations?points=2", scenario.dump()));
  EXPECT_LT(seconds_since(started), 1.0);
  ASSERT_EQ(answer.result(), status::unprocessable_entity) << answer.body();
  const json issue = json::parse(answer.body())["errors"][0];
  EXPECT_EQ(issue["field"], "laws");
  EXPECT_EQ(issue["value"], "16 laws x 2000001 samples = 32000016 samples");
  EXPECT_NE(issue["limit"].get<std::string>().find("must not exceed 20000000 samples in one request"), std::string::npos)
      << issue;
}

/// 16 laws, sampled at 10 kHz with CVODE, which stops at every tick: some
/// 6 s of computing in all on this machine (the fixed step, the sampled
/// default, would take about a tenth of that).
json abandoned_scenario(double duration_s) {
  json scenario = paper_scenario(3, duration_s, 1e-3);
  scenario["timing"] = {{"mode", "sampled"}, {"rate_Hz", 10000}};
  scenario["integrator"] = {{"method", "cvode"}};
  for (int i = 0; i < 13; ++i) {
    json law = scenario["laws"][static_cast<std::size_t>(i % 3)];
    law["label"] = "copy " + std::to_string(i);
    scenario["laws"].push_back(law);
  }
  return scenario;
}

TEST(RequestBounds, AClientThatLeavesFreesItsSimulationSlotAtOnce) {
  // One slot, held by a request of some 30 s whose client leaves after 0.3 s.
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2", "--max-simulations", "1", "--budget", "20"});
  const std::string quick = paper_scenario(1, 0.2, 1e-3).dump();
  for (const bool abrupt : {true, false}) {
    {
      Connection leaving(server.port());
      // Another duration each time: a run that ended would be answered from the cache.
      ASSERT_TRUE(leaving.send_raw(simulation_bytes(abandoned_scenario(abrupt ? 20 : 19.9), 0)));
      std::this_thread::sleep_for(300ms);
      if (abrupt) leaving.reset();  // else the destructor closes it with a FIN
    }
    const auto left = Clock::now();
    Response answer;
    do {
      Connection c(server.port(), 30s);
      answer = c.round_trip(make_request(verb::post, "/api/v1/simulations?points=0", quick));
      if (answer.result() == status::too_many_requests) std::this_thread::sleep_for(20ms);
    } while (answer.result() == status::too_many_requests && seconds_since(left) < 25);
    const double freed_after_s = seconds_since(left);
    std::cout << "[slot] " << (abrupt ? "reset" : "FIN") << ": the next simulation was served " << freed_after_s
              << " s after the client left" << std::endl;
    EXPECT_EQ(answer.result(), status::ok) << answer.body();
    EXPECT_LT(freed_after_s, 1.0);
  }
}

TEST(RequestBounds, ARequestEndsAtItsWallClockBudget) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2", "--budget", "20", "--request-budget", "1"});
  Connection c(server.port(), 30s);
  // Three laws that would take their 20 s budget each: 60 s without the request's budget.
  auto started = Clock::now();
  const Response simulated =
      c.round_trip(make_request(verb::post, "/api/v1/simulations?points=10", paper_scenario(3, 20, 1e-5).dump()));
  const double simulated_s = seconds_since(started);
  ASSERT_EQ(simulated.result(), status::ok) << simulated.body();
  EXPECT_LT(simulated_s, 2.0);
  const json simulated_body = json::parse(simulated.body());  // a range-for would not keep a temporary's member alive
  // A law may end within the budget; the laws after the deadline are cut by it.
  int cut = 0;
  for (const auto& law : simulated_body["laws"]) {
    if (law["divergence"]["kind"] == "none") continue;
    ++cut;
    EXPECT_EQ(law["divergence"]["kind"], "budget") << law["label"];
    EXPECT_NE(law["divergence"]["summary"].get<std::string>().find("the request's wall-clock budget of 1 s"),
              std::string::npos)
        << law["divergence"];
  }
  EXPECT_GE(cut, 1);
  EXPECT_EQ(simulated_body["laws"].back()["divergence"]["kind"], "budget");
  // A sweep answers 503 rather than part of its grid: 27 sampled runs,
  // with CVODE, whose rigid runs take some 2 s each (the fixed step ran the
  // whole grid in 0.77 s on the CI machine, inside the budget).
  json sampled = paper_scenario(3, 20, 1e-3);
  sampled["timing"] = {{"mode", "sampled"}, {"rate_Hz", 10000}};
  sampled["integrator"] = {{"method", "cvode"}};
  const json sweep = {{"scenario", sampled},
                      {"parameter", "model_error_percent.damping"},
                      {"from", -20},
                      {"to", 20},
                      {"step", 5}};
  started = Clock::now();
  const Response swept = c.round_trip(make_request(verb::post, "/api/v1/sensitivity", sweep.dump()));
  const double swept_s = seconds_since(started);
  std::cout << "[budget] 3 laws: 200 after " << simulated_s << " s; a sweep of 9 values: " << swept.result_int()
            << " after " << swept_s << " s (request budget 1 s)" << std::endl;
  ASSERT_EQ(swept.result(), status::service_unavailable) << swept.body();
  EXPECT_LT(swept_s, 2.0);
  const json problem = json::parse(swept.body());
  EXPECT_EQ(problem["errors"][0]["field"], "(request)");
  EXPECT_NE(problem["detail"].get<std::string>().find("the sweep stopped after"), std::string::npos) << problem;
}

TEST(RequestBounds, ASweepRunsOnTheServersWorkersWithoutThreadsOfItsOwn) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  ASSERT_TRUE(health_ok(server.port()));
  const int idle = thread_count(server.pid());
  std::atomic<int> most{idle};
  std::atomic<bool> sweeping{true};
  std::thread watcher([&] {
    while (sweeping) {
      most = std::max(most.load(), thread_count(server.pid()));
      std::this_thread::sleep_for(5ms);
    }
  });
  const json sweep = {{"scenario", paper_scenario(3, 2, 1e-3)},
                      {"parameter", "model_error_percent.damping"},
                      {"from", -20},
                      {"to", 20},
                      {"step", 5}};
  Connection c(server.port(), 60s);
  const Response answer = c.round_trip(make_request(verb::post, "/api/v1/sensitivity", sweep.dump()));
  sweeping = false;
  watcher.join();
  std::cout << "[threads] idle " << idle << ", at most " << most << " during a sweep of 9 values" << std::endl;
  ASSERT_EQ(answer.result(), status::ok) << answer.body();
  EXPECT_EQ(json::parse(answer.body())["points"].size(), 9u);
  EXPECT_EQ(most.load(), idle);
}

/// A live start of `laws` copies of the paper's laws over the longest run a
/// session allows at 1 ms (6 s for 16 laws, 30 s for 3), as fast as possible.
json heavy_live_start(std::size_t laws, bool sampled = false) {
  json scenario = json::parse(preset_text("paper-table4"));
  // Sampled at 10 kHz with CVODE, which stops at every tick: some 0.1 s of
  // computing per law.
  if (sampled) {
    scenario["timing"] = {{"mode", "sampled"}, {"rate_Hz", 10000}};
    scenario["integrator"] = {{"method", "cvode"}};
  }
  scenario["duration_s"] = std::min(30.0, 96000.0 / static_cast<double>(laws) * 1e-3);
  json all = json::array();
  for (std::size_t i = 0; i < laws; ++i) {
    json law = scenario["laws"][i % 3];
    law["label"] = "law " + std::to_string(i);
    all.push_back(law);
  }
  scenario["laws"] = all;
  return live_message("start", {{"scenario", scenario}, {"speed", "max"}});
}

TEST(RequestBounds, LiveRunsDoNotQueueRestSimulationsAndHealthCountsThem) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  LiveClient first(server.port());
  LiveClient second(server.port());
  first.send(heavy_live_start(16, true));
  second.send(heavy_live_start(16, true));
  first.read_until("started", 10s);
  second.read_until("started", 10s);
  Connection c(server.port(), 30s);
  const json health = json::parse(c.round_trip(make_request(verb::get, "/api/v1/health")).body());
  EXPECT_EQ(health["live_sessions"], 2);
  // 32 laws on the live pool's 2 threads: at most 2 computing, the rest waiting.
  EXPECT_LE(health["live_laws_computing"].get<int>(), 2) << health;
  EXPECT_GE(health["live_laws_computing"].get<int>() + health["live_laws_waiting"].get<int>(), 16) << health;
  const auto started = Clock::now();
  const Response answer =
      c.round_trip(make_request(verb::post, "/api/v1/simulations?points=100", paper_scenario(3, 0.2, 1e-3).dump()));
  const double took_s = seconds_since(started);
  std::cout << "[live] a 0.2 s REST simulation took " << took_s << " s beside two live 16-law runs; health " << health
            << std::endl;
  ASSERT_EQ(answer.result(), status::ok);
  EXPECT_LT(took_s, 2.0);
}

TEST(RequestBounds, AFastLiveSenderThatReadsGetsEveryReply) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  LiveClient client(server.port());
  ASSERT_EQ(client.read_until("hello", 10s)["type"], "hello");
  constexpr int kCommands = 300;
  for (int i = 0; i < kCommands; ++i) client.send(live_message("pause", {{"id", "p" + std::to_string(i)}}));
  int replies = 0;
  while (replies < kCommands) {
    const auto message = client.read(10s);
    ASSERT_TRUE(message) << "after " << replies << " replies";
    if ((*message)["type"] == "state") {
      EXPECT_EQ((*message)["in_reply_to"], "p" + std::to_string(replies));
      ++replies;
    }
  }
  EXPECT_EQ(replies, kCommands);
}

TEST(RequestBounds, ALiveClientThatStopsReadingIsClosedOnceItsWritesStall) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  LiveClient silent(server.port());
  json scenario = json::parse(preset_text("paper-table4"));
  scenario["duration_s"] = 30;
  silent.send(live_message("start", {{"scenario", scenario}, {"speed", 10}, {"max_points_per_frame", 200}}));
  HealthProbe probe(server.port(), 200ms);
  // 10 s without a write completing, then the close frame's 2 s of grace.
  std::this_thread::sleep_for(14s);
  probe.stop();
  EXPECT_EQ(probe.failed(), 0);
  // Everything the client had not read, then the end of the connection.
  bool ended = false;
  int messages = 0;
  try {
    while (silent.read(3s)) ++messages;
  } catch (const boost::system::system_error& e) {
    ended = true;
    std::cout << "[live] the silent client read " << messages << " messages, then: " << e.what() << " (close code "
              << silent.close_reason().code << ")" << std::endl;
  }
  EXPECT_TRUE(ended);
}

TEST(RequestBounds, ALiveSessionsMemoryIsBoundedWhateverItsNumberOfLaws) {
  // The largest live runs the server accepts, in paused sessions that never
  // read (their buffers fill up with the whole run): 16 laws of 6 s and 3 laws of 30 s at 1 ms, both
  // under 96000 samples of 136 bytes (13.1 MB). 16 laws of 30 s (65 MB a
  // session when only the law was bounded) is refused.
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  {
    LiveClient refused(server.port());
    json too_long = heavy_live_start(16);
    too_long["scenario"]["duration_s"] = 30;
    refused.send(too_long);
    const json error = refused.read_until("error", 10s);
    EXPECT_EQ(error["errors"][0]["field"], "duration_s") << error;
  }
  RssMonitor rss(server);
  constexpr int kSessions = 4;
  std::vector<std::unique_ptr<LiveClient>> silent;
  for (int i = 0; i < kSessions; ++i) {
    silent.push_back(std::make_unique<LiveClient>(server.port()));
    silent.back()->send(heavy_live_start(i % 2 == 0 ? 16 : 3));
    // Paused: the laws are still computed, and nothing is taken from their buffers.
    silent.back()->send(live_message("pause"));
  }
  // Until every law is computed (the buffers are then full).
  const auto until = Clock::now() + 30s;
  json health;
  do {
    std::this_thread::sleep_for(200ms);
    Connection c(server.port());
    health = json::parse(c.round_trip(make_request(verb::get, "/api/v1/health")).body());
  } while (health["live_laws_computing"].get<int>() + health["live_laws_waiting"].get<int>() > 0 && Clock::now() < until);
  const long peak = rss.max_kib();
  for (auto& client : silent) client->drop();
  rss.report(std::to_string(kSessions) + " silent live sessions at the sample bound (16 x 6 s and 3 x 30 s at 1 ms)");
  constexpr long kSessionBoundKib = static_cast<long>(96000 * SampleRows::row_doubles(kJoints) * sizeof(double) / 1024);
  std::cout << "[live] peak growth " << peak - rss.before_kib() << " KiB for " << kSessions << " sessions; bound "
            << kSessionBoundKib << " KiB of samples each" << std::endl;
  // AddressSanitizer's quarantine keeps freed memory (kRssGrowthBoundKib is 400 MiB there).
  EXPECT_LT(peak - rss.before_kib(), std::max(kSessions * kSessionBoundKib * 3 / 2, kRssGrowthBoundKib - 96 * 1024));
}

}  // namespace
}  // namespace flextune::server::test
