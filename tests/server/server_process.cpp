#include "server_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <thread>

namespace flextune::server::test {
namespace {

/// argv and envp for execve: the binary, then `arguments`; this process's
/// environment plus `environment`.
struct ExecArguments {
  std::vector<std::string> argv_text;
  std::vector<std::string> env_text;
  std::vector<char*> argv;
  std::vector<char*> envp;

  ExecArguments(const std::vector<std::string>& arguments, const std::vector<std::string>& environment) {
    argv_text.push_back(FLEXTUNE_BINARY);
    argv_text.insert(argv_text.end(), arguments.begin(), arguments.end());
    for (char** e = environ; *e; ++e) env_text.emplace_back(*e);
    env_text.insert(env_text.end(), environment.begin(), environment.end());
    for (auto& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (auto& e : env_text) envp.push_back(e.data());
    envp.push_back(nullptr);
  }
};

/// Waits for `pid` at most `timeout`; true with its status when it exited.
bool wait_for_exit(pid_t pid, std::chrono::milliseconds timeout, int& wait_status) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &wait_status, WNOHANG) == pid) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace

ServerProcess::ServerProcess(const std::filesystem::path& data_dir, const std::vector<std::string>& extra_arguments,
                             const std::vector<std::string>& environment) {
  std::vector<std::string> arguments{"serve", "--port", "0", "--quiet", "--data-dir", data_dir.string()};
  arguments.insert(arguments.end(), extra_arguments.begin(), extra_arguments.end());
  ExecArguments exec(arguments, environment);
  int out[2];
  if (::pipe(out) != 0) throw std::runtime_error("pipe failed");
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    ::close(out[0]);
    ::close(out[1]);
    ::execve(exec.argv[0], exec.argv.data(), exec.envp.data());
    ::_exit(127);
  }
  ::close(out[1]);
  // The first line names the address: "FlexTune serving http://127.0.0.1:PORT/".
  std::string line;
  char c = 0;
  while (::read(out[0], &c, 1) == 1 && c != '\n') line += c;
  ::close(out[0]);
  std::smatch match;
  if (!std::regex_search(line, match, std::regex(R"(^FlexTune serving http://127\.0\.0\.1:(\d+)/$)"))) {
    throw std::runtime_error("unexpected first line: " + line);
  }
  port_ = static_cast<unsigned short>(std::stoi(match[1]));
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

long ServerProcess::rss_kib() const {
  std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      long kib = 0;
      status >> kib;
      return kib;
    }
    status.ignore(1 << 20, '\n');
  }
  throw std::runtime_error("no VmRSS for process " + std::to_string(pid_));
}

bool ServerProcess::running() {
  if (pid_ <= 0) return false;
  int wait_status = 0;
  if (::waitpid(pid_, &wait_status, WNOHANG) == pid_) {
    pid_ = -1;
    return false;
  }
  return true;
}

int ServerProcess::signal_and_wait(int signal) {
  ::kill(pid_, signal);
  int wait_status = 0;
  if (!wait_for_exit(pid_, std::chrono::seconds(10), wait_status)) {
    throw std::runtime_error("the server did not exit within 10 s");
  }
  pid_ = -1;
  return wait_status;
}

ProgramRun run_flextune(const std::vector<std::string>& arguments, const std::vector<std::string>& environment,
                        std::chrono::seconds timeout) {
  ExecArguments exec(arguments, environment);
  int err[2];
  if (::pipe(err) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::dup2(err[1], STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, STDOUT_FILENO);
    ::close(err[0]);
    ::close(err[1]);
    ::execve(exec.argv[0], exec.argv.data(), exec.envp.data());
    ::_exit(127);
  }
  ::close(err[1]);
  ProgramRun run;
  // The refusals under test are immediate; a program still running at the
  // deadline (one that wrongly started serving) is killed, and EOF follows.
  std::thread reaper([&] {
    int wait_status = 0;
    if (!wait_for_exit(pid, timeout, wait_status)) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &wait_status, 0);
    }
    run.exit_code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  });
  char buffer[4096];
  ssize_t n = 0;
  while ((n = ::read(err[0], buffer, sizeof buffer)) > 0) run.stderr_text.append(buffer, static_cast<std::size_t>(n));
  ::close(err[0]);
  reaper.join();
  return run;
}

}  // namespace flextune::server::test
