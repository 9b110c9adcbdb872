// Which integrator a sampled run uses (IntegratorSettings::method) and, for
// the fixed step, how many RK4 sub-steps per control tick.
//
// The sub-step rule (substeps_per_tick = 0): n = ceil(h rho / r), at least
// 1, and at least h / max_step_s when max_step_s > 0, where h is the control
// tick (s), rho (1/s) the spectral radius of what the stages integrate, and r
// the step radius below. rho is the largest |eigenvalue| of the analytic
// Jacobian plant.jacobian over link angles q2 on a grid of
// kSpectralGridPoints across the circle, at rest, with a torque large enough
// for the motors to slip (2 Fs + 1 N m, so the dead zone's slope is 1:
// sticking removes the stiff mode).
//
// Jm = 0 (reduced order): the fixed step integrates each motor's deflection
// decay -k (q - qe) / (xi + Fv) exactly (its exponential stages,
// fixed_step_integrator.hpp), so rho is taken without it: 186.5 1/s for the
// paper's robot, its link modes, where the decay itself is 1547 1/s (joint
// 1). r = kExponentialStepRadius = 0.05 aims at 1e-8 rad, the bound issue 14
// allows where the speed target needs it. Measured on the paper's rigid law
// against CVODE at rtol 1e-14 (core.FixedStepSubSteps, docs/benchmarks.md):
// at 10 kHz one sub-step leaves 2.4e-10 rad; at 1 kHz 2, 3, 4, 8 sub-steps
// leave 7.3e-8, 1.6e-8, 5.5e-9, 3.8e-10 rad. So the rule gives 1 sub-step at
// 10 kHz (within 1e-9 rad) and 4 at 1 kHz (within 1e-8 rad; 8 would reach
// 1e-9 at half the speed, under 1000 times real time).
//
// Jm > 0 (full order, plain RK4): r = kStepRadius = 0.1, set by accuracy,
// not stability (RK4 is stable up to h rho = 2.785 on the negative real
// axis): a tick's torque jump excites the stiffest mode and its RK4 error
// dominates. With the tanh friction rho is about Fs / (v_s Jm): 3.6e7 1/s
// at the motor-inertia preset's Jm = 1e-3 kg m^2 and v_s = 1e-4 rad/s, so
// such a plant goes to CVODE.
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

inline constexpr double kStepRadius = 0.1;        ///< h rho per RK4 sub-step the rule aims at, Jm > 0 (-)
inline constexpr double kExponentialStepRadius = 0.05;  ///< the same for the exponential stages, Jm = 0 (-)
inline constexpr int kMaxAutomaticSubsteps = 64;  ///< above: automatic uses CVODE
inline constexpr int kSpectralGridPoints = 16;    ///< link angles q2 the spectral radius is taken over

/// The largest |eigenvalue| over the q2 grid of d(dy/dt)/dy, without the
/// motors' deflection decay when Jm = 0 (1/s); see above.
double plant_spectral_radius(const FlexibleJointPlant& plant);

/// The integrator and sub-step count for sampled control at tick `tick_s`.
/// Throws ValidationError when fixed_step is asked for explicitly and its
/// rule needs more than ScenarioLimits::kMaxSubstepsPerTick sub-steps.
SampledIntegration choose_sampled_integration(const IntegratorSettings& settings, double tick_s,
                                              const FlexibleJointPlant& plant);

}  // namespace flextune
