// Data that cannot give a unique or a trustworthy answer (issue 13, items 4
// and 5): modal rows at one configuration or at two close ones, geometric
// circles whose angle columns contradict their set. Each is refused naming
// the field, the value and the limit, or warned about in the result.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "flextune/errors.hpp"
#include "flextune/identification/dynamic_identification.hpp"
#include "flextune/identification/geometric_identification.hpp"
#include "flextune/identification/measurement_generator.hpp"
#include "flextune/identification/modal_identification.hpp"
#include "paper_robot.hpp"

namespace flextune::identification {
namespace {

/// The message of the ValidationError `f` throws ("" when none).
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "";
}

std::vector<MeasuredModes> modal_rows(std::vector<double> q2_deg, std::uint64_t seed = 1, double noise_Hz = 0.05) {
  ModalGeneratorSettings m;
  m.robot = test::paper_robot_parameters();
  m.q2_rad.clear();
  for (const double d : q2_deg) m.q2_rad.push_back(d * kDegToRad);
  m.seed = seed;
  m.frequency_noise_Hz = noise_Hz;
  return generate_modal(m);
}

const InertialConstants kPaperInertia = inertial_constants(test::paper_robot_parameters());

TEST(RefusedData, ModalRowsAtOneConfigurationAreRefused) {
  // Three rows at q2 = 0 gave k1 = 71519 against a truth of 98000: one
  // configuration's two frequencies are met by two stiffness pairs.
  const std::string m = refusal([] { (void)identify_modal(modal_rows({0, 0, 0}), kPaperInertia); });
  EXPECT_NE(m.find("modes = 3 rows with cos q2 from 1 (q2 = 0 deg) to 1 (q2 = 0 deg)"), std::string::npos) << m;
  EXPECT_NE(m.find("differ by at least 0.1"), std::string::npos) << m;
  // q2 and -q2 are one configuration for eq. 4 (A depends on cos q2).
  EXPECT_NE(refusal([] { (void)identify_modal(modal_rows({30, -30}), kPaperInertia); }), "");
}

TEST(RefusedData, ModalRowsAtTwoClosePosesAreRefused) {
  // 0 and 5 deg gave k2 = 22030 against 15800; with the rule off, 100 seeds
  // at 0.05 Hz took the wrong pair 49 times at 5 deg, 6 at 15 deg, 0 at 20.
  const std::string m = refusal([] { (void)identify_modal(modal_rows({0, 5}), kPaperInertia); });
  EXPECT_NE(m.find("(q2 = 5 deg)"), std::string::npos) << m;
  EXPECT_NE(m.find("e.g. q2 = 0 and 25.8"), std::string::npos) << m;
  EXPECT_EQ(refusal([] { (void)identify_modal(modal_rows({0, 26}), kPaperInertia); }), "");
}

TEST(RefusedData, ModalAmbiguousFitIsWarnedAbout) {
  // 0 and 26 deg pass the rule, but with 0.5 Hz of noise the two pairs are
  // no longer told apart: seed 1 has the second answer within 9 sigma^2.
  const auto id = identify_modal(modal_rows({0, 26}, 1, 0.5), kPaperInertia);
  ASSERT_FALSE(id.warnings.empty());
  EXPECT_NE(id.warnings[0].find("the data have two answers"), std::string::npos) << id.warnings[0];
  // Table 1's configurations at 0.05 Hz: no seed of 100 is warned about.
  int warned = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    warned += identify_modal(modal_rows({0, 45, 90}, seed), kPaperInertia).warnings.empty() ? 0 : 1;
  }
  EXPECT_EQ(warned, 0);
}

TEST(RefusedData, GeometricFixedJointThatDriftsIsRefused) {
  // q2 drifting by 0.05 rad during the q1 circle gave L1 8 sigma off.
  GeometricGeneratorSettings g;
  g.q2_drift_rad = 0.05;
  const std::string m = refusal([&] { (void)identify_geometry(generate_geometric(g)); });
  EXPECT_NE(m.find("q1_circle.q2_rad = spread 0.05 rad (1 to 1.05)"), std::string::npos) << m;
  EXPECT_NE(m.find("must stay within 0.001 rad on q1_circle"), std::string::npos) << m;
  // At the limit, 1e-3 rad, the drift's effect on L1 is a fraction of sigma:
  // the mean z over 100 seeds moves by less than 0.3 from the undrifted one.
  double shift = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    g.seed = seed;
    g.q2_drift_rad = 1e-3;
    const auto drifted = identify_geometry(generate_geometric(g));
    g.q2_drift_rad = 0;
    const auto held = identify_geometry(generate_geometric(g));
    shift += (drifted.l1.value - held.l1.value) / held.l1.sigma / 100;
  }
  std::printf("q2 drift 1e-3 rad: mean shift of L1 %.3f sigma\n", shift);
  EXPECT_LT(std::abs(shift), 0.3);
}

TEST(RefusedData, GeometricAngleColumnsMustShowTheMotion) {
  GeometricGeneratorSettings g;
  auto m = generate_geometric(g);
  auto constant = m;
  for (auto& p : constant.q1_circle) p.q_rad(0) = 0.2;
  std::string e = refusal([&] { (void)identify_geometry(constant); });
  EXPECT_NE(e.find("q1_circle.q1_rad = span 0 rad from the first point to the last"), std::string::npos) << e;
  EXPECT_NE(e.find("must turn by at least 0.1 rad on q1_circle"), std::string::npos) << e;
  // q2 logged in degrees: a span of 40 against the 0.698 rad the tool turned.
  auto degrees = m;
  for (auto& p : degrees.q2_circle) p.q_rad(1) /= kDegToRad;
  e = refusal([&] { (void)identify_geometry(degrees); });
  EXPECT_NE(e.find("q2_circle.q2_rad = span 39.998"), std::string::npos) << e;
  EXPECT_NE(e.find("must match the angle the tool turned about the fitted centre, 0.6979"), std::string::npos) << e;
  // The generated data pass: tracker noise changes the turned angle by far
  // less than the tolerance.
  EXPECT_EQ(refusal([&] { (void)identify_geometry(m); }), "");
}

}  // namespace
}  // namespace flextune::identification

namespace flextune::identification {
namespace {

TEST(RefusedData, DynamicMovesTooShortForTheFilterAreRefusedNamingWhy) {
  // At 1 Hz the filters smear a start or a stop over 2.47 s, and no sample
  // of these moves (4 s fast moves between rests, low-speed ones that come
  // to a stop every 4 s) is that far from one. The message says so and
  // what to change, instead of "not excited".
  DynamicSettings s;
  s.cutoff_Hz = 1;
  const std::string message = refusal([&] { identify_dynamics(generate_dynamic_rigid({}), s); });
  std::printf("%s\n", message.c_str());
  EXPECT_NE(message.find("equations"), std::string::npos) << message;
  EXPECT_NE(message.find("within the filter's reach of a joint at rest (2.466 s at cutoff_Hz = 1"), std::string::npos)
      << message;
  EXPECT_NE(message.find("raise cutoff_Hz"), std::string::npos) << message;
}

}  // namespace
}  // namespace flextune::identification
