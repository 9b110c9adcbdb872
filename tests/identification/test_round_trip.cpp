// Round trips: data generated with known parameters and stated noise, then
// identified; the estimates must come back within 3 of their own reported
// standard deviations (and, over many seeds, the normalised errors must
// have the spread the standard deviations claim).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "flextune/identification/dynamic_identification.hpp"
#include "flextune/identification/geometric_identification.hpp"
#include "flextune/identification/measurement_generator.hpp"
#include "flextune/identification/modal_identification.hpp"
#include "paper_robot.hpp"

namespace flextune::identification {
namespace {

/// Mean and standard deviation of normalised errors z = (estimate - truth) / sigma.
struct Spread {
  double mean = 0, sd = 0;
};
Spread spread(const std::vector<double>& z) {
  const auto s = residual_statistics(z);
  return {s.mean, s.standard_deviation};
}

TEST(RoundTrip, GeometricLengthsWithinThreeSigma) {
  GeometricGeneratorSettings g;  // 15 um per coordinate, the paper's point counts
  const GeometricIdentification id = identify_geometry(generate_geometric(g));
  std::printf("L1 = %.6f +- %.6f m (true %.6f), L2 = %.6f +- %.6f m (true %.6f), validation mean %.1f um sd %.1f um\n",
              id.l1.value, id.l1.sigma, g.lengths_m(0), id.l2.value, id.l2.sigma, g.lengths_m(1),
              1e6 * id.validation.mean, 1e6 * id.validation.standard_deviation);
  EXPECT_LE(std::abs(id.l1.value - g.lengths_m(0)), 3 * id.l1.sigma);
  EXPECT_LE(std::abs(id.l2.value - g.lengths_m(1)), 3 * id.l2.sigma);
  EXPECT_GT(id.l1.sigma, 0.0);
  ASSERT_EQ(id.validation_errors_m.size(), 5u);
}

TEST(RoundTrip, GeometricStandardDeviationsAreCalibrated) {
  // Over 200 seeds, (L - L_true) / sigma has mean ~0 and spread ~1: the
  // reported sigma is the real scatter (for 200 draws, the sample mean has a
  // standard error of 0.07 and the sample sd one of 0.05; 4 of those allowed).
  std::vector<double> z1, z2;
  GeometricGeneratorSettings g;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    g.seed = seed;
    const GeometricIdentification id = identify_geometry(generate_geometric(g));
    z1.push_back((id.l1.value - g.lengths_m(0)) / id.l1.sigma);
    z2.push_back((id.l2.value - g.lengths_m(1)) / id.l2.sigma);
  }
  const Spread s1 = spread(z1), s2 = spread(z2);
  std::printf("z(L1): mean %.3f sd %.3f; z(L2): mean %.3f sd %.3f\n", s1.mean, s1.sd, s2.mean, s2.sd);
  EXPECT_LT(std::abs(s1.mean), 0.28);
  EXPECT_LT(std::abs(s2.mean), 0.28);
  EXPECT_NEAR(s1.sd, 1.0, 0.2);
  EXPECT_NEAR(s2.sd, 1.0, 0.2);
}

/// Mean validation error over 200 seeds x 5 points, and the mean sigma_L1 + sigma_L2 (m).
std::pair<double, double> validation_over_seeds(double arc_rad) {
  GeometricGeneratorSettings g;
  g.q1_to_rad = g.q1_from_rad + arc_rad;
  g.q2_to_rad = g.q2_from_rad + arc_rad;
  std::vector<double> errors;
  double sigmas = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    g.seed = seed;
    const auto id = identify_geometry(generate_geometric(g));
    errors.insert(errors.end(), id.validation_errors_m.begin(), id.validation_errors_m.end());
    sigmas += (id.l1.sigma + id.l2.sigma) / 200;
  }
  return {residual_statistics(errors).mean, sigmas};
}

TEST(RoundTrip, GeometricValidationErrorComesFromTheShortArcs) {
  // The tracker alone gives |e| of a 3-D Gaussian, sigma 15 um per
  // coordinate: mean 2 sqrt(2/pi) sigma = 23.9 um. The model adds the errors
  // of the identified lengths, centre and frame angle, of the order of
  // sigma_L1 + sigma_L2: the mean must lie between the tracker's alone and
  // the tracker's plus twice that. Short arcs (the paper's ~45 and ~40 deg)
  // fix the centres poorly, so their error is several times the tracker's;
  // 150 deg arcs bring it close to the tracker's.
  const double tracker = 2 * std::sqrt(2 / kPi) * GeometricGeneratorSettings{}.tracker_noise_m;
  const auto [short_mean, short_sigmas] = validation_over_seeds(0.7854);
  const auto [long_mean, long_sigmas] = validation_over_seeds(150 * kDegToRad);
  std::printf("validation error, 45 deg arcs: mean %.1f um (sigma_L1 + sigma_L2 %.1f um); 150 deg arcs: %.1f um "
              "(%.1f um); tracker alone %.1f um\n",
              1e6 * short_mean, 1e6 * short_sigmas, 1e6 * long_mean, 1e6 * long_sigmas, 1e6 * tracker);
  for (const auto& [mean, sigmas] : {std::pair{short_mean, short_sigmas}, std::pair{long_mean, long_sigmas}}) {
    EXPECT_GT(mean, 0.9 * tracker);
    EXPECT_LT(mean, tracker + 2 * sigmas);
  }
  EXPECT_GT(short_mean, 3 * long_mean);
}

TEST(RoundTrip, GeometricNoiseFreeIsExact) {
  GeometricGeneratorSettings g;
  g.tracker_noise_m = 0;
  const auto id = identify_geometry(generate_geometric(g));
  EXPECT_NEAR(id.l1.value, g.lengths_m(0), 1e-10);
  EXPECT_NEAR(id.l2.value, g.lengths_m(1), 1e-10);
  EXPECT_LT(id.validation.max_abs, 1e-10);
}

TEST(RoundTrip, ModalStiffnessWithinThreeSigmaAndCalibrated) {
  ModalGeneratorSettings m;
  m.robot = test::paper_robot_parameters();
  const InertialConstants inertia = inertial_constants(m.robot);
  std::vector<double> z1, z2;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    m.seed = seed;
    const auto id = identify_modal(generate_modal(m), inertia);
    z1.push_back((id.k1.value - test::kK1) / id.k1.sigma);
    z2.push_back((id.k2.value - test::kK2) / id.k2.sigma);
    if (seed == 1) {
      std::printf("k1 = %.0f +- %.0f (true %.0f), k2 = %.1f +- %.1f (true %.1f), c1 = %.3f, c2 = %.3f\n", id.k1.value,
                  id.k1.sigma, test::kK1, id.k2.value, id.k2.sigma, test::kK2, id.c1->value, id.c2->value);
      EXPECT_LE(std::abs(id.k1.value - test::kK1), 3 * id.k1.sigma);
      EXPECT_LE(std::abs(id.k2.value - test::kK2), 3 * id.k2.sigma);
      ASSERT_TRUE(id.c1 && id.c2);
      // The ratios were generated from the true k and c: c comes back as
      // c_true sqrt(k / k_true), so within 3 sigma of c (sigma from k).
      EXPECT_LE(std::abs(id.c1->value - test::kXi1), 3 * id.c1->sigma + 1e-9);
      EXPECT_LE(std::abs(id.c2->value - test::kXi2), 3 * id.c2->sigma + 1e-9);
    }
  }
  // 3 rows x 2 frequencies for 2 unknowns: only 4 degrees of freedom, so the
  // sigma estimate itself scatters (chi^2 with 4 dof); z then follows a
  // Student t with 4 dof, sd sqrt(2) = 1.41. Allow [0.95, 1.9] over 100 seeds.
  const Spread s1 = spread(z1), s2 = spread(z2);
  std::printf("z(k1): mean %.3f sd %.3f; z(k2): mean %.3f sd %.3f\n", s1.mean, s1.sd, s2.mean, s2.sd);
  EXPECT_LT(std::abs(s1.mean), 0.45);
  EXPECT_LT(std::abs(s2.mean), 0.45);
  EXPECT_GT(s1.sd, 0.95);
  EXPECT_LT(s1.sd, 1.9);
  EXPECT_GT(s2.sd, 0.95);
  EXPECT_LT(s2.sd, 1.9);
}

/// The base parameters in the order of DynamicIdentification::estimates.
std::vector<double> true_base_parameters(const RobotParameters& robot) {
  const InertialConstants c = inertial_constants(robot);
  return {c.alpha_kg_m2, c.beta_kg_m2, c.delta_kg_m2, robot.joints[0].viscous_friction_N_m_s_per_rad,
          robot.joints[1].viscous_friction_N_m_s_per_rad};
}

void print(const DynamicIdentification& id, const std::vector<double>& truth) {
  for (size_t i = 0; i < truth.size(); ++i) {
    std::printf("%s = %.5f +- %.5f (true %.5f, %+.3f %%)\n", id.estimates[i].name.c_str(), id.estimates[i].value,
                id.estimates[i].sigma, truth[i], 100 * (id.estimates[i].value / truth[i] - 1));
  }
  for (const auto& e : id.dry_friction_estimates) std::printf("%s = %.5f +- %.5f\n", e.name.c_str(), e.value, e.sigma);
  std::printf("residual (unfiltered torque): mean %.4f sd %.4f N m over %zu equations, condition %.1f\n",
              id.residual.mean, id.residual.standard_deviation, id.equations, id.condition_number);
}

TEST(RoundTrip, DynamicNearlyRigidRobotWithinThreeSigma) {
  // With joints 100 times stiffer the motor angle is the link angle, eq. 2
  // holds for the logged q, and only the noise is left: current noise
  // 0.01 A (K = 5 and 2.5 N m/A), encoder resolution 2^-20 rev.
  DynamicGeneratorSettings d;
  d.robot = test::paper_robot_parameters();
  for (auto& j : d.robot.joints) j.stiffness_N_m_per_rad *= 100;
  const DynamicIdentification id = identify_dynamics(generate_dynamic(d));
  const auto truth = true_base_parameters(d.robot);
  print(id, truth);
  for (size_t i = 0; i < truth.size(); ++i) {
    EXPECT_LE(std::abs(id.estimates[i].value - truth[i]), 3 * id.estimates[i].sigma) << id.estimates[i].name;
  }
  EXPECT_LE(std::abs(id.dry_friction_estimates[0].value - test::kFs1), 3 * id.dry_friction_estimates[0].sigma);
  EXPECT_LE(std::abs(id.dry_friction_estimates[2].value - test::kFs2), 3 * id.dry_friction_estimates[2].sigma);
}

TEST(RoundTrip, DynamicFlexibilityBiasesTheInertiaSlightly) {
  // On the paper's flexible robot eq. 2 is written with the motor angle q
  // while the links move with qe: the inertial constants come back a little
  // off (alpha -0.020, beta +0.313, delta +0.151 % without noise, many of
  // their sigmas), the friction within 3 sigma. The 0.4 % bound is that
  // measured bias with a margin, not a noise figure: it catches a change in
  // the pipeline. The bias is the joints' doing: 100 times stiffer joints
  // remove nine tenths of it (+0.001, +0.003, +0.002 %). Which samples are
  // fitted moves it between the constants: before issue 13's rest guard it
  // was +0.147, +0.191, +0.178 %.
  DynamicGeneratorSettings d;
  d.robot = test::paper_robot_parameters();
  d.current_noise_A = 0;
  d.encoder_resolution_rad = 0;
  const DynamicIdentification flexible = identify_dynamics(generate_dynamic(d));
  const auto truth = true_base_parameters(d.robot);
  print(flexible, truth);
  for (auto& j : d.robot.joints) j.stiffness_N_m_per_rad *= 100;
  const DynamicIdentification stiff = identify_dynamics(generate_dynamic(d));
  for (size_t i = 0; i < 3; ++i) {
    const double bias = flexible.estimates[i].value / truth[i] - 1;
    const double stiff_bias = stiff.estimates[i].value / truth[i] - 1;
    EXPECT_LT(std::abs(bias), 4e-3) << flexible.estimates[i].name;
    EXPECT_LT(std::abs(stiff_bias), 0.1 * std::abs(bias)) << flexible.estimates[i].name;
  }
  for (size_t i = 3; i < 5; ++i) {
    EXPECT_LE(std::abs(flexible.estimates[i].value - truth[i]), 3 * flexible.estimates[i].sigma) << flexible.estimates[i].name;
  }
}

}  // namespace
}  // namespace flextune::identification
