// The dynamic fit's stated standard deviations against the real scatter of
// its estimates, and its bias on low-speed motions that reverse (issue 13,
// items 1 to 3). Data: eq. 2 evaluated exactly along prescribed motions
// (generate_dynamic_rigid), so the only errors are the stated current noise
// and the encoder's quantisation and the truth is known to every digit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "flextune/identification/dynamic_identification.hpp"
#include "flextune/identification/measurement_generator.hpp"

namespace flextune::identification {
namespace {

/// Every reported parameter (DynamicIdentification::estimates, then
/// dry_friction_estimates) with its true value.
std::vector<Estimate> reported(const DynamicIdentification& id) {
  std::vector<Estimate> all = id.estimates;
  all.insert(all.end(), id.dry_friction_estimates.begin(), id.dry_friction_estimates.end());
  return all;
}

std::vector<double> truth(const RigidDynamicGeneratorSettings& g) {
  return {g.inertia.alpha_kg_m2,       g.inertia.beta_kg_m2,       g.inertia.delta_kg_m2,
          g.viscous_friction_N_m_s(0), g.viscous_friction_N_m_s(1), g.dry_friction_N_m(0),
          g.viscous_friction_N_m_s(0), g.dry_friction_N_m(1),       g.viscous_friction_N_m_s(1)};
}

TEST(DynamicStatistics, StandardDeviationsMatchTheScatterOverFortySeeds) {
  // z = (estimate - truth) / sigma over 40 seeds: if sigma is the real
  // scatter, z has mean 0 and standard deviation 1. For 40 draws the sample
  // mean has a standard error of 0.16 and the sample sd one of 0.11; the
  // rule of issue 13 allows mean within 0.5 and sd in [0.7, 1.4].
  // Default settings (10 Hz cut-off) and the generator's default noise
  // (0.01 A, 2^-20 rev encoder). Before the rest guard and the per-joint
  // weights: alpha, beta, delta means +1.4 sigma (the filter smeared the
  // unknown Coulomb torque of a joint that starts or stops), delta z sd
  // 0.58 (one pooled sigma for joints whose noise differs by 2).
  constexpr int kSeeds = 40;
  const DynamicSettings settings;
  RigidDynamicGeneratorSettings g;
  const std::vector<double> x_true = truth(g);
  std::vector<std::vector<double>> z(x_true.size());
  std::vector<std::string> names;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    g.seed = static_cast<std::uint64_t>(seed);
    const auto est = reported(identify_dynamics(generate_dynamic_rigid(g), settings));
    ASSERT_EQ(est.size(), x_true.size());
    names.clear();
    for (size_t i = 0; i < est.size(); ++i) {
      z[i].push_back((est[i].value - x_true[i]) / est[i].sigma);
      names.push_back(est[i].name);
    }
  }
  for (size_t i = 0; i < z.size(); ++i) {
    const ResidualStatistics s = residual_statistics(z[i]);
    std::printf("z(%s): mean %+.3f sd %.3f\n", names[i].c_str(), s.mean, s.standard_deviation);
    EXPECT_LT(std::abs(s.mean), 0.5) << names[i];
    EXPECT_GT(s.standard_deviation, 0.7) << names[i];
    EXPECT_LT(s.standard_deviation, 1.4) << names[i];
  }
}

TEST(DynamicStatistics, DryFrictionUnbiasedOnReversingLowSpeedMotions) {
  // No current noise, no quantisation: what is left is the method's own
  // error. Each low-speed motion reverses twice at 0.25 rad/s^2; the
  // filtered torque's Coulomb step is smeared over the filter's response,
  // so sign(dq) must be filtered alike or Fs comes back high.
  RigidDynamicGeneratorSettings g;
  g.current_noise_A = 0;
  g.encoder_resolution_rad = 0;
  const DynamicIdentification id = identify_dynamics(generate_dynamic_rigid(g));
  for (int j = 0; j < 2; ++j) {
    const double fs = id.dry_friction_estimates[static_cast<size_t>(2 * j)].value;
    const double bias = fs / g.dry_friction_N_m(j) - 1;
    std::printf("Fs%d = %.6f (true %.6f): %+.4f %%\n", j + 1, fs, g.dry_friction_N_m(j), 100 * bias);
    EXPECT_LT(std::abs(bias), 1e-4) << "joint " << j + 1;  // measured: -0.0006 %, -0.0003 %
  }
  // The rest at the default 10 Hz: measured +0.0049, +0.0061, +0.0037 %
  // (the central differences' error), +0.0014, +0.0013 % for Fv; without
  // the rest guard the inertial constants were +0.085, -0.075, +0.070 %.
  for (size_t i = 0; i < 5; ++i) {
    const double bias = id.estimates[i].value / truth(g)[i] - 1;
    std::printf("%s: %+.4f %%\n", id.estimates[i].name.c_str(), 100 * bias);
    EXPECT_LT(std::abs(bias), 2e-4) << id.estimates[i].name;
  }
}

}  // namespace
}  // namespace flextune::identification
