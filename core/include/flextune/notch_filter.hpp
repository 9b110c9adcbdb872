// A notch filter on a law's torque output, per joint, at a chosen mode
// frequency f (Hz), depth D (dB, < 0) and width (the poles' damping ratio
// zeta_p):
//   H(s) = (s^2 + 2 zeta_z w s + w^2) / (s^2 + 2 zeta_p w s + w^2),
//   w = 2 pi f,  zeta_z = zeta_p 10^(D/20),  |H(j w)| = zeta_z / zeta_p = 10^(D/20),
// and H = 1 at zero and infinite frequency. Continuous timing integrates H
// (state x1' = x2, x2' = -w^2 x1 - 2 zeta_p w x2 + u, y = u + 2 w (zeta_z -
// zeta_p) x2); sampled timing runs the biquad a controller would, H by the
// bilinear transform prewarped at w (so the centre gain stays exact), in
// transposed direct form II. The law itself sees the torque it computed
// (its own model does not know the filter).
#pragma once

#include <array>
#include <memory>

#include "flextune/controller.hpp"

namespace flextune {

struct NotchSettings {
  /// One entry per joint; 0: no notch on that joint (Hz).
  JointVector frequency_Hz = JointVector::Zero(kJoints);
  double depth_dB = -20;             ///< gain at the centre (dB), in [-60, 0)
  double width = 0.5;                ///< zeta_p, the poles' damping ratio, in (0, 2]
};

/// One joint's biquad for sampled timing: y = b0 u + s1; s1 <- b1 u - a1 y + s2; s2 <- b2 u - a2 y.
struct BiquadCoefficients {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

/// The prewarped bilinear transform of H at sampling period h_s (s).
BiquadCoefficients notch_biquad(double frequency_Hz, double depth_dB, double width, double h_s);

/// |H(j 2 pi f)| of the continuous notch.
double notch_gain(double centre_Hz, double depth_dB, double width, double f_Hz);

/// |H(exp(j 2 pi f h))| of the biquad.
double biquad_gain(const BiquadCoefficients& c, double f_Hz, double h_s);

/// `law` with its torque filtered: 2 more states per joint after the law's own;
/// `notch.frequency_Hz` has one entry per joint (ValidationError otherwise).
/// `sampled_period_s` > 0: the biquad at that period; 0: the continuous filter.
std::unique_ptr<Controller> with_notch(std::unique_ptr<Controller> law, const NotchSettings& notch,
                                       double sampled_period_s);

}  // namespace flextune
