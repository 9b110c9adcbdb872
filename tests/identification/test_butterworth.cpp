// The Butterworth design and the zero-phase filter against known answers:
// scipy.signal.butter's coefficients, unit DC gain, -3 dB at the cut-off
// (so -6 dB, a factor 1/2, for the forward-backward filter), no phase lag.
// The transfer-function form loses about 1e-11 to rounding at fc / fs = 0.01
// (4th order, poles near z = 1), hence the 1e-9 tolerances.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flextune/errors.hpp"
#include "flextune/identification/butterworth.hpp"
#include "flextune/types.hpp"

namespace flextune::identification {
namespace {

TEST(Butterworth, MatchesScipyButterSecondOrder) {
  // scipy.signal.butter(2, 0.2): cut-off at 0.2 of Nyquist, i.e. fc = 0.1 fs.
  const DigitalFilter f = butterworth_low_pass(2, 100.0, 1000.0);
  const std::vector<double> b{0.06745527, 0.13491055, 0.06745527}, a{1.0, -1.1429805, 0.4128016};
  ASSERT_EQ(f.b.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(f.b[i], b[i], 1e-8);
    EXPECT_NEAR(f.a[i], a[i], 1e-7);
  }
}

TEST(Butterworth, MatchesScipyButterFourthOrder) {
  // scipy.signal.butter(4, 0.2).
  const DigitalFilter f = butterworth_low_pass(4, 100.0, 1000.0);
  const std::vector<double> b{0.00482434, 0.01929737, 0.02894606, 0.01929737, 0.00482434};
  const std::vector<double> a{1.0, -2.36951301, 2.31398841, -1.05466541, 0.18737949};
  ASSERT_EQ(f.b.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(f.b[i], b[i], 1e-8);
    EXPECT_NEAR(f.a[i], a[i], 1e-8);
  }
}

TEST(Butterworth, UnitDcGainAndHalfPowerAtTheCutoff) {
  for (const int order : {2, 4}) {
    const DigitalFilter f = butterworth_low_pass(order, 10.0, 1000.0);
    EXPECT_NEAR(std::abs(frequency_response(f, 0.0, 1000.0)), 1.0, 1e-9) << order;
    // |H(fc)|^2 = 1/2: the zero-phase (squared) response is 1/2 there.
    EXPECT_NEAR(std::norm(frequency_response(f, 10.0, 1000.0)), 0.5, 1e-9) << order;
    // Butterworth is maximally flat: |H|^2 = 1 / (1 + (w / wc)^(2n)) in the
    // pre-warped frequency, so at fc / 2: 1 / (1 + (tan(pi 5/1000) / tan(pi 10/1000))^(2n)).
    const double ratio = std::tan(kPi * 5 / 1000) / std::tan(kPi * 10 / 1000);
    EXPECT_NEAR(std::norm(frequency_response(f, 5.0, 1000.0)), 1 / (1 + std::pow(ratio, 2 * order)), 1e-9);
  }
}

TEST(Butterworth, SteadyStateInitialConditionsHoldAStep) {
  const DigitalFilter f = butterworth_low_pass(4, 10.0, 1000.0);
  const std::vector<double> ones(50, 1.0);
  for (const double y : filter_forward(f, ones, steady_state_initial_conditions(f))) EXPECT_NEAR(y, 1.0, 1e-9);
}

TEST(Butterworth, FiltfiltHasNoPhaseLagAndTheSquaredGain) {
  const double fs = 1000, fc = 10;
  const DigitalFilter f = butterworth_low_pass(4, fc, fs);
  for (const double freq : {2.0, 10.0}) {
    std::vector<double> x(4000);
    for (size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2 * kPi * freq * static_cast<double>(i) / fs);
    const std::vector<double> y = filtfilt(f, x);
    const double gain = std::norm(frequency_response(f, freq, fs));
    // Away from the ends the output is the input times |H|^2, with no delay.
    for (size_t i = 1000; i < 3000; ++i) EXPECT_NEAR(y[i], gain * x[i], 1e-6) << freq << " Hz, sample " << i;
  }
  EXPECT_NEAR(std::norm(frequency_response(f, fc, fs)), 0.5, 1e-9);
}

TEST(Butterworth, FiltfiltKeepsAConstantEverywhereAndARampInside) {
  // The steady-state initial conditions make a constant pass untouched up to
  // the ends. A ramp passes untouched once the start-up transient of each
  // pass has died out (it is still 1.7e-5 of the slope 300 samples in, so
  // the middle of a 4000-sample ramp is checked).
  const DigitalFilter f = butterworth_low_pass(4, 10.0, 1000.0);
  const std::vector<double> constant(200, 0.7);
  for (const double y : filtfilt(f, constant)) EXPECT_NEAR(y, 0.7, 1e-9);
  std::vector<double> x(4000);
  for (size_t i = 0; i < x.size(); ++i) x[i] = 0.3 + 0.01 * static_cast<double>(i);
  const std::vector<double> y = filtfilt(f, x);
  ASSERT_EQ(y.size(), x.size());
  for (size_t i = 1500; i < 2500; ++i) EXPECT_NEAR(y[i], x[i], 1e-8) << i;
}

TEST(Butterworth, DerivativeIsExactOnAQuadraticInside) {
  std::vector<double> x(20);
  const double h = 0.01;
  for (size_t i = 0; i < x.size(); ++i) {
    const double t = h * static_cast<double>(i);
    x[i] = 3 * t * t + 2 * t;
  }
  const auto d = derivative(x, h);
  for (size_t i = 1; i + 1 < x.size(); ++i) EXPECT_NEAR(d[i], 6 * h * static_cast<double>(i) + 2, 1e-9);
}

TEST(Butterworth, BadSettingsNameTheField) {
  try {
    (void)butterworth_low_pass(3, 600.0, 1000.0);
    FAIL() << "no error";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.issues().size(), 2u);
    EXPECT_EQ(e.issues()[0].field, "filter_order");
    EXPECT_EQ(e.issues()[1].field, "cutoff_Hz");
    EXPECT_EQ(e.issues()[1].limit, "must be in (0, 500)");
  }
  const DigitalFilter f = butterworth_low_pass(4, 10.0, 1000.0);
  const std::vector<double> short_signal(15, 0.0);
  EXPECT_THROW((void)filtfilt(f, short_signal), ValidationError);
}

}  // namespace
}  // namespace flextune::identification
