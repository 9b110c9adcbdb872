// Small helpers of the fault tests: a health check that cannot hang, and a
// thread that keeps checking health while a fault is going on.
#pragma once

#include <atomic>
#include <chrono>
#include <thread>

#include "connection.hpp"
#include "flextune/server/http.hpp"

namespace flextune::server::test {

/// GET /api/v1/health on a fresh connection; true on a 200 within `timeout`.
bool health_ok(unsigned short port, std::chrono::milliseconds timeout = std::chrono::seconds(5));

/// Checks health every `period` on a fresh connection until destroyed;
/// counts the answers and the failures, and the slowest answer (ms).
class HealthProbe {
 public:
  HealthProbe(unsigned short port, std::chrono::milliseconds period);
  ~HealthProbe() { stop(); }
  HealthProbe(const HealthProbe&) = delete;
  HealthProbe& operator=(const HealthProbe&) = delete;

  void stop();
  [[nodiscard]] int answered() const { return answered_; }
  [[nodiscard]] int failed() const { return failed_; }
  [[nodiscard]] double slowest_ms() const { return slowest_ms_; }

 private:
  unsigned short port_;
  std::chrono::milliseconds period_;
  std::atomic<bool> running_{true};
  std::atomic<int> answered_{0};
  std::atomic<int> failed_{0};
  std::atomic<double> slowest_ms_{0};
  std::thread thread_;
};

}  // namespace flextune::server::test
