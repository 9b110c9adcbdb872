#include "fault_support.hpp"

#include "test_support.hpp"

namespace flextune::server::test {

bool health_ok(unsigned short port, std::chrono::milliseconds timeout) {
  try {
    Connection connection(port, timeout);
    return connection.round_trip(make_request(http::verb::get, "/api/v1/health")).result() == http::status::ok;
  } catch (const std::exception&) {
    return false;
  }
}

HealthProbe::HealthProbe(unsigned short port, std::chrono::milliseconds period)
    : port_(port), period_(period), thread_([this] {
        while (running_) {
          const auto start = std::chrono::steady_clock::now();
          const bool ok = health_ok(port_);
          const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
          if (ok) {
            ++answered_;
            if (ms > slowest_ms_) slowest_ms_ = ms;
          } else {
            ++failed_;
          }
          std::this_thread::sleep_for(period_);
        }
      }) {}

void HealthProbe::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

}  // namespace flextune::server::test
