#include "flextune/sweep.hpp"

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "flextune/errors.hpp"
#include "flextune/law_registry.hpp"

namespace flextune {
namespace {

void set_error(ModelErrorPercent& e, const std::string& which, double value) {
  if (which == "inertia") e.inertia = value;
  if (which == "stiffness") e.stiffness = value;
  if (which == "damping") e.damping = value;
  if (which == "friction") e.friction = value;
}

std::string known_parameters() {
  std::string text;
  for (const auto& name : sweep_parameter_names()) text += (text.empty() ? "" : ", ") + name;
  return text + ", or parameters.<name> for a law's own parameter (GET /api/v1/laws)";
}

constexpr std::string_view kLawParameterPrefix = "parameters.";

bool law_has_parameter(const LawSettings& law, std::string_view name) {
  for (const auto& spec : law_descriptor(law.kind).parameters) {
    if (spec.name == name) return true;
  }
  return false;
}

/// Sets a law's own parameter `name` on the laws that have it; names the laws' parameters when none has it.
void set_law_parameter(std::vector<LawSettings>& laws, const std::string& parameter, double value) {
  const std::string name = parameter.substr(kLawParameterPrefix.size());
  std::string offered;
  bool set = false;
  for (auto& law : laws) {
    if (law_has_parameter(law, name)) {
      law.parameters[name] = value;
      set = true;
    }
    for (const auto& spec : law_descriptor(law.kind).parameters) {
      offered += (offered.empty() ? "" : ", ") + std::string(kLawParameterPrefix) + std::string(spec.name);
    }
  }
  if (!set) {
    throw ValidationError("parameter", parameter,
                          "no law swept has this parameter; theirs: " + (offered.empty() ? std::string("none") : offered));
  }
}

}  // namespace

const std::vector<std::string>& sweep_parameter_names() {
  static const std::vector<std::string> names = {
      "model_error_percent.inertia", "model_error_percent.stiffness", "model_error_percent.damping",
      "model_error_percent.friction", "tr5_s", "gains.kp", "gains.kd", "plant.motor_inertia_kg_m2",
      "timing.rate_Hz", "timing.delay_samples"};
  return names;
}

namespace {

void check_parameter(const std::string& parameter, double value) {
  const bool own_parameter = parameter.rfind(kLawParameterPrefix, 0) == 0;
  bool known = own_parameter;
  for (const auto& name : sweep_parameter_names()) known = known || name == parameter;
  if (!known) throw ValidationError("parameter", parameter, "unknown; one of: " + known_parameters());
  if (!std::isfinite(value)) throw ValidationError(parameter, format_number(value), "must be a finite number");
}

/// The laws of `s` selected by `law` (a label or law name; empty: all).
std::vector<LawSettings> selected_laws(const Scenario& s, const std::string& law) {
  if (law.empty()) return s.laws;
  std::vector<LawSettings> kept;
  std::string labels;
  for (const auto& l : s.laws) {
    if (law_label(l) == law || law_name(l.kind) == law) kept.push_back(l);
    labels += (labels.empty() ? "" : ", ") + law_label(l);
  }
  if (kept.empty()) throw ValidationError("law", law, "no such law in the scenario; laws: " + labels);
  return kept;
}

/// Sets one parameter on every law of `s`, without validating.
void set_parameter(Scenario& s, const std::string& parameter, double value) {
  const std::string error_prefix = "model_error_percent.";
  if (parameter.rfind(kLawParameterPrefix, 0) == 0) {
    set_law_parameter(s.laws, parameter, value);
  } else if (parameter.rfind(error_prefix, 0) == 0) {
    const std::string which = parameter.substr(error_prefix.size());
    for (auto& l : s.laws) {
      ModelErrorPercent e = resolve_model_error(s, l);
      set_error(e, which, value);
      l.model_error = e;
    }
  } else if (parameter == "tr5_s") {
    for (auto& l : s.laws) {
      l.tr5_s = value;
      l.gains.reset();
    }
  } else if (parameter == "gains.kp" || parameter == "gains.kd") {
    // Start from the gains the law would use, then set one of them.
    const RobotModel robot(s.robot);
    const PointToPointMove move = resolve_move(s, robot);
    for (size_t i = 0; i < s.laws.size(); ++i) {
      auto& l = s.laws[i];
      const ControllerModel model =
          make_controller_model(robot, resolve_model_error(s, l), l.model_coupling_com_distance_m);
      Gains g = resolve_gains(l, model, move, "laws[" + std::to_string(i) + "]");
      (parameter == "gains.kp" ? g.kp : g.kd) = JointVector::Constant(robot.joint_count(), value);
      l.gains = g;
    }
  } else if (parameter == "plant.motor_inertia_kg_m2") {
    s.plant.motor_inertia_kg_m2 = JointVector::Constant(static_cast<Eigen::Index>(s.robot.joints.size()), value);
  } else if (parameter == "timing.rate_Hz") {
    s.timing.mode = TimingMode::sampled;
    s.timing.rate_Hz = value;
  } else if (parameter == "timing.delay_samples") {
    if (value != std::round(value) || std::abs(value) > 1e6) {
      throw ValidationError(parameter, format_number(value), "must be a whole number of samples");
    }
    s.timing.delay_samples = static_cast<int>(value);
  }
}

}  // namespace

ValidatedScenario with_parameters(const Scenario& base, const std::vector<ParameterValue>& settings,
                                  const std::string& law) {
  for (const auto& p : settings) check_parameter(p.parameter, p.value);
  Scenario s = base;
  s.laws = selected_laws(base, law);
  for (const auto& p : settings) set_parameter(s, p.parameter, p.value);
  ValidatedScenario validated(std::move(s));
  (void)resolve_move(*validated, RobotModel(validated->robot));
  return validated;
}

ValidatedScenario with_parameter(const Scenario& base, const std::string& parameter, double value,
                                 const std::string& law) {
  return with_parameters(base, {{parameter, value}}, law);
}

std::vector<double> sweep_grid(double from, double to, double step) {
  IssueCollector issues;
  if (!std::isfinite(from)) issues.add("from", from, "must be a finite number");
  if (!std::isfinite(to)) issues.add("to", to, "must be a finite number");
  issues.check_positive("step", step);
  issues.throw_if_any();
  if (to < from) throw ValidationError("to", format_number(to), "must be >= from = " + format_number(from));
  const double count = std::floor((to - from) / step + 1e-9) + 1;
  if (count > 10000) {
    throw ValidationError("step", format_number(step),
                          "gives " + format_number(count) + " points from " + format_number(from) + " to " +
                              format_number(to) + "; at most 10000");
  }
  std::vector<double> values;
  for (long i = 0; i < static_cast<long>(count); ++i) values.push_back(from + static_cast<double>(i) * step);
  return values;
}

namespace {

/// parallel_for on a pool that outlives the call. A helper that starts
/// after every job was taken touches only this (shared) state, never the
/// caller's `job`, which may be gone by then.
struct SharedProgress {
  std::atomic<size_t> next{0};
  std::mutex mutex;
  std::condition_variable all_done;
  size_t finished = 0;
  std::exception_ptr first_error;
};

void parallel_for_on(size_t count, unsigned threads, const std::function<void(size_t)>& job, const TaskPoster& post) {
  auto progress = std::make_shared<SharedProgress>();
  const std::function<void(size_t)>* job_alive_until_all_finished = &job;
  auto take_jobs = [progress, job_alive_until_all_finished, count] {
    for (size_t i = progress->next.fetch_add(1); i < count; i = progress->next.fetch_add(1)) {
      std::exception_ptr error;
      try {
        (*job_alive_until_all_finished)(i);
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard lock(progress->mutex);
      if (error && !progress->first_error) progress->first_error = error;
      if (++progress->finished == count) progress->all_done.notify_all();
    }
  };
  const size_t helpers = std::min<size_t>(threads, count) - 1;
  for (size_t h = 0; h < helpers; ++h) post(take_jobs);
  take_jobs();
  std::unique_lock lock(progress->mutex);
  progress->all_done.wait(lock, [&] { return progress->finished == count; });
  if (progress->first_error) std::rethrow_exception(progress->first_error);
}

}  // namespace

void throw_if_stopped(const RunControl* control, const std::string& what) {
  if (control && control->stopped()) throw RunsStopped(what + ": " + control->stop_reason(), control->cancelled());
}

void parallel_for(size_t count, unsigned threads, const std::function<void(size_t)>& job, const TaskPoster& post) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  if (count == 0) return;
  if (post) return parallel_for_on(count, threads, job, post);
  std::exception_ptr first_error;
  std::mutex error_mutex;
  boost::asio::thread_pool pool(threads);
  for (size_t i = 0; i < count; ++i) {
    boost::asio::post(pool, [&, i] {
      try {
        job(i);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!first_error) first_error = std::current_exception();
      }
    });
  }
  pool.join();
  if (first_error) std::rethrow_exception(first_error);
}

std::vector<SweepPoint> run_sweep(const Scenario& base, const std::string& parameter,
                                  const std::vector<double>& values, const SweepOptions& options) {
  std::vector<ValidatedScenario> scenarios;
  scenarios.reserve(values.size());
  for (double v : values) scenarios.push_back(with_parameter(base, parameter, v, options.law));
  std::vector<SweepPoint> points(values.size());
  SimulationOptions sim;
  sim.record_series = false;
  sim.control = options.control;
  std::atomic<size_t> ran{0};
  parallel_for(
      values.size(), options.threads,
      [&](size_t i) {
        if (options.control && options.control->stopped()) return;
        points[i].value = values[i];
        points[i].result = simulate(scenarios[i], sim);
        ++ran;
      },
      options.post);
  throw_if_stopped(options.control, "the sweep stopped after " + std::to_string(ran.load()) + " of " +
                                        std::to_string(values.size()) + " values");
  return points;
}

}  // namespace flextune
