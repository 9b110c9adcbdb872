// The resident memory of a server process over a test: a thread reads
// VmRSS every 20 ms and keeps the largest value.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <string>
#include <thread>

#include "server_process.hpp"

namespace flextune::server::test {

class RssMonitor {
 public:
  explicit RssMonitor(const ServerProcess& server)
      : server_(server), before_kib_(server.rss_kib()), max_kib_(before_kib_), thread_([this] { sample(); }) {}
  ~RssMonitor() { stop(); }
  RssMonitor(const RssMonitor&) = delete;
  RssMonitor& operator=(const RssMonitor&) = delete;

  [[nodiscard]] long before_kib() const { return before_kib_; }
  [[nodiscard]] long max_kib() const { return max_kib_.load(); }

  /// Stops sampling; returns the largest VmRSS seen (KiB).
  long stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
    return max_kib_;
  }

  /// Prints "[rss] <label>: before B, during at most D, after A KiB" for
  /// docs/reliability.md (after = now, after `settle`).
  long report(const std::string& label, std::chrono::milliseconds settle = std::chrono::milliseconds(500)) {
    stop();
    std::this_thread::sleep_for(settle);
    const long after = server_.rss_kib();
    std::cout << "[rss] " << label << ": before " << before_kib_ << " KiB, during at most " << max_kib_ << " KiB, after "
              << after << " KiB" << std::endl;
    return after;
  }

 private:
  void sample() {
    while (running_) {
      try {
        const long now = server_.rss_kib();
        long seen = max_kib_.load();
        while (now > seen && !max_kib_.compare_exchange_weak(seen, now)) {
        }
      } catch (const std::exception&) {
        return;  // the process is gone; the test will say so
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  const ServerProcess& server_;
  long before_kib_;
  std::atomic<long> max_kib_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

/// How much a server may grow over a test (KiB). AddressSanitizer keeps
/// freed memory in quarantine (256 MiB by default), so its bound is larger.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr long kRssGrowthBoundKib = 400 * 1024;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr long kRssGrowthBoundKib = 400 * 1024;
#else
inline constexpr long kRssGrowthBoundKib = 96 * 1024;
#endif
#else
inline constexpr long kRssGrowthBoundKib = 96 * 1024;
#endif

}  // namespace flextune::server::test
