// Which integrator a sampled run uses (IntegratorSettings::method) and, for
// the fixed step, how many RK4 sub-steps per control tick.
//
// The sub-step rule (substeps_per_tick = 0): n = ceil(h rho / kStepRadius),
// at least 1, and at least h / max_step_s when max_step_s > 0, where h is the
// control tick (s) and rho (1/s) the plant's spectral radius: the largest
// |eigenvalue| of the analytic Jacobian plant.jacobian over link angles q2 on
// a grid of kSpectralGridPoints across the circle, at rest, with a torque
// large enough for the motors to slip (2 Fs + 1 N m, so the dead zone's
// slope is 1: sticking removes the stiff mode). For the paper's robot with
// Jm = 0, rho is 1540 1/s: the motor-angle mode of joint 1, about
// k1 / (xi1 + Fv1) = 124743 / 80.6 = 1547 1/s. With Jm > 0 the tanh friction
// makes it about Fs / (v_s Jm): 3.6e7 1/s at the motor-inertia preset's
// Jm = 1e-3 kg m^2 and v_s = 1e-4 rad/s.
//
// kStepRadius = 0.1 is set by accuracy, not stability (RK4 is stable up to
// h rho = 2.785 on the negative real axis): every tick's torque jump
// excites the stiff mode, and its RK4 error dominates. Measured on the
// paper's rigid law against CVODE at rtol 1e-14 (docs/benchmarks.md): at
// 10 kHz (h rho = 0.154) one sub-step leaves 1.9e-9 rad, two 3e-10 rad (the
// reference's own level); at 1 kHz 2, 4, 8, 16 sub-steps leave 1.6e-6,
// 7.2e-8, 3.8e-9, 2.2e-10 rad. So the rule gives 2 sub-steps at 10 kHz and
// 16 at 1 kHz for the paper's robot, each within 1e-9 rad.
//
// method = automatic: fixed_step when the timing is sampled and the rule
// asks for at most kMaxAutomaticSubsteps sub-steps, cvode otherwise (stiff
// plants, Jm > 0 with dry friction, slow control rates), so the default
// never takes thousands of RK4 steps where BDF takes a few.
#pragma once

#include "flextune/plant.hpp"
#include "flextune/scenario.hpp"

namespace flextune {

struct SampledIntegration {
  IntegrationMethod method = IntegrationMethod::cvode;  ///< cvode or fixed_step, never automatic
  int substeps_per_tick = 0;          ///< fixed_step only (0 with cvode)
  double spectral_radius_per_s = 0;   ///< rho (1/s); 0 when the rule was not needed
};

inline constexpr double kStepRadius = 0.1;        ///< h rho per RK4 sub-step the rule aims at (-)
inline constexpr int kMaxAutomaticSubsteps = 64;  ///< above: automatic uses CVODE
inline constexpr int kSpectralGridPoints = 16;    ///< link angles q2 the spectral radius is taken over

/// The largest |eigenvalue| of d(dy/dt)/dy over the q2 grid (1/s); see above.
double plant_spectral_radius(const FlexibleJointPlant& plant);

/// The integrator and sub-step count for sampled control at tick `tick_s`.
/// Throws ValidationError when fixed_step is asked for explicitly and its
/// rule needs more than ScenarioLimits::kMaxSubstepsPerTick sub-steps.
SampledIntegration choose_sampled_integration(const IntegratorSettings& settings, double tick_s,
                                              const FlexibleJointPlant& plant);

}  // namespace flextune
