// Modal analysis with the motors locked (paper eq. 4): det(K - A(q2) w^2) = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "flextune/kdl_chain_arm.hpp"
#include "flextune/modal.hpp"
#include "paper_robot.hpp"

namespace flextune {
namespace {

TEST(Modal, FrequenciesSolveTheCharacteristicEquation) {
  const InertialConstants inertia = inertial_constants(test::paper_robot_parameters());
  const Vec2 k{test::kK1, test::kK2};
  const Mat2 kmat = k.asDiagonal();
  for (double q2_deg : {0.0, 45.0, 90.0}) {
    const double q2 = q2_deg * kDegToRad;
    const ModalResult r = natural_frequencies(inertia, k, q2);
    EXPECT_LT(r.frequencies_Hz[0], r.frequencies_Hz[1]) << q2_deg;  // ascending
    EXPECT_GT(r.frequencies_Hz[0], 0.0);
    const Mat2 a = mass_matrix(inertia, q2);
    for (size_t i = 0; i < 2; ++i) {
      const double w = 2 * kPi * r.frequencies_Hz[i];
      // det(K - A w^2) is a quadratic in w^2 whose terms are of size det K = k1 k2;
      // a root computed to double precision leaves a residual of ~1e-12 of that.
      EXPECT_LT(std::abs((kmat - a * w * w).determinant()), 1e-9 * k(0) * k(1)) << q2_deg << " mode " << i;
      // The mode shape solves (K - A w^2) v = 0.
      const Vec2 v = r.mode_shapes[i];
      EXPECT_NEAR(v.norm(), 1.0, 1e-12);
      EXPECT_LT(((kmat - a * w * w) * v).norm(), 1e-8 * k(0));
    }
    // Closed form, written out independently: det A x^2 - (k1 a22 + k2 a11) x + k1 k2 = 0, x = w^2.
    const double det_a = a.determinant();
    const double b = k(0) * a(1, 1) + k(1) * a(0, 0);
    const double disc = std::sqrt(b * b - 4 * det_a * k(0) * k(1));
    const double f_low = std::sqrt((b - disc) / (2 * det_a)) / (2 * kPi);
    const double f_high = std::sqrt((b + disc) / (2 * det_a)) / (2 * kPi);
    EXPECT_NEAR(r.frequencies_Hz[0], f_low, 1e-9 * f_low);
    EXPECT_NEAR(r.frequencies_Hz[1], f_high, 1e-9 * f_high);
  }
}

TEST(Modal, ExtendedArmIsCloseToTheMeasuredFirstMode) {
  // Table 1: extended arm 20.33 Hz and 81.96 Hz. The identified model gives
  // 20.66 Hz and 91.1 Hz: the first mode within 2 %, the second within 12 %.
  // (At q2 = 90 deg the model gives 22.8 / 62.2 Hz against 31.98 / 75.01 Hz
  // measured: the locked-motor model does not follow the configuration
  // dependence of Table 1; this test only pins the extended arm.)
  const ModalResult r = natural_frequencies(inertial_constants(test::paper_robot_parameters()),
                                            {test::kK1, test::kK2}, 0.0);
  EXPECT_NEAR(r.frequencies_Hz[0], 20.33, 0.02 * 20.33);
  EXPECT_NEAR(r.frequencies_Hz[1], 81.96, 0.12 * 81.96);
}

TEST(Modal, DecoupledTwoMassCase) {
  // With beta = -delta and q2 = 0 the coupling a12 = delta + beta cos q2 vanishes:
  // A = diag(alpha - 2 delta, delta), so w_i = sqrt(k_i / a_ii) exactly.
  InertialConstants c;
  c.alpha_kg_m2 = 3.0;
  c.delta_kg_m2 = 0.5;
  c.beta_kg_m2 = -0.5;
  const Mat2 a = mass_matrix(c, 0.0);
  ASSERT_EQ(a(0, 1), 0.0);
  const Vec2 k{8.0, 200.0};
  const ModalResult r = natural_frequencies(c, k, 0.0);
  const double w1 = std::sqrt(8.0 / 2.0), w2 = std::sqrt(200.0 / 0.5);  // 2 and 20 rad/s
  EXPECT_NEAR(r.frequencies_Hz[0], w1 / (2 * kPi), 1e-12);
  EXPECT_NEAR(r.frequencies_Hz[1], w2 / (2 * kPi), 1e-12);
  // Mode shapes are the unit axes (up to sign).
  EXPECT_NEAR(std::abs(r.mode_shapes[0](0)), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(r.mode_shapes[1](1)), 1.0, 1e-12);
  // Swapping the stiffnesses swaps the order, which must stay ascending.
  const ModalResult swapped = natural_frequencies(c, {400.0, 0.5}, 0.0);  // sqrt(200) = 14.1, 1 rad/s
  EXPECT_NEAR(swapped.frequencies_Hz[0], 1.0 / (2 * kPi), 1e-12);
  EXPECT_NEAR(swapped.frequencies_Hz[1], std::sqrt(200.0) / (2 * kPi), 1e-12);
}

TEST(Modal, DampingFromRatio) {
  // c = 2 zeta sqrt(k a): 2 * 0.5 * sqrt(4 * 1) = 2.
  EXPECT_DOUBLE_EQ(damping_from_ratio(0.5, 4.0, 1.0), 2.0);
  // Joint 1 with the measured 9.51 % and a = 2.3418 kg m^2 (extended arm):
  // 2 * 0.0951 * sqrt(124743 * 2.3418) = 0.1902 * 540.484 = 102.80 N m s/rad.
  EXPECT_NEAR(damping_from_ratio(0.0951, 124743.0, 2.3418), 0.1902 * std::sqrt(124743.0 * 2.3418), 1e-12);
  EXPECT_NEAR(damping_from_ratio(0.0951, 124743.0, 2.3418), 102.80, 0.01);
}

TEST(Modal, GravityStiffensAHangingLinkAndSoftensARaisedOne) {
  // One link about a horizontal axis (y), its centre of mass l along x at
  // q = 0: z = -l sin q, U = -m g l sin q, g(q) = -m g l cos q and
  // dg/dq = m g l sin q. Locked motor: w^2 = (k + m g l sin q) / (I + m l^2),
  // stiffer hanging (q = 90 deg), softer standing (-90 deg), unchanged level.
  const double m = 2.0, l = 0.3, i_com = 0.01, k = 500, g = KdlChainArm::kGravity_m_per_s2;
  const std::string urdf = R"(<robot name="pendulum">
  <link name="base"/>
  <joint name="axis" type="continuous">
    <parent link="base"/><child link="link"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="link">
    <inertial><origin xyz="0.3 0 0" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
</robot>)";
  const KdlChainArm arm(urdf, "base", "link");
  for (const double q_deg : {90.0, -90.0, 0.0, 30.0}) {
    const double q = q_deg * kDegToRad;
    const JointVector pose = JointVector::Constant(1, q);
    EXPECT_NEAR(gravity_stiffness(arm, pose)(0, 0), m * g * l * std::sin(q), 1e-7) << q_deg;
    const ArmModes modes = locked_motor_modes(arm, JointVector::Constant(1, k), pose);
    const double expected_Hz = std::sqrt((k + m * g * l * std::sin(q)) / (i_com + m * l * l)) / (2 * kPi);
    EXPECT_NEAR(modes.frequencies_Hz(0), expected_Hz, 1e-9 * expected_Hz) << q_deg;
  }
  // Springs too soft to hold it upright: the mode that gravity turns over is at 0 Hz, not NaN.
  const ArmModes over = locked_motor_modes(arm, JointVector::Constant(1, 1.0), JointVector::Constant(1, -kPi / 2));
  EXPECT_EQ(over.frequencies_Hz(0), 0.0);
}

}  // namespace
}  // namespace flextune
