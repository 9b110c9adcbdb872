// Low-pass Butterworth filters by the bilinear transform, applied forward
// and backward (zero phase), and the derivatives of a sampled signal: the
// estimation of speeds and accelerations from encoder angles (paper section
// 2.4.2, step 3).
//
// The design matches scipy.signal.butter(order, fc / (fs / 2)): the analogue
// prototype's poles s_k = -sin(theta_k) +- i cos(theta_k), theta_k =
// pi (2k + 1) / (2 order), pre-warped to K = tan(pi fc / fs). The
// forward-backward filter matches scipy.signal.filtfilt with its defaults:
// odd extension of 3 max(len(a), len(b)) samples at each end, and the
// steady-state initial conditions of lfilter_zi scaled by the first sample.
#pragma once

#include <complex>
#include <span>
#include <vector>

namespace flextune::identification {

/// Transfer function b(z^-1) / a(z^-1), a[0] = 1.
struct DigitalFilter {
  std::vector<double> b;
  std::vector<double> a;
};

/// Butterworth low-pass of even order 2..8 with cut-off `cutoff_Hz` in
/// (0, sample_rate / 2). Throws ValidationError naming "filter_order" or "cutoff_Hz".
DigitalFilter butterworth_low_pass(int order, double cutoff_Hz, double sample_rate_Hz);

/// H(e^{i 2 pi f / fs}) of the one-way filter.
std::complex<double> frequency_response(const DigitalFilter& filter, double frequency_Hz, double sample_rate_Hz);

/// One pass (scipy.signal.lfilter, direct form II transposed) from the state `zi`.
std::vector<double> filter_forward(const DigitalFilter& filter, std::span<const double> x, std::vector<double> zi);

/// The steady-state state for a unit step input (scipy.signal.lfilter_zi).
std::vector<double> steady_state_initial_conditions(const DigitalFilter& filter);

/// Samples of padding at each end of filtfilt: 3 max(len(a), len(b)).
size_t filtfilt_padding(const DigitalFilter& filter);

/// Zero-phase forward-backward filtering (scipy.signal.filtfilt). The signal
/// must be longer than filtfilt_padding(); throws ValidationError otherwise.
std::vector<double> filtfilt(const DigitalFilter& filter, std::span<const double> x);

/// First derivative of uniformly sampled values (numpy.gradient): central
/// differences inside, one-sided at the ends. Needs at least 2 samples.
std::vector<double> derivative(std::span<const double> x, double sample_period_s);

}  // namespace flextune::identification
