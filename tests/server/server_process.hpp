// `flextune serve` as a child process on a free 127.0.0.1 port (--port 0,
// the address read back from its first line), with its resident memory read
// from /proc/<pid>/status. SIGKILLed on destruction if still running.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace flextune::server::test {

class ServerProcess {
 public:
  /// Starts FLEXTUNE_BINARY serve --port 0 --quiet --data-dir `data_dir`
  /// followed by `extra_arguments`, with `environment` ("NAME=value") added.
  ServerProcess(const std::filesystem::path& data_dir, const std::vector<std::string>& extra_arguments = {},
                const std::vector<std::string>& environment = {});
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  [[nodiscard]] unsigned short port() const { return port_; }
  [[nodiscard]] pid_t pid() const { return pid_; }

  /// VmRSS of the process (KiB); throws when the process is gone.
  [[nodiscard]] long rss_kib() const;

  /// True while the process has not exited.
  [[nodiscard]] bool running();

  /// Sends `signal` and waits (at most 10 s) for the exit; returns the wait status.
  int signal_and_wait(int signal);

 private:
  pid_t pid_ = -1;
  unsigned short port_ = 0;
};

/// Runs FLEXTUNE_BINARY with `arguments` to its end (at most `timeout`);
/// returns the exit status and what it wrote to stderr.
struct ProgramRun {
  int exit_code = -1;
  std::string stderr_text;
};
ProgramRun run_flextune(const std::vector<std::string>& arguments, const std::vector<std::string>& environment = {},
                        std::chrono::seconds timeout = std::chrono::seconds(20));

}  // namespace flextune::server::test
