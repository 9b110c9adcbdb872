#include "flextune/fixed_step_integrator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

namespace flextune {
namespace {

/// The side of its switching surface a switching function's value is on.
bool above(double g) { return g > 0; }

/// Some function is on the other side at `b` than at `a`.
bool crossed(std::span<const double> a, std::span<const double> b) {
  for (size_t i = 0; i < a.size(); ++i) {
    if (above(a[i]) != above(b[i])) return true;
  }
  return false;
}

/// phi_1, phi_2, phi_3 at z <= 0, phi_k(z) = sum_j z^j / (j + k)!: by their
/// series near 0, where the closed forms cancel, and by the recurrence
/// phi_(k+1) = (phi_k - 1/k!) / z from phi_1 = (e^z - 1) / z elsewhere (at
/// |z| >= 1 it loses at most a digit).
struct Phi {
  double one, two, three;
};
Phi phi_functions(double z) {
  if (std::abs(z) < 1) {
    // 1 / (j + k)! for k = 1, 2, 3, summed from the smallest term up; at
    // |z| < 1 twenty terms leave less than 1 / 21! ~ 2e-20.
    static const std::array<double, 23> inverse_factorial = [] {
      std::array<double, 23> table{};
      double factorial = 1;
      for (size_t i = 0; i < table.size(); ++i) table[i] = 1 / (factorial *= static_cast<double>(i > 0 ? i : 1));
      return table;
    }();
    Phi p{0, 0, 0};
    for (int j = 19; j >= 0; --j) {
      p.one = p.one * z + inverse_factorial[static_cast<size_t>(j + 1)];
      p.two = p.two * z + inverse_factorial[static_cast<size_t>(j + 2)];
      p.three = p.three * z + inverse_factorial[static_cast<size_t>(j + 3)];
    }
    return p;
  }
  const double one = std::expm1(z) / z;
  const double two = (one - 1) / z;
  return {one, two, (two - 0.5) / z};
}

/// `t` for an error message, to the nanosecond.
std::string instant(double t_s) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "t = %.9g s", t_s);
  return buffer;
}

}  // namespace

FixedStepIntegrator::FixedStepIntegrator(OdeSystem system, std::span<const double> y0, double t0,
                                         const FixedStepSettings& settings)
    : system_(std::move(system)), t_(t0), max_substep_s_(settings.max_substep_s), y_(y0.begin(), y0.end()) {
  if (system_.size <= 0 || y0.size() != static_cast<size_t>(system_.size) || !system_.rhs) {
    throw std::invalid_argument("FixedStepIntegrator: the system needs a size matching y0 and a right-hand side");
  }
  if (!(max_substep_s_ > 0) || !std::isfinite(max_substep_s_)) {
    throw std::invalid_argument("FixedStepIntegrator: max_substep_s must be finite and > 0");
  }
  const auto n = static_cast<size_t>(system_.size);
  for (auto* v : {&k1_, &k2_, &k3_, &k4_, &stage_, &y_end_, &y_trial_}) v->assign(n, 0.0);
  const auto m = system_.switching ? static_cast<size_t>(std::max(system_.switching_functions, 0)) : 0;
  for (auto* v : {&g_start_, &g_end_, &g_trial_}) v->assign(m, 0.0);
  if (system_.decay_rates) {
    for (auto* v : {&decay_, &decay_trial_, &n1_, &w_start_, &w_a_, &w_stage_}) v->assign(n, 0.0);
    weights_.assign(n, ExponentialWeights{});
    held_sides_.assign(m, false);
    anchors_ = system_.decay_anchors.empty() ? std::vector<int>(n, -1) : system_.decay_anchors;
    if (anchors_.size() != n) throw std::invalid_argument("FixedStepIntegrator: decay_anchors needs one entry per state");
    for (size_t i = 0; i < n; ++i) {
      const int a = anchors_[i];
      if (a >= static_cast<int>(i) || (a >= 0 && anchors_[static_cast<size_t>(a)] >= 0)) {
        throw std::invalid_argument(
            "FixedStepIntegrator: a decay anchor must be an earlier state with no anchor of its own");
      }
    }
  }
}

bool FixedStepIntegrator::fail(std::string message) {
  error_ = std::move(message);
  return false;
}

bool FixedStepIntegrator::evaluate_rhs(double t, std::span<const double> y, std::span<double> dydt) {
  ++stats_.rhs_evaluations;
  int status = -1;
  try {
    status = system_.rhs(t, y, dydt);
  } catch (...) {
    status = -1;  // the same as CVODE's trampoline: an exception aborts
  }
  if (status == 0) return true;
  if (status > 0) {
    return fail("fixed step: no finite right-hand side at " + instant(t) +
                " (a fixed step has no smaller step to retry with)");
  }
  return fail("fixed step: the right-hand side stopped the integration at " + instant(t));
}

bool FixedStepIntegrator::evaluate_switching(double t, std::span<const double> y, std::span<double> g) {
  int status = -1;
  try {
    status = system_.switching(t, y, g);
  } catch (...) {
    status = -1;
  }
  if (status == 0) return true;
  return fail("fixed step: the switching functions failed at " + instant(t));
}

bool FixedStepIntegrator::advance(double t_out, double t_stop) {
  if (t_out > t_stop) {
    return fail("fixed step: output " + instant(t_out) + " is past the stop time " + instant(t_stop));
  }
  const double span = t_out - t_;
  if (span < 0) return fail("fixed step: " + instant(t_out) + " is behind the integrator at " + instant(t_));
  if (span == 0) return true;
  // The fewest equal sub-steps no longer than max_substep_s; the 1e-9 keeps
  // a tick of exactly n sub-steps from becoming n + 1 by round-off.
  const double count = std::max(1.0, std::ceil(span / max_substep_s_ - 1e-9));
  if (!(count < 1e12)) return fail("fixed step: too many sub-steps towards " + instant(t_out));
  const auto n = static_cast<long>(count);
  const double t0 = t_;
  for (long i = 1; i <= n; ++i) {
    // Each end from the interval's start, so the last one is t_out exactly.
    const double t_end = i == n ? t_out : t0 + span * (static_cast<double>(i) / count);
    if (!substep(t_end)) return false;
  }
  return true;
}

bool FixedStepIntegrator::step(double t_stop) {
  if (!(t_stop > t_)) return fail("fixed step: stop time " + instant(t_stop) + " is not ahead of " + instant(t_));
  return substep(std::min(t_ + max_substep_s_, t_stop));
}

bool FixedStepIntegrator::step_from_start(double h, std::span<double> y_out) {
  if (decaying_) return etdrk4_from_start(h, y_out);
  const size_t n = y_.size();
  for (size_t i = 0; i < n; ++i) stage_[i] = y_[i] + 0.5 * h * k1_[i];
  if (!evaluate_rhs(t_ + 0.5 * h, stage_, k2_)) return false;
  for (size_t i = 0; i < n; ++i) stage_[i] = y_[i] + 0.5 * h * k2_[i];
  if (!evaluate_rhs(t_ + 0.5 * h, stage_, k3_)) return false;
  for (size_t i = 0; i < n; ++i) stage_[i] = y_[i] + h * k3_[i];
  if (!evaluate_rhs(t_ + h, stage_, k4_)) return false;
  const double sixth = h / 6.0;
  for (size_t i = 0; i < n; ++i) y_out[i] = y_[i] + sixth * (k1_[i] + 2.0 * (k2_[i] + k3_[i]) + k4_[i]);
  return true;
}

bool FixedStepIntegrator::rates_may_have_changed() {
  // The rates are constant while every switching function keeps its side
  // (OdeSystem::decay_rates): asked again only when a side differs from the
  // one they were held on, a kink crossed or the held torque jumped.
  bool changed = !rates_held_;
  for (size_t i = 0; i < g_start_.size(); ++i) {
    const bool side = above(g_start_[i]);
    changed = changed || side != held_sides_[i];
    held_sides_[i] = side;
  }
  rates_held_ = true;
  return changed;
}

bool FixedStepIntegrator::hold_decay_rates() {
  try {
    system_.decay_rates(t_, y_, decay_trial_);
  } catch (...) {
    return fail("fixed step: the decay rates failed at " + instant(t_));
  }
  bool any = false;
  for (const double rate : decay_trial_) {
    if (!(rate >= 0) || !std::isfinite(rate)) {
      return fail("fixed step: a decay rate of " + std::to_string(rate) + " 1/s at " + instant(t_) +
                  " (must be finite and >= 0)");
    }
    any = any || rate > 0;
  }
  bool changed = false;
  for (size_t i = 0; i < anchors_.size(); ++i) {
    if (anchors_[i] >= 0 && decay_trial_[static_cast<size_t>(anchors_[i])] != 0) {
      return fail("fixed step: state " + std::to_string(anchors_[i]) + " is a decay anchor and must not decay");
    }
    changed = changed || decay_trial_[i] != decay_[i];
  }
  if (changed) {
    std::swap(decay_, decay_trial_);
    weights_current_ = false;
  }
  decaying_ = any;
  return true;
}

void FixedStepIntegrator::set_exponential_weights(double h) {
  // Equal sub-steps differ in their last bits (their ends are computed from
  // the interval's start); within 1e-12 of h the weights move by less than
  // 1e-12 of themselves, so they are kept rather than made again.
  if (weights_current_ && std::abs(weights_h_ - h) <= 1e-12 * h) return;
  for (size_t i = 0; i < decay_.size(); ++i) {
    ExponentialWeights& w = weights_[i];
    if (decay_[i] == 0) {
      w = {1, 1, 0.5 * h, h / 6, h / 3, h / 6};  // RK4's, exactly
      continue;
    }
    const double z = -decay_[i] * h;
    const Phi whole = phi_functions(z);
    const Phi half = phi_functions(0.5 * z);
    w.half_decay = std::exp(0.5 * z);
    w.decay = std::exp(z);
    w.half_stage = 0.5 * h * half.one;
    w.first = h * (whole.one - 3 * whole.two + 4 * whole.three);
    w.middle = h * (2 * whole.two - 4 * whole.three);
    w.last = h * (4 * whole.three - whole.two);
  }
  weights_h_ = h;
  weights_current_ = true;
}

bool FixedStepIntegrator::etdrk4_from_start(double h, std::span<double> y_out) {
  // Cox and Matthews' stages on w' = -Lambda w + N, in the variables that
  // decay, w_i = y_i - y_anchor(i): a and b from the start, c from a; each
  // stage's f becomes N_i = f_i - f_anchor(i) + lambda_i w_i there. An anchor
  // comes before the states anchored on it, has rate 0 and no anchor, so one
  // pass in index order reads its final value. k1_ stays f at the start (the
  // kink search reuses it).
  set_exponential_weights(h);
  const size_t n = y_.size();
  const auto anchor = [&](size_t i) { return static_cast<size_t>(anchors_[i]); };
  for (size_t i = 0; i < n; ++i) {
    const ExponentialWeights& w = weights_[i];
    const bool anchored = anchors_[i] >= 0;
    w_start_[i] = anchored ? y_[i] - y_[anchor(i)] : y_[i];
    n1_[i] = (anchored ? k1_[i] - k1_[anchor(i)] : k1_[i]) + decay_[i] * w_start_[i];
    w_a_[i] = w.half_decay * w_start_[i] + w.half_stage * n1_[i];
    stage_[i] = anchored ? w_a_[i] + stage_[anchor(i)] : w_a_[i];
  }
  if (!evaluate_rhs(t_ + 0.5 * h, stage_, k2_)) return false;
  for (size_t i = 0; i < n; ++i) {
    const bool anchored = anchors_[i] >= 0;
    k2_[i] += decay_[i] * w_a_[i] - (anchored ? k2_[anchor(i)] : 0.0);
    w_stage_[i] = weights_[i].half_decay * w_start_[i] + weights_[i].half_stage * k2_[i];
    stage_[i] = anchored ? w_stage_[i] + stage_[anchor(i)] : w_stage_[i];
  }
  if (!evaluate_rhs(t_ + 0.5 * h, stage_, k3_)) return false;
  for (size_t i = 0; i < n; ++i) {
    const bool anchored = anchors_[i] >= 0;
    k3_[i] += decay_[i] * w_stage_[i] - (anchored ? k3_[anchor(i)] : 0.0);
    w_stage_[i] = weights_[i].half_decay * w_a_[i] + weights_[i].half_stage * (2 * k3_[i] - n1_[i]);
    stage_[i] = anchored ? w_stage_[i] + stage_[anchor(i)] : w_stage_[i];
  }
  if (!evaluate_rhs(t_ + h, stage_, k4_)) return false;
  for (size_t i = 0; i < n; ++i) {
    const ExponentialWeights& w = weights_[i];
    const bool anchored = anchors_[i] >= 0;
    k4_[i] += decay_[i] * w_stage_[i] - (anchored ? k4_[anchor(i)] : 0.0);
    const double end = w.decay * w_start_[i] + w.first * n1_[i] + w.middle * (k2_[i] + k3_[i]) + w.last * k4_[i];
    y_out[i] = anchored ? end + y_out[anchor(i)] : end;
  }
  return true;
}

bool FixedStepIntegrator::substep(double t_end) {
  const bool has_kinks = !g_start_.empty();
  for (int located = 0;; ++located) {
    const double h = t_end - t_;
    if (!(h > 0)) return true;  // a located kink ended exactly at t_end
    if (!evaluate_rhs(t_, y_, k1_)) return false;
    if (has_kinks && !evaluate_switching(t_, y_, g_start_)) return false;
    if (system_.decay_rates && rates_may_have_changed() && !hold_decay_rates()) return false;
    if (!step_from_start(h, y_end_)) return false;
    double length = h;
    if (has_kinks) {
      if (!evaluate_switching(t_end, y_end_, g_end_)) return false;
      if (crossed(g_start_, g_end_)) {
        if (located == kMaxKinksPerSubstep) {
          return fail("fixed step: more than " + std::to_string(kMaxKinksPerSubstep) +
                      " kinks in one sub-step at " + instant(t_) +
                      " (the state chatters on a switching surface; integrator.method = cvode may pass)");
        }
        if (!locate_kink(h, length)) return false;
        ++stats_.kinks;
      }
    }
    ++stats_.steps;
    std::swap(y_, y_end_);
    if (length >= h) {
      t_ = t_end;
      return true;
    }
    t_ += length;
  }
}

bool FixedStepIntegrator::locate_kink(double h, double& length) {
  // Bracket [lo, hi] of step lengths: no function has changed side at lo
  // (g_start_ holds g there), one has at hi (g_end_, state y_end_).
  double lo = 0, hi = h;
  const double tolerance =
      std::max(kKinkTolerance * h, 4 * std::numeric_limits<double>::epsilon() * (std::abs(t_) + h));
  double alpha = 1;  // Illinois weight: < 1 pulls the estimate to lo, > 1 to hi
  int side = 0, previous_side = 0;
  for (int iteration = 0; hi - lo > tolerance && iteration < 100; ++iteration) {
    if (iteration >= 2) alpha = side == previous_side ? (side == 2 ? alpha * 2 : alpha * 0.5) : 1.0;
    // The earliest weighted-secant estimate among the functions that changed.
    double mid = hi;
    for (size_t i = 0; i < g_start_.size(); ++i) {
      if (above(g_start_[i]) == above(g_end_[i])) continue;
      const double denominator = g_end_[i] - alpha * g_start_[i];
      mid = std::min(mid, denominator != 0 ? hi - (hi - lo) * g_end_[i] / denominator : 0.5 * (lo + hi));
    }
    // Too close to an end to shrink the bracket: move inward by 0.1 to 0.5 of it.
    const double width = hi - lo;
    const double inward = width / tolerance > 5 ? 0.1 : 0.5 * tolerance / width;
    if (mid - lo < 0.5 * tolerance) mid = lo + inward * width;
    if (hi - mid < 0.5 * tolerance) mid = hi - inward * width;
    if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
    if (!step_from_start(mid, y_trial_)) return false;
    if (!evaluate_switching(t_ + mid, y_trial_, g_trial_)) return false;
    previous_side = side;
    if (crossed(g_start_, g_trial_)) {
      hi = mid;  // a crossing in (lo, mid]
      std::swap(y_end_, y_trial_);
      std::swap(g_end_, g_trial_);
      side = 1;
    } else {
      lo = mid;  // none up to mid: it is in (mid, hi]
      std::swap(g_start_, g_trial_);
      side = 2;
    }
  }
  length = hi;
  return true;
}

}  // namespace flextune
