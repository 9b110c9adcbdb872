// One run of a live session: every law of a scenario computed on the worker
// pool as fast as it goes, each into its own buffer, read by the session's
// player at its own pace. The computation never waits for the reader, and
// the buffers are bounded by the scenario (LiveLimits::kMaxSamplesPerSession
// output samples over all its laws, plus a diverged law's final sample), and
// a sample leaves its buffer when the reader takes it. The reader is told
// when there is something new (`on_progress`, once until it calls
// progress_seen()), so it need not poll.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <boost/asio/thread_pool.hpp>

#include "flextune/sample_rows.hpp"
#include "flextune/server/live_load.hpp"
#include "flextune/simulation.hpp"

namespace flextune::server::live {

/// Where one law stands, as the reader sees it: none while it still computes
/// or has computed samples not yet taken, then its run's status (ok: reached
/// duration_s; diverged: ended early), one status enum for runs everywhere.
using LawProgress = std::optional<RunStatus>;

/// "running", or the run's status name (run_status_name).
const char* law_progress_name(const LawProgress& progress);

class LiveRun {
 public:
  /// Called on a worker thread when samples are added or a law ends, at
  /// most once between two calls of progress_seen(). It must only hand the
  /// news to the reader's own thread (Asio: net::post to its executor).
  using ProgressListener = std::function<void()>;

  /// Starts computing every law of `scenario` (already validated) on
  /// `workers`, counted in `load` while waiting and computing.
  LiveRun(const ValidatedScenario& scenario, boost::asio::thread_pool& workers, LiveLoad& load,
          ProgressListener on_progress = {});
  /// Cancels the computation; the workers drop their work within one sample.
  ~LiveRun();
  LiveRun(const LiveRun&) = delete;
  LiveRun& operator=(const LiveRun&) = delete;

  [[nodiscard]] std::size_t law_count() const;

  /// The time (s) up to which the furthest law still computing has produced
  /// its samples; duration_s when all are done. A player never plays past it.
  [[nodiscard]] double computed_until_s() const;

  /// Moves into `out[i]` the samples of law i with t <= until_s not taken
  /// before, and returns each law's progress after the take.
  std::vector<LawProgress> take(double until_s, std::vector<std::vector<Sample>>& out);

  /// Re-arms on_progress: call it before looking at the run after a call.
  void progress_seen();

  /// True when every law has finished computing.
  [[nodiscard]] bool computed() const;

  /// Each law's result (metrics, status, gains; no series). Only after computed().
  [[nodiscard]] std::vector<LawResult> results() const;

 private:
  struct LawBuffer {
    explicit LawBuffer(int joints) : samples(joints) {}
    SampleRows samples;           ///< produced and not yet taken, as compact rows
    double produced_until_s = 0;  ///< the time of the last sample produced (s)
    bool done = false;
    LawResult result;
  };
  /// Shared with the worker tasks, which may outlive the LiveRun by one sample.
  struct State {
    mutable std::mutex mutex;
    std::vector<LawBuffer> laws;
    double duration_s = 0;
    std::atomic<bool> cancelled{false};
    ProgressListener on_progress;
    std::atomic<bool> progress_pending{false};  ///< told, and the reader has not looked since
    /// Tells the reader, unless it was told and has not looked since.
    void notify();
  };
  static void compute_law(const std::shared_ptr<State>& state, const std::shared_ptr<const ValidatedScenario>& scenario,
                          std::size_t law_index);

  std::shared_ptr<State> state_;
};

}  // namespace flextune::server::live
