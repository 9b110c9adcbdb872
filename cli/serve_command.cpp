// flextune serve [--host 127.0.0.1] [--port 8080] [--data-dir DIR] [--threads N]
//                [--max-connections N] [--expose --token TOKEN]
// The HTTP server: the web page and the REST API under /api/v1.
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "commands.hpp"
#include "flextune/errors.hpp"
#include "flextune/server/access_token.hpp"
#include "flextune/server/open_file_limit.hpp"
#include "flextune/server/server.hpp"
#include "preset_paths.hpp"

namespace flextune::cli {
namespace {

struct ServeOptions {
  server::ServerSettings settings;
  std::string data_dir;
  std::string web_dir = FLEXTUNE_WEB_DIR;
  unsigned threads = 0;
  std::size_t max_simulations = 0;
  bool quiet = false;
  int io_timeout_s = 30;
  bool max_connections_given = false;
};

/// The connection cap within the open-file limit `open_files`: the
/// default is lowered to fit it, a --max-connections beyond it refused.
void fit_connections_to_file_limit(ServeOptions& o, std::uint64_t open_files, IssueCollector& issues) {
  const std::uint64_t reserved = server::kMaxConnectionRefusals + server::kDescriptorsBesideConnections;
  const std::uint64_t room = open_files > reserved ? open_files - reserved : 0;
  std::size_t& cap = o.settings.max_connections;
  if (cap <= room) return;
  if (o.max_connections_given || room == 0) {
    issues.add("--max-connections", std::to_string(cap),
               "must be at most " + std::to_string(room) + ": the open-file limit " + std::to_string(open_files) +
                   " less " + std::to_string(reserved) + " descriptors for refusals and files (raise it with ulimit -n)");
    return;
  }
  cap = static_cast<std::size_t>(room);
}

/// $XDG_DATA_HOME/flextune, else ~/.local/share/flextune, else ./flextune-data.
std::filesystem::path default_data_dir() {
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "flextune";
  if (const char* home = std::getenv("HOME"); home && *home) {
    return std::filesystem::path(home) / ".local" / "share" / "flextune";
  }
  return "flextune-data";
}

int run(ServeOptions& o) {
  IssueCollector issues;
  if (o.threads > 64) issues.add("--threads", std::to_string(o.threads), "must be in [1, 64] (0: one per core)");
  if (o.max_simulations > 1024) issues.add("--max-simulations", std::to_string(o.max_simulations), "must be <= 1024");
  // Before any connection: the soft limit is often 1024, far below the hard one.
  const std::uint64_t open_files = server::raise_open_file_limit();
  fit_connections_to_file_limit(o, open_files, issues);
  issues.throw_if_any();
  auto& s = o.settings;
  s.threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  s.max_concurrent_simulations = o.max_simulations;
  s.presets_dir = presets_directory();
  s.data_dir = o.data_dir.empty() ? default_data_dir() : std::filesystem::path(o.data_dir);
  s.web_dir = o.web_dir;
  s.docs_dir = FLEXTUNE_DOCS_DIR;
  s.log_requests = !o.quiet;
  s.io_timeout = std::chrono::seconds(o.io_timeout_s);
  // The token from the environment keeps it out of `ps` and the shell history.
  if (const char* token = std::getenv("FLEXTUNE_TOKEN"); s.access_token.empty() && token) s.access_token = token;
  server::check_exposure(s);
  server::Server server(s);
  server.stop_on_signals();
  std::cout << "FlexTune serving http://" << (s.host.find(':') != std::string::npos ? "[" + s.host + "]" : s.host)
            << ":" << server.port() << "/" << std::endl;
  std::cerr << "flextune serve: user presets in " << s.data_dir.string() << ", " << s.threads << " threads, "
            << s.simulation_capacity() << " concurrent simulations and " << s.max_connections
            << " connections at most (open-file limit " << open_files << "); Ctrl-C stops" << std::endl;
  server.run();
  std::cerr << "flextune serve: stopped" << std::endl;
  return 0;
}

}  // namespace

Command add_serve_command(CLI::App& app) {
  auto options = std::make_shared<ServeOptions>();
  CLI::App* sub = app.add_subcommand("serve", "Serve the web page and the REST API (/api/v1)");
  sub->add_option("--host", options->settings.host, "Address to bind (default 127.0.0.1: this machine only; any other needs --expose)");
  sub->add_option("--port", options->settings.port, "TCP port (0: any free port; the address is printed)");
  sub->add_option("--data-dir", options->data_dir, "Folder for user presets (default ~/.local/share/flextune)");
  sub->add_option("--threads", options->threads, "I/O threads and simulation workers, each (0: one per core)");
  sub->add_option("--max-simulations", options->max_simulations,
                  "Simulations running or queued at once before 429 (0: 2 x threads)");
  sub->add_option("--web-dir", options->web_dir, "Static files to serve (default: the repository's web/)");
  sub->add_option("--budget", options->settings.simulation_budget_s, "Wall-clock budget of each simulated law (s)")
      ->check(CLI::Range(0.01, 600.0));
  sub->add_option("--request-budget", options->settings.request_budget_s,
                  "Wall-clock budget of a whole request, every law and sweep point together (s)")
      ->check(CLI::Range(0.01, 3600.0));
  sub->add_option("--max-live-sessions", options->settings.max_live_sessions,
                  "Live (WebSocket) sessions at once before 503")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1024}));
  sub->add_option("--max-connections", options->settings.max_connections,
                  "HTTP and live connections open at once; one more is answered 503 (default 1000, lowered to fit "
                  "the open-file limit)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 20))
      ->each([options](const std::string&) { options->max_connections_given = true; });
  sub->add_option("--allow-origin", options->settings.allowed_origins,
                  "Another origin (http://host:port) whose pages may open live sessions; repeatable");
  sub->add_flag("--expose", options->settings.expose,
                "Allow a --host beyond loopback; every API request then needs the --token");
  sub->add_option("--token", options->settings.access_token,
                  "Access token every /api request must carry (Authorization: Bearer; default $FLEXTUNE_TOKEN)");
  sub->add_option("--io-timeout", options->io_timeout_s,
                  "Seconds each read (a whole request, headers and body) and each write may take")
      ->check(CLI::Range(1, 3600));
  sub->add_flag("--quiet", options->quiet, "No log line per request");
  return [options] { return run(*options); };
}

}  // namespace flextune::cli
