// What ends runs from outside them: the wall-clock deadline of the request
// they belong to (every law and every sweep point of one request shares it),
// and a cancel flag raised when the request's client goes away. A run asks
// it at the same points as its own wall-clock budget (every 64 samples and
// every 256 right-hand-side evaluations), so it stops within milliseconds.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>

namespace flextune {

class RunControl {
 public:
  using Clock = std::chrono::steady_clock;

  /// No deadline; stopped only by cancel().
  RunControl() = default;
  /// Deadline `budget_s` seconds from now (<= 0: none).
  explicit RunControl(double budget_s);
  RunControl(const RunControl&) = delete;
  RunControl& operator=(const RunControl&) = delete;

  /// Safe from any thread.
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  [[nodiscard]] bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }
  [[nodiscard]] bool past_deadline() const { return has_deadline_ && Clock::now() > deadline_; }
  /// Cancelled or past the deadline: the runs under it should end now.
  [[nodiscard]] bool stopped() const { return cancelled() || past_deadline(); }
  /// The request's budget (s); 0: none.
  [[nodiscard]] double budget_s() const { return budget_s_; }
  /// Why stopped() holds, as the end of a sentence ("the request's
  /// wall-clock budget of 30 s was spent"); empty when it does not.
  [[nodiscard]] std::string stop_reason() const;

 private:
  double budget_s_ = 0;
  bool has_deadline_ = false;
  Clock::time_point deadline_{};
  std::atomic<bool> cancelled_{false};
};

/// Thrown by a sweep (run_sweep, the minimum-tr5 searches) that its
/// RunControl stopped before every point ran: a partial sweep is not an answer.
class RunsStopped : public std::runtime_error {
 public:
  RunsStopped(const std::string& what, bool cancelled) : std::runtime_error(what), cancelled_(cancelled) {}
  /// The client left (nobody reads the answer), rather than a spent deadline.
  [[nodiscard]] bool cancelled() const { return cancelled_; }

 private:
  bool cancelled_;
};

/// Hands a task to a thread pool that outlives the call (the server's
/// workers); empty: the caller's own temporary threads.
using TaskPoster = std::function<void(std::function<void()>)>;

}  // namespace flextune
