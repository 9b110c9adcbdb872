// A robot of any number of joints (issue 14 point 5): its parameters are
// validated joint by joint, its links become the two-link closed forms for
// two joints and a PlanarSerialArm otherwise, with the plant and the law's
// model built from them. Scenarios of any arm: test_scenario_of_any_arm.cpp.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "flextune/arm_model.hpp"
#include "flextune/controller.hpp"
#include "flextune/errors.hpp"
#include "flextune/plant.hpp"
#include "flextune/robot.hpp"
#include "flextune/scenario.hpp"
#include "paper_robot.hpp"
#include "planar_arms.hpp"
#include "validation_issues.hpp"

namespace flextune {
namespace {

using test::has_field;

/// The issues a parameter set raises, empty when valid.
std::vector<ValidationIssue> issues_of(const RobotParameters& p) {
  return test::issues_thrown_by([&] { validate_robot_parameters(p); });
}

TEST(RobotOfAnyArm, AThreeJointRobotIsAChainOfItsLinksWithItsDrives) {
  const RobotModel robot(test::three_joint_robot());
  ASSERT_EQ(robot.joint_count(), 3);
  const auto arm = make_arm(robot.parameters());
  ASSERT_EQ(arm->joint_count(), 3);
  const PlanarSerialArm by_hand({{test::kL1, test::kLc1, test::kM1, test::kI1},
                                 {test::kL2, test::kLc2, test::kM2, test::kI2},
                                 {0.12, 0.05, 1.5, 0.004}});
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q{angle(rng), angle(rng), angle(rng)};
    EXPECT_LT((arm->mass_matrix(q) - by_hand.mass_matrix(q)).norm(), 1e-15 * by_hand.mass_matrix(q).norm());
    EXPECT_LT((arm->tip_position(q) - by_hand.tip_position(q)).norm(), 1e-15);
  }
  const FlexibleJointPlant plant(robot, PlantSettings{JointVector::Zero(3)});
  EXPECT_EQ(plant.state_size(), 9);
  EXPECT_EQ(plant.drives().stiffness_N_m_per_rad, (JointVector{test::kK1, test::kK2, 2500.0}));
  // The paper's two joints stay the closed forms.
  EXPECT_NE(dynamic_cast<const TwoLinkPlanarArm*>(make_arm(test::paper_robot_parameters()).get()), nullptr);
}

TEST(RobotOfAnyArm, TheLawsModelScalesEveryMassAndInertiaOfAnyArm) {
  // A(q) is linear in the masses and inertias: +10 % on them is 1.1 A.
  const RobotModel robot(test::three_joint_robot());
  ModelErrorPercent error;
  error.inertia = 10;
  error.stiffness = -5;
  const ControllerModel model = make_controller_model(robot, error);
  const auto truth = make_arm(robot.parameters());
  const JointVector q{0.3, -0.8, 1.2};
  EXPECT_LT((model.arm->mass_matrix(q) - 1.1 * truth->mass_matrix(q)).norm(), 1e-14 * truth->mass_matrix(q).norm());
  EXPECT_LT((model.stiffness - 0.95 * robot.stiffness()).norm(), 1e-9);
  EXPECT_NO_THROW(check_controller_model(model));
  // The printed eq. 2's Lc1 in the coupling terms is a two-link notion: refused by field for three.
  try {
    make_controller_model(robot, {}, 0.12);
    ADD_FAILURE() << "a coupling distance on three joints was accepted";
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.issues().front().field, "model_coupling_com_distance_m");
  }
}

TEST(RobotOfAnyArm, ParametersAreCheckedJointByJointForAnyCount) {
  RobotParameters none = test::paper_robot_parameters();
  none.joints.clear();
  EXPECT_TRUE(has_field(issues_of(none), "robot.joints"));
  RobotParameters too_many = test::paper_robot_parameters();
  too_many.joints.resize(kMaxJoints + 1, too_many.joints[0]);
  EXPECT_TRUE(has_field(issues_of(too_many), "robot.joints"));
  RobotParameters heavy = test::three_joint_robot();
  heavy.joints[2].mass_kg = -1;
  EXPECT_TRUE(has_field(issues_of(heavy), "robot.joints[2].mass_kg"));
  // Joint 3's own inertia about its axis must be positive, as joint 2's is for two links.
  RobotParameters point = test::three_joint_robot();
  point.joints[2].com_distance_m = 0;
  point.joints[2].inertia_kg_m2 = 0;
  const auto issues = issues_of(point);
  ASSERT_TRUE(has_field(issues, "robot.joints[2].inertia_kg_m2"));
  EXPECT_EQ(issues.front().limit, "m3 Lc3^2 + I3 must be > 0 for a positive definite inertia matrix");
  EXPECT_TRUE(issues_of(test::three_joint_robot()).empty());
}

}  // namespace
}  // namespace flextune
