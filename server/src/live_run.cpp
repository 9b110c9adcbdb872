#include "flextune/server/live_run.hpp"

#include <algorithm>
#include <limits>

#include <boost/asio/post.hpp>

namespace flextune::server::live {

namespace {

/// Thrown from the sample callback to abandon a replaced run: it unwinds the
/// simulation's C++ frames only (the callback runs between CVODE calls).
struct RunCancelled {};

/// Samples handed to the shared buffer at once: one lock per batch instead
/// of one per sample, and still under 1/50 s of simulated time at 1 ms.
constexpr std::size_t kBatch = 16;

}  // namespace

const char* law_progress_name(const LawProgress& progress) { return progress ? run_status_name(*progress) : "running"; }

LiveRun::LiveRun(const ValidatedScenario& scenario, boost::asio::thread_pool& workers, LiveLoad& load,
                 ProgressListener on_progress)
    : state_(std::make_shared<State>()) {
  state_->on_progress = std::move(on_progress);
  const int joints = static_cast<int>(scenario->robot.joints.size());
  state_->laws.assign(scenario->laws.size(), LawBuffer(joints));
  state_->duration_s = scenario->duration_s;
  const auto shared_scenario = std::make_shared<const ValidatedScenario>(scenario);
  for (std::size_t i = 0; i < scenario->laws.size(); ++i) {
    ++load.laws_waiting;
    boost::asio::post(workers, [&load, state = state_, shared_scenario, i] {
      --load.laws_waiting;
      ++load.laws_computing;
      compute_law(state, shared_scenario, i);
      --load.laws_computing;
    });
  }
}

LiveRun::~LiveRun() { state_->cancelled = true; }

void LiveRun::State::notify() {
  if (on_progress && !cancelled.load(std::memory_order_relaxed) && !progress_pending.exchange(true)) on_progress();
}

void LiveRun::progress_seen() { state_->progress_pending = false; }

void LiveRun::compute_law(const std::shared_ptr<State>& state, const std::shared_ptr<const ValidatedScenario>& scenario,
                          std::size_t law_index) {
  std::vector<Sample> batch;
  batch.reserve(kBatch);
  const auto flush = [&] {
    if (batch.empty()) return;
    {
      const std::lock_guard lock(state->mutex);
      auto& law = state->laws[law_index];
      for (const Sample& s : batch) law.samples.push_back(s);
      law.produced_until_s = batch.back().t_s;
    }
    batch.clear();
    state->notify();
  };
  SimulationOptions options;
  options.record_series = false;
  options.on_sample = [&](const Sample& sample) {
    if (state->cancelled.load(std::memory_order_relaxed)) throw RunCancelled{};
    batch.push_back(sample);
    if (batch.size() == kBatch) flush();
  };
  LawResult result;
  try {
    if (state->cancelled) return;
    result = simulate_law(*scenario, law_index, options);
  } catch (const RunCancelled&) {
    return;
  } catch (const std::exception& e) {
    // The scenario was validated, so this is a failure of the run itself:
    // report it as a divergence rather than lose the law.
    result.settings = (*scenario)->laws[law_index];
    result.label = law_label(result.settings);
    result.status = RunStatus::diverged;
    result.diverged_reason = e.what();
    result.divergence_kind = DivergenceKind::solver;
    result.divergence_summary = "Solver failure: the run stopped on an error of its own (see diverged_reason), not "
                                "on anything the motion did.";
  }
  flush();
  {
    const std::lock_guard lock(state->mutex);
    state->laws[law_index].result = std::move(result);
    state->laws[law_index].done = true;
  }
  state->notify();
}

std::size_t LiveRun::law_count() const { return state_->laws.size(); }

double LiveRun::computed_until_s() const {
  const std::lock_guard lock(state_->mutex);
  // The furthest any law still computing has got: the laws are computed on
  // a pool with fewer threads than laws, so waiting for the slowest would
  // hold the first frame until a whole law has run. A law behind catches up
  // later (take() still gives it every sample up to the playback time).
  bool any_running = false;
  double until = 0;
  for (const auto& law : state_->laws) {
    if (law.done) continue;
    any_running = true;
    until = std::max(until, law.produced_until_s);
  }
  return any_running ? until : state_->duration_s;
}

std::vector<LawProgress> LiveRun::take(double until_s, std::vector<std::vector<Sample>>& out) {
  const std::lock_guard lock(state_->mutex);
  out.resize(state_->laws.size());
  std::vector<LawProgress> progress(state_->laws.size(), std::nullopt);
  for (std::size_t i = 0; i < state_->laws.size(); ++i) {
    LawBuffer& law = state_->laws[i];
    const std::size_t count = law.samples.count_until(until_s);
    out[i].clear();
    out[i].reserve(count);
    for (std::size_t k = 0; k < count; ++k) out[i].push_back(law.samples.at(k));
    law.samples.pop_front(count);  // sent: the session keeps no copy
    if (law.done && law.samples.empty()) {
      progress[i] = law.result.status;
    }
  }
  return progress;
}

bool LiveRun::computed() const {
  const std::lock_guard lock(state_->mutex);
  return std::all_of(state_->laws.begin(), state_->laws.end(), [](const LawBuffer& law) { return law.done; });
}

std::vector<LawResult> LiveRun::results() const {
  const std::lock_guard lock(state_->mutex);
  std::vector<LawResult> results;
  for (const auto& law : state_->laws) results.push_back(law.result);
  return results;
}

}  // namespace flextune::server::live
