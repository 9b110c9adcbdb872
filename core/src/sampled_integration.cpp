#include "flextune/sampled_integration.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "flextune/errors.hpp"

namespace flextune {

double plant_spectral_radius(const FlexibleJointPlant& plant) {
  const int n = plant.state_size();
  // 2 Fs + 1 N m: above the dead zone at rest, so the motors slip.
  const JointVector slipping_torque = 2 * plant.drives().dry_friction_N_m + JointVector::Ones(plant.joint_count());
  std::vector<double> y(static_cast<size_t>(n));
  Eigen::MatrixXd jacobian(n, n);
  std::vector<double> row_major(static_cast<size_t>(n * n));
  std::vector<double> rates(static_cast<size_t>(n));
  double radius = 0;
  for (int i = 0; i < kSpectralGridPoints; ++i) {
    const double q2 = -std::numbers::pi + 2 * std::numbers::pi * i / kSpectralGridPoints;
    // Every joint but the first at the grid angle: the base joint never
    // changes A(q), and for the two-link arm this is the grid in q2.
    JointVector pose = JointVector::Constant(plant.joint_count(), q2);
    pose(0) = 0;
    plant.pack(plant.at_rest(pose), y);
    plant.jacobian(y, slipping_torque, row_major);
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) jacobian(r, c) = row_major[static_cast<size_t>(r * n + c)];
    }
    if (plant.reduced_order()) {
      // Without the deflection's decay -lambda (q - qe), which the
      // exponential stages integrate exactly: what is left for the stages.
      plant.motor_decay_rates(y, slipping_torque, rates);
      const int joints = plant.joint_count();
      for (int j = 0; j < joints; ++j) {
        const double rate = rates[static_cast<size_t>(2 * joints + j)];
        jacobian(2 * joints + j, 2 * joints + j) += rate;
        jacobian(2 * joints + j, j) -= rate;
      }
    }
    const Eigen::EigenSolver<Eigen::MatrixXd> eigen(jacobian, false);
    if (eigen.info() != Eigen::Success) continue;
    radius = std::max(radius, eigen.eigenvalues().cwiseAbs().maxCoeff());
  }
  return radius;
}

SampledIntegration choose_sampled_integration(const IntegratorSettings& settings, double tick_s,
                                              const FlexibleJointPlant& plant) {
  SampledIntegration chosen;
  if (settings.method == IntegrationMethod::cvode) return chosen;
  // Sub-steps the max_step_s cap alone asks for (1e-9: a whole number of
  // caps per tick is not rounded up by one).
  const double by_cap = settings.max_step_s > 0 ? std::ceil(tick_s / settings.max_step_s - 1e-9) : 1.0;
  double wanted = 0;
  if (settings.substeps_per_tick > 0) {
    wanted = std::max<double>(settings.substeps_per_tick, by_cap);
  } else {
    chosen.spectral_radius_per_s = plant_spectral_radius(plant);
    const double radius = plant.reduced_order() ? kExponentialStepRadius : kStepRadius;
    wanted = std::max({1.0, std::ceil(tick_s * chosen.spectral_radius_per_s / radius), by_cap});
  }
  if (settings.method == IntegrationMethod::automatic) {
    if (!(wanted <= kMaxAutomaticSubsteps)) return {IntegrationMethod::cvode, 0, chosen.spectral_radius_per_s};
  } else if (!(wanted <= ScenarioLimits::kMaxSubstepsPerTick)) {
    const std::string why = settings.substeps_per_tick > 0
                                ? "integrator.max_step_s = " + format_number(settings.max_step_s)
                                : "the plant's spectral radius of " + format_number(chosen.spectral_radius_per_s) +
                                      " 1/s (sampled_integration.hpp)";
    throw ValidationError("integrator.substeps_per_tick", format_number(wanted) + " needed",
                          "fixed_step allows at most " + std::to_string(ScenarioLimits::kMaxSubstepsPerTick) +
                              " sub-steps per tick, and " + why + " at a tick of " + format_number(tick_s) +
                              " s needs more: use integrator.method = cvode");
  }
  chosen.method = IntegrationMethod::fixed_step;
  chosen.substeps_per_tick = static_cast<int>(wanted);
  return chosen;
}

}  // namespace flextune
