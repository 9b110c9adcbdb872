#include "flextune/identification/butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "flextune/errors.hpp"
#include "flextune/types.hpp"

namespace flextune::identification {
namespace {

std::vector<double> convolve(const std::vector<double>& p, const std::vector<double>& q) {
  std::vector<double> r(p.size() + q.size() - 1, 0.0);
  for (size_t i = 0; i < p.size(); ++i) {
    for (size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
  }
  return r;
}

}  // namespace

DigitalFilter butterworth_low_pass(int order, double cutoff_Hz, double sample_rate_Hz) {
  IssueCollector issues;
  if (order < 2 || order > 8 || order % 2 != 0) issues.add("filter_order", std::to_string(order), "must be 2, 4, 6 or 8");
  issues.check_range("sample_rate_Hz", sample_rate_Hz, 0.0, 1e9, false, true);
  if (std::isfinite(sample_rate_Hz) && sample_rate_Hz > 0) {
    issues.check_range("cutoff_Hz", cutoff_Hz, 0.0, sample_rate_Hz / 2, false, false);
  }
  issues.throw_if_any();
  // One second-order section per pair of prototype poles: with
  // s~ = (1/K)(z - 1)/(z + 1), 1 / (s~^2 + 2 sin(theta) s~ + 1) becomes
  // K^2 (1 + 2 z^-1 + z^-2) / ((1 + 2 sK + K^2) + 2 (K^2 - 1) z^-1 + (1 - 2 sK + K^2) z^-2).
  const double k = std::tan(kPi * cutoff_Hz / sample_rate_Hz);
  DigitalFilter f{{1.0}, {1.0}};
  for (int i = 0; i < order / 2; ++i) {
    const double s = std::sin(kPi * (2 * i + 1) / (2.0 * order));
    const double a0 = 1 + 2 * s * k + k * k;
    f.b = convolve(f.b, {k * k / a0, 2 * k * k / a0, k * k / a0});
    f.a = convolve(f.a, {1.0, 2 * (k * k - 1) / a0, (1 - 2 * s * k + k * k) / a0});
  }
  return f;
}

std::complex<double> frequency_response(const DigitalFilter& filter, double frequency_Hz, double sample_rate_Hz) {
  const std::complex<double> z_inv = std::polar(1.0, -2 * kPi * frequency_Hz / sample_rate_Hz);
  std::complex<double> num = 0, den = 0, power = 1;
  for (size_t i = 0; i < std::max(filter.a.size(), filter.b.size()); ++i) {
    if (i < filter.b.size()) num += filter.b[i] * power;
    if (i < filter.a.size()) den += filter.a[i] * power;
    power *= z_inv;
  }
  return num / den;
}

std::vector<double> filter_forward(const DigitalFilter& filter, std::span<const double> x, std::vector<double> z) {
  const size_t n = std::max(filter.a.size(), filter.b.size());
  std::vector<double> b = filter.b, a = filter.a;
  b.resize(n, 0.0);
  a.resize(n, 0.0);
  z.resize(n - 1, 0.0);
  std::vector<double> y(x.size());
  for (size_t t = 0; t < x.size(); ++t) {
    const double out = b[0] * x[t] + (n > 1 ? z[0] : 0.0);
    for (size_t i = 0; i + 1 < n; ++i) {
      z[i] = b[i + 1] * x[t] - a[i + 1] * out + (i + 2 < n ? z[i + 1] : 0.0);
    }
    y[t] = out;
  }
  return y;
}

std::vector<double> steady_state_initial_conditions(const DigitalFilter& filter) {
  // scipy.signal.lfilter_zi: solve (I - companion(a)^T) zi = b[1:] - a[1:] b[0].
  const auto n = static_cast<Eigen::Index>(std::max(filter.a.size(), filter.b.size()) - 1);
  if (n == 0) return {};
  std::vector<double> b = filter.b, a = filter.a;
  b.resize(static_cast<size_t>(n + 1), 0.0);
  a.resize(static_cast<size_t>(n + 1), 0.0);
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) companion(0, j) = -a[static_cast<size_t>(j + 1)];
  for (Eigen::Index i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  const Eigen::MatrixXd lhs = Eigen::MatrixXd::Identity(n, n) - companion.transpose();
  Eigen::VectorXd rhs(n);
  for (Eigen::Index i = 0; i < n; ++i) rhs(i) = b[static_cast<size_t>(i + 1)] - a[static_cast<size_t>(i + 1)] * b[0];
  const Eigen::VectorXd zi = lhs.partialPivLu().solve(rhs);
  return {zi.data(), zi.data() + zi.size()};
}

size_t filtfilt_padding(const DigitalFilter& filter) { return 3 * std::max(filter.a.size(), filter.b.size()); }

std::vector<double> filtfilt(const DigitalFilter& filter, std::span<const double> x) {
  const size_t pad = filtfilt_padding(filter);
  if (x.size() <= pad) {
    throw ValidationError("samples", std::to_string(x.size()),
                          "the zero-phase filter needs more than " + std::to_string(pad) + " samples");
  }
  // Odd extension: 2 x[0] - x[pad..1] before, 2 x[-1] - x[-2..-pad-1] after.
  std::vector<double> ext;
  ext.reserve(x.size() + 2 * pad);
  for (size_t i = pad; i >= 1; --i) ext.push_back(2 * x[0] - x[i]);
  ext.insert(ext.end(), x.begin(), x.end());
  const size_t last = x.size() - 1;
  for (size_t i = 1; i <= pad; ++i) ext.push_back(2 * x[last] - x[last - i]);

  const std::vector<double> zi = steady_state_initial_conditions(filter);
  const auto scaled = [&](double s) {
    std::vector<double> z = zi;
    for (double& v : z) v *= s;
    return z;
  };
  std::vector<double> y = filter_forward(filter, ext, scaled(ext.front()));
  std::reverse(y.begin(), y.end());
  y = filter_forward(filter, y, scaled(y.front()));
  std::reverse(y.begin(), y.end());
  return {y.begin() + static_cast<std::ptrdiff_t>(pad), y.end() - static_cast<std::ptrdiff_t>(pad)};
}

std::vector<double> derivative(std::span<const double> x, double h) {
  if (x.size() < 2) throw ValidationError("samples", std::to_string(x.size()), "a derivative needs at least 2 samples");
  std::vector<double> d(x.size());
  d.front() = (x[1] - x[0]) / h;
  d.back() = (x[x.size() - 1] - x[x.size() - 2]) / h;
  for (size_t i = 1; i + 1 < x.size(); ++i) d[i] = (x[i + 1] - x[i - 1]) / (2 * h);
  return d;
}

}  // namespace flextune::identification
