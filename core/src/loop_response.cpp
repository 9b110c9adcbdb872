#include "flextune/loop_response.hpp"

#include <algorithm>
#include <cmath>

#include "flextune/errors.hpp"

namespace flextune {
namespace {

constexpr double kContinuousTop_Hz = 5000;
constexpr int kRefineIterations = 60;  ///< bisection or golden-section steps on log f (to round-off)

double wrap_deg(double deg) {
  double w = std::fmod(deg + 180.0, 360.0);
  if (w <= 0) w += 360.0;
  return w - 180.0;
}

/// Bisection on log f for a sign change of `f` between a and b (Hz).
template <class F>
double bisect(const F& f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < kRefineIterations; ++i) {
    const double m = std::sqrt(a * b);
    const double fm = f(m);
    if ((fm > 0) == (fa > 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return std::sqrt(a * b);
}

/// Golden-section search on log f for the maximum of `f` in [a, b] (Hz).
template <class F>
double golden_max(const F& f, double a, double b) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double la = std::log(a), lb = std::log(b);
  double l1 = lb - g * (lb - la), l2 = la + g * (lb - la);
  double f1 = f(std::exp(l1)), f2 = f(std::exp(l2));
  for (int i = 0; i < kRefineIterations; ++i) {
    if (f1 < f2) {
      la = l1;
      l1 = l2;
      f1 = f2;
      l2 = la + g * (lb - la);
      f2 = f(std::exp(l2));
    } else {
      lb = l2;
      l2 = l1;
      f2 = f1;
      l1 = lb - g * (lb - la);
      f1 = f(std::exp(l1));
    }
  }
  return std::exp((la + lb) / 2);
}

Margins margins_of(const TorqueLoop& loop, const LoopResponse& r) {
  Margins m;
  m.closed_loop_stable = loop.model.stable;
  if (!m.closed_loop_stable) return m;
  const auto gain = [&](double f) { return loop_gain_at(loop, f); };
  const auto& fs = r.frequencies_Hz;
  const auto& ls = r.loop_gain;
  for (size_t i = 0; i + 1 < fs.size(); ++i) {
    // Gain crossover: |L| through 1.
    if ((std::abs(ls[i]) - 1) * (std::abs(ls[i + 1]) - 1) < 0) {
      const double f = bisect([&](double x) { return std::abs(gain(x)) - 1; }, fs[i], fs[i + 1]);
      m.gain_crossovers_Hz.push_back(f);
      const double pm = wrap_deg(180.0 + std::arg(gain(f)) * 180.0 / kPi);
      if (!m.phase_margin_deg || std::abs(pm) < std::abs(*m.phase_margin_deg)) {
        m.phase_margin_deg = pm;
        m.gain_crossover_Hz = f;
      }
    }
    // Phase crossover: L through the negative real axis.
    if (ls[i].imag() * ls[i + 1].imag() < 0 && (ls[i].real() < 0 || ls[i + 1].real() < 0)) {
      const double f = bisect([&](double x) { return gain(x).imag(); }, fs[i], fs[i + 1]);
      const std::complex<double> l = gain(f);
      if (l.real() >= 0) continue;
      m.phase_crossovers_Hz.push_back(f);
      const double gm = -20 * std::log10(std::abs(l));
      if (!m.gain_margin_dB || std::abs(gm) < std::abs(*m.gain_margin_dB)) {
        m.gain_margin_dB = gm;
        m.phase_crossover_Hz = f;
      }
    }
  }
  // Disk margin: the peak of |S - 1/2| = |(1 - L) / (2 (1 + L))|.
  const auto distance = [&](double f) {
    const std::complex<double> l = gain(f);
    return std::abs((1.0 - l) / (2.0 * (1.0 + l)));
  };
  size_t peak = 0;
  for (size_t i = 1; i < fs.size(); ++i) {
    if (distance(fs[i]) > distance(fs[peak])) peak = i;
  }
  const double lo = fs[peak == 0 ? 0 : peak - 1], hi = fs[std::min(peak + 1, fs.size() - 1)];
  const double f_peak = lo < hi ? golden_max(distance, lo, hi) : fs[peak];
  const double worst = std::max(distance(f_peak), distance(fs[peak]));
  if (std::isfinite(worst) && worst > 0) {
    const double alpha = 1 / worst;
    m.disk_margin = alpha;
    m.disk_margin_Hz = distance(f_peak) >= distance(fs[peak]) ? f_peak : fs[peak];
    if (alpha < 2) m.disk_gain_margin_dB = 20 * std::log10((2 + alpha) / (2 - alpha));
    m.disk_phase_margin_deg = 2 * std::atan(alpha / 2) * 180 / kPi;
  }
  return m;
}

}  // namespace

std::complex<double> loop_gain_at(const TorqueLoop& loop, double frequency_Hz) {
  const LinearModel& m = loop.model;
  const double w = 2 * kPi * frequency_Hz;
  const std::complex<double> point = m.sampled ? std::exp(std::complex<double>(0, w * m.tick_s))
                                               : std::complex<double>(0, w);
  const auto n = m.matrix.rows();
  const Eigen::MatrixXcd shifted = point * Eigen::MatrixXcd::Identity(n, n) - m.matrix.cast<std::complex<double>>();
  const Eigen::VectorXcd x = shifted.partialPivLu().solve(loop.input.cast<std::complex<double>>());
  const std::complex<double> t = (loop.output.cast<std::complex<double>>() * x)(0) + loop.feedthrough;
  return -t / (1.0 + t);
}

LoopResponse loop_response(const ValidatedScenario& scenario, size_t law_index, int joint, const LinearizationPoint& point,
                           const FrequencyGrid& grid) {
  IssueCollector issues;
  issues.check_range("frequency_response.points", grid.points, 10, 5000);
  issues.check_range("frequency_response.from_Hz", grid.from_Hz, 1e-4, 1e6, false, true);
  issues.check_range("frequency_response.to_Hz", grid.to_Hz, 0, 1e6);
  issues.throw_if_any();
  const TorqueLoop loop = linearize_torque_loop(scenario, law_index, joint, point);
  LoopResponse r;
  r.joint = joint;
  r.sampled = loop.model.sampled;
  r.tick_s = loop.model.tick_s;
  const double top = r.sampled ? 0.5 / r.tick_s : kContinuousTop_Hz;
  const double to = grid.to_Hz > 0 ? grid.to_Hz : top;
  if (to <= grid.from_Hz) {
    throw ValidationError("frequency_response.to_Hz", format_number(to), "must be above frequency_response.from_Hz = " + format_number(grid.from_Hz));
  }
  if (r.sampled && to > top * (1 + 1e-12)) {
    throw ValidationError("frequency_response.to_Hz", format_number(to), "must be <= the Nyquist frequency " + format_number(top) + " Hz");
  }
  const int n = grid.points;
  double previous_phase = 0;
  for (int i = 0; i < n; ++i) {
    const double f = grid.from_Hz * std::pow(to / grid.from_Hz, static_cast<double>(i) / (n - 1));
    const std::complex<double> l = loop_gain_at(loop, f);
    double phase = std::arg(l) * 180 / kPi;
    if (i > 0) phase += 360.0 * std::round((previous_phase - phase) / 360.0);
    previous_phase = phase;
    r.frequencies_Hz.push_back(f);
    r.loop_gain.push_back(l);
    r.magnitude_dB.push_back(20 * std::log10(std::abs(l)));
    r.phase_deg.push_back(phase);
  }
  r.margins = margins_of(loop, r);
  return r;
}

}  // namespace flextune
