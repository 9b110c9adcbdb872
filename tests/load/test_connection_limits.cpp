// File descriptors (issue 12, item 5), against the real binary. Out of
// descriptors, the listener used to retry accept at once, spinning a core
// (60 to 130 % CPU measured) while health went unanswered; now it waits
// between tries. Over --max-connections a connection is answered 503 at
// once. And the soft open-file limit is raised to the hard one at start.
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <arpa/inet.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "fault_support.hpp"
#include "server_process.hpp"
#include "test_support.hpp"

namespace flextune::server::test {
namespace {

using http::status;

/// CPU time the process has used, user + system (s): fields 14 and 15 of
/// /proc/<pid>/stat, in clock ticks.
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The command name (field 2) may hold spaces: count from the ")" after it.
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string skipped;
  for (int field = 3; field < 14; ++field) fields >> skipped;
  long user_ticks = 0;
  long system_ticks = 0;
  fields >> user_ticks >> system_ticks;
  return static_cast<double>(user_ticks + system_ticks) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

/// The share of one core the process used over `window` (1: one core busy).
double cpu_share(pid_t pid, std::chrono::milliseconds window) {
  const double before = cpu_seconds(pid);
  std::this_thread::sleep_for(window);
  return (cpu_seconds(pid) - before) / std::chrono::duration<double>(window).count();
}

std::size_t open_descriptors(pid_t pid) {
  const std::filesystem::directory_iterator fds("/proc/" + std::to_string(pid) + "/fd");
  return static_cast<std::size_t>(std::distance(fds, std::filesystem::directory_iterator()));
}

/// `count` connections to the server that send nothing, closed on destruction.
class IdleConnections {
 public:
  IdleConnections(unsigned short port, int count) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(port);
    ::inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
    for (int i = 0; i < count; ++i) {
      const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
      // Completes from the kernel's backlog even when the server cannot accept.
      if (fd < 0 || ::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
        throw std::runtime_error("connect failed");
      }
      fds_.push_back(fd);
    }
  }
  ~IdleConnections() { close(); }
  IdleConnections(const IdleConnections&) = delete;
  IdleConnections& operator=(const IdleConnections&) = delete;

  void close() {
    for (const int fd : fds_) ::close(fd);
    fds_.clear();
  }

 private:
  std::vector<int> fds_;
};

/// How long (ms) until health answers 200 again, polling every 20 ms for at most 5 s; -1 if never.
double ms_until_healthy(unsigned short port) {
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(5)) {
    if (health_ok(port, std::chrono::milliseconds(500))) {
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return -1;
}

constexpr double kMostCpuShare = 0.25;  ///< of one core, while idle connections wait

/// True in the AddressSanitizer + UBSan build (scripts/harden), whose server
/// is built alike.
constexpr bool kSanitizedBuild =
#if defined(__SANITIZE_ADDRESS__)
    true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    true;
#else
    false;
#endif
#else
    false;
#endif

TEST(Faults, OutOfFileDescriptorsTheListenerWaitsInsteadOfSpinning) {
  // UBSan's vptr check tests memory with a pipe (sanitizer_common's
  // IsAccessibleMemoryRange), which it cannot open while the server is out
  // of descriptors: the accept warning's formatting is then reported as a
  // member call on an "invalid vptr" (CI run of 1161615). The Release suite
  // runs this test.
  if (kSanitizedBuild) GTEST_SKIP() << "needs free descriptors under the sanitizers";
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  ASSERT_TRUE(health_ok(server.port()));
  // A limit 20 above what the idle server holds: the 21st connection fails
  // with EMFILE, as 1025 did under the soft limit of 1024 the issue found.
  const std::size_t in_use = open_descriptors(server.pid());
  const rlimit low{in_use + 20, in_use + 20};
  ASSERT_EQ(::prlimit(server.pid(), RLIMIT_NOFILE, &low, nullptr), 0);
  IdleConnections idle(server.port(), 100);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double share = cpu_share(server.pid(), std::chrono::seconds(1));
  EXPECT_LT(share, kMostCpuShare) << "the listener spins on EMFILE";
  EXPECT_TRUE(server.running());
  idle.close();
  const double recovered_ms = ms_until_healthy(server.port());
  EXPECT_GE(recovered_ms, 0) << "health never answered once the idle connections closed";
  std::cout << "[descriptors] limit " << low.rlim_cur << " (" << in_use << " in use idle), 100 idle connections: "
            << share * 100 << " % of a core over 1 s; health answered " << recovered_ms
            << " ms after they closed" << std::endl;
}

TEST(Faults, OverTheConnectionCapAConnectionIsAnswered503AtOnce) {
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2", "--max-connections", "16"});
  IdleConnections idle(server.port(), 40);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto start = std::chrono::steady_clock::now();
  Connection probe(server.port(), std::chrono::seconds(5));
  const Response full = probe.round_trip(make_request(http::verb::get, "/api/v1/health"));
  const double answered_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(full.result(), status::service_unavailable) << full.body();
  EXPECT_EQ(std::string(full[http::field::retry_after]), "1");
  EXPECT_FALSE(full.keep_alive());
  const auto problem = body_json(full);
  ASSERT_EQ(problem["errors"].size(), 1u);
  EXPECT_EQ(problem["errors"][0]["field"], "open connections");
  EXPECT_EQ(problem["errors"][0]["value"], "16");
  EXPECT_EQ(problem["errors"][0]["limit"], "must not exceed 16 (flextune serve --max-connections)");
  EXPECT_LT(answered_ms, 1000);
  const double share = cpu_share(server.pid(), std::chrono::seconds(1));
  EXPECT_LT(share, kMostCpuShare);
  idle.close();
  const double recovered_ms = ms_until_healthy(server.port());
  ASSERT_GE(recovered_ms, 0);
  // Every place comes back: the probes' connections end as their EOF is read.
  nlohmann::json health;
  for (int i = 0; i < 50; ++i) {
    Connection after(server.port());
    health = body_json(after.round_trip(make_request(http::verb::get, "/api/v1/health")));
    if (health["open_connections"] == 1) break;  // this one
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(health["open_connections"], 1);
  EXPECT_EQ(health["max_connections"], 16);
  std::cout << "[connections] --max-connections 16, 40 idle connections: the 41st answered 503 in " << answered_ms
            << " ms; " << share * 100 << " % of a core over 1 s; health 200 again " << recovered_ms
            << " ms after they closed" << std::endl;
}

TEST(Faults, TheSoftOpenFileLimitIsRaisedToTheHardOneAtStart) {
  rlimit own{};
  ASSERT_EQ(::getrlimit(RLIMIT_NOFILE, &own), 0);
  if (own.rlim_max <= 256) GTEST_SKIP() << "the hard limit is already low";
  // The child inherits a soft limit of 256, as a shell's `ulimit -Sn 256` would give it.
  rlimit low = own;
  low.rlim_cur = 256;
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &low), 0);
  TemporaryDirectory data;
  ServerProcess server(data.path(), {"--threads", "2"});
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &own), 0);
  rlimit served{};
  ASSERT_EQ(::prlimit(server.pid(), RLIMIT_NOFILE, nullptr, &served), 0);
  EXPECT_EQ(served.rlim_cur, own.rlim_max);
  // A cap the limit cannot hold is refused, naming the limit.
  const std::uint64_t over = own.rlim_max;  // the cap needs 128 descriptors more than this
  if (over <= (1u << 20)) {
    const ProgramRun refused =
        run_flextune({"serve", "--port", "0", "--data-dir", data.path().string(), "--max-connections", std::to_string(over)});
    EXPECT_EQ(refused.exit_code, 2);
    EXPECT_NE(refused.stderr_text.find("--max-connections"), std::string::npos) << refused.stderr_text;
    EXPECT_NE(refused.stderr_text.find("the open-file limit " + std::to_string(own.rlim_max)), std::string::npos)
        << refused.stderr_text;
  }
}

}  // namespace
}  // namespace flextune::server::test
