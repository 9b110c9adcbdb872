// The KDL model of a URDF's chain (kdl_chain_arm.hpp) against the known
// answer of the paper's closed forms (issue 17 point 1): the SCARA's URDF
// (presets/robots/urdf/scara-s600.urdf) gives the mass matrix, the Coriolis
// and centrifugal torques, the tip, its Jacobian and the joint positions of
// TwoLinkPlanarArm to round-off, their derivatives to the differences'
// accuracy, no gravity torque about its vertical axes, and the same plant.
// Bad documents and chains are refused by field.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "flextune/kdl_chain_arm.hpp"
#include "flextune/plant.hpp"
#include "paper_robot.hpp"
#include "shipped_robots.hpp"
#include "validation_issues.hpp"

namespace flextune {
namespace {

std::string scara_urdf() { return test::shipped_urdf("scara-s600.urdf"); }

TwoLinkPlanarArm closed_forms(double mass_scale = 1.0) {
  return {inertial_constants(test::paper_robot_parameters(), mass_scale), {test::kL1, test::kL2}};
}

double relative(const JointMatrix& a, const JointMatrix& b) { return (a - b).norm() / (1 + b.norm()); }

struct State {
  JointVector q, dq;
};
State random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-3.0, 3.0), speed(-8.0, 8.0);
  return {JointVector{angle(rng), angle(rng)}, JointVector{speed(rng), speed(rng)}};
}

TEST(KdlChainArm, TheScarasUrdfIsThePapersClosedFormsToRoundOff) {
  const KdlChainArm kdl(scara_urdf(), "base", "tool");
  const TwoLinkPlanarArm paper = closed_forms();
  ASSERT_EQ(kdl.joint_count(), 2);
  std::mt19937 rng(3);
  double worst_mass = 0, worst_bias = 0, worst_tip = 0, worst_jacobian = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const auto [q, dq] = random_state(rng);
    worst_mass = std::max(worst_mass, relative(kdl.mass_matrix(q), paper.mass_matrix(q)));
    worst_bias = std::max(worst_bias, relative(kdl.bias_torque(q, dq), paper.bias_torque(q, dq)));
    worst_tip = std::max(worst_tip, (kdl.tip_position(q) - paper.tip_position(q)).norm());
    worst_jacobian = std::max(worst_jacobian, (kdl.tip_jacobian(q) - paper.tip_jacobian(q)).norm());
    const auto points = kdl.joint_positions(q), expected = paper.joint_positions(q);
    ASSERT_EQ(points.size(), expected.size());
    for (size_t i = 0; i < points.size(); ++i) EXPECT_LT((points[i] - expected[i]).norm(), 1e-15) << i;
    EXPECT_LT(kdl.gravity_torque(q).norm(), 1e-12);  // both axes vertical
  }
  ::testing::Test::RecordProperty("worst_relative_mass_matrix", format_number(worst_mass));
  ::testing::Test::RecordProperty("worst_relative_bias_torque", format_number(worst_bias));
  EXPECT_LT(worst_mass, 1e-14);
  EXPECT_LT(worst_bias, 1e-14);
  EXPECT_LT(worst_tip, 1e-15);       // m
  EXPECT_LT(worst_jacobian, 1e-15);  // m/rad
}

TEST(KdlChainArm, ItsDifferencesMatchTheClosedFormsDerivatives) {
  const KdlChainArm kdl(scara_urdf(), "base", "tool");
  const TwoLinkPlanarArm paper = closed_forms();
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const auto [q, dq] = random_state(rng);
    for (int k = 0; k < 2; ++k) EXPECT_LT(relative(kdl.mass_matrix_derivative(q, k), paper.mass_matrix_derivative(q, k)), 1e-8);
    EXPECT_LT(relative(kdl.bias_torque_position_jacobian(q, dq), paper.bias_torque_position_jacobian(q, dq)), 1e-8);
    EXPECT_LT(relative(kdl.bias_torque_velocity_jacobian(q, dq), paper.bias_torque_velocity_jacobian(q, dq)), 1e-13);
  }
  // The inverse dynamics' time derivatives along the paper's septic move, against rigid_torque_derivatives.
  const PointToPointMove move(test::paper_start(), test::paper_goal(), {test::kVmax1, test::kVmax2},
                              {test::kAmax1, test::kAmax2}, 0.0, 0.0, MoveProfile::septic);
  for (int i = 1; i < 40; ++i) {
    const JointReference r = move.at(move.duration_s() * i / 40.0);
    const RigidTorqueDerivatives a = kdl.inverse_dynamics_rates(r), b = paper.inverse_dynamics_rates(r);
    EXPECT_LT(relative(a.torque_N_m, b.torque_N_m), 1e-14);
    EXPECT_LT(relative(a.rate_N_m_per_s, b.rate_N_m_per_s), 1e-7);
    EXPECT_LT(relative(a.second_rate_N_m_per_s2, b.second_rate_N_m_per_s2), 1e-6);
  }
}

TEST(KdlChainArm, AnInertiaErrorScalesTheMassMatrix) {
  const KdlChainArm heavier(scara_urdf(), "base", "tool", 1.1);
  const TwoLinkPlanarArm paper = closed_forms(1.1);
  const JointVector q{0.3, -1.2};
  EXPECT_LT(relative(heavier.mass_matrix(q), paper.mass_matrix(q)), 1e-14);
}

TEST(KdlChainArm, ThePlantOnItIsThePlantOnTheClosedForms) {
  const RobotModel robot(test::paper_robot_parameters());
  const JointDrives drives{robot.stiffness(), robot.damping(), robot.dry_friction(), robot.viscous_friction()};
  const FlexibleJointPlant on_kdl(std::make_shared<KdlChainArm>(scara_urdf(), "base", "tool"), drives, {});
  const FlexibleJointPlant on_closed_forms(std::make_shared<TwoLinkPlanarArm>(closed_forms()), drives, {});
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> draw(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> y(static_cast<size_t>(on_kdl.state_size()));
    for (double& v : y) v = draw(rng);
    const JointVector torque{50 * draw(rng), 20 * draw(rng)};
    std::vector<double> a(y.size()), b(y.size());
    on_kdl.derivative(y, torque, a);
    on_closed_forms.derivative(y, torque, b);
    for (size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-9 * (1 + std::abs(b[i]))) << i;
  }
}

TEST(KdlChainArm, BadDocumentsAndChainsAreRefusedByField) {
  const auto field_of = [](const std::string& xml, const std::string& base, const std::string& tip) {
    const auto issues = test::issues_thrown_by([&] { KdlChainArm(xml, base, tip); });
    return issues.empty() ? std::string("no error") : issues.front().field;
  };
  const std::string scara = scara_urdf();
  EXPECT_EQ(field_of("<robot", "base", "tool"), "urdf");
  EXPECT_EQ(field_of(scara, "base", "gripper"), "urdf.tip_link");
  EXPECT_EQ(field_of(scara, "ground", "tool"), "urdf.base_link");
  EXPECT_EQ(field_of(scara, "link2", "link1"), "urdf.base_link");  // not an ancestor
  EXPECT_EQ(field_of(scara, "link2", "tool"), "urdf");              // no moving joint between them
  std::string prismatic = scara;
  prismatic.replace(prismatic.find(R"(name="axis2" type="continuous")"), 30, R"(name="axis2" type="prismatic" )");
  prismatic.replace(prismatic.find("<axis xyz=\"0 0 1\"/>\n  </joint>\n  <link name=\"link2\">"), 20,
                    R"(<limit effort="1" velocity="1"/>)");
  EXPECT_EQ(field_of(prismatic, "base", "tool"), "urdf.joints.axis2");
  EXPECT_EQ(field_of(scara, "base", "link1"), "no error");  // one joint: the first link alone
  // urdfdom's own words reach the refusal (instead of stderr), and a refused document is not kept.
  for (int attempt = 0; attempt < 2; ++attempt) {
    const auto issues = test::issues_thrown_by([] { KdlChainArm("<robot><link name=\"base\"/></robot>", "base", "base"); });
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_NE(issues.front().limit.find("(urdfdom: "), std::string::npos) << issues.front().limit;
  }
}

}  // namespace
}  // namespace flextune
