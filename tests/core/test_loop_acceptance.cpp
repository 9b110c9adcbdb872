// The Jm = 0 torque/speed loop (algebraic_loop.cpp) accepts its last Newton
// step without evaluating the law there when the step's contraction
// predicts a residual a tenth of the tolerance. Checked on the shipped
// six-axis PUMA 560 (links by KDL, whose Newton matrices take the Coriolis
// form at a rounded pose) for rigid computed torque and MBC, with and
// without dry friction, over 300 random states each: the accepted speed
// and torque are the loop's root to its tolerance (the plant's dead zone
// gives that speed for that torque, and the law gives that torque at that
// speed), and the shortcut is what most solves take.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "flextune/algebraic_loop.hpp"
#include "flextune/kdl_chain_arm.hpp"
#include "flextune/mbc_controller.hpp"
#include "flextune/plant.hpp"
#include "flextune/rigid_controller.hpp"
#include "shipped_robots.hpp"

namespace flextune {
namespace {

using test::random_vector;

constexpr int kJoints = 6;

/// Drives of the order of the PUMA's robot file (N m/rad, N m s/rad, N m).
JointDrives puma_drives(bool dry_friction) {
  JointDrives d;
  d.stiffness_N_m_per_rad = JointVector{3e5, 4e5, 1.5e5, 2e4, 2e4, 1e4};
  d.damping_N_m_s_per_rad = JointVector{60, 80, 30, 4, 4, 2};
  d.viscous_friction_N_m_s_per_rad = JointVector{5, 10, 4, 1, 1, 0.5};
  d.dry_friction_N_m = dry_friction ? JointVector{4, 6, 3, 1, 1, 0.5} : JointVector::Zero(kJoints);
  return d;
}

/// The law's model: the plant's arm and drives, its dry friction when `with_dry_friction`.
ControllerModel model_of(const std::shared_ptr<const ArmModel>& arm, const JointDrives& d, bool with_dry_friction) {
  ControllerModel m;
  m.arm = arm;
  m.stiffness = d.stiffness_N_m_per_rad;
  m.damping = d.damping_N_m_s_per_rad;
  m.viscous_friction = d.viscous_friction_N_m_s_per_rad;
  m.dry_friction = with_dry_friction ? d.dry_friction_N_m : JointVector::Zero(kJoints);
  return m;
}

struct Case {
  std::string name;
  bool plant_dry_friction;
  bool law_dry_friction;
};

class LoopAcceptance : public ::testing::TestWithParam<Case> {};

TEST_P(LoopAcceptance, AnAnswerAcceptedOnItsPredictionIsTheLoopsRoot) {
  const Case c = GetParam();
  const auto arm = std::make_shared<const KdlChainArm>(test::shipped_urdf("puma560.urdf"), "base", "tool");
  const JointDrives drives = puma_drives(c.plant_dry_friction);
  const FlexibleJointPlant plant(arm, drives, PlantSettings{JointVector::Zero(kJoints)});
  const ControllerModel model = model_of(arm, drives, c.law_dry_friction);
  const JointVector start{0.0, 0.7854, 3.1416, 0.0, 0.7854, 0.0}, goal{0.8, 0.4, 2.7, 0.6, 1.2, 0.5};
  const PointToPointMove move(start, goal, JointVector::Constant(kJoints, 2.0), JointVector::Constant(kJoints, 8.0));
  const double wd = 5.0 / 0.05;  // eq. 9 at t_r5% = 50 ms (1/s)
  const AccelerationGains gains{JointVector::Constant(kJoints, wd * wd), JointVector::Constant(kJoints, 2 * wd)};
  const RigidController rigid(model, gains, move);
  const MbcController mbc(model, gains, move, DeflectionRate::implicit);

  std::mt19937 rng(31);
  for (const Controller* law : {static_cast<const Controller*>(&rigid), static_cast<const Controller*>(&mbc)}) {
    // MBC with the plant's dry friction but none in its model: a state or
    // two whose loop the semi-smooth Newton iteration does not solve (as
    // before the shortcut; a run's step is then cut), counted.
    int predicted = 0, solves = 0, unsolved = 0;
    for (int trial = 0; trial < 300; ++trial) {
      // Near the reference, as a run's states are: 10 mrad and 0.1 rad/s
      // off it, the deflections 1e-4 rad off those that hold the pose (a
      // ringing joint's: 30 N m on the first).
      const double t = std::uniform_real_distribution<double>(0, 2)(rng);
      const JointReference r = move.at(t);
      PlantState s = plant.at_rest(r.q_rad + random_vector(rng, kJoints, 1e-2));
      s.q += random_vector(rng, kJoints, 1e-4);
      s.dqe = r.dq_rad_per_s + random_vector(rng, kJoints, 0.1);
      std::vector<double> y(static_cast<size_t>(plant.state_size()));
      plant.pack(s, y);
      std::vector<double> xc(static_cast<size_t>(law->state_size()));
      for (double& v : xc) v = std::uniform_real_distribution<double>(-1e-5, 1e-5)(rng);
      // Started from the link speed, as a run's right-hand side is, and
      // from that answer moved by 1e-4 rad/s, as a difference Jacobian's
      // columns are (simulation.cpp, evaluate_continuous_near).
      const LoopSolution first = solve_motor_speed_loop(plant, *law, t, y, xc, s.dqe);
      if (!first.converged) {
        ++unsolved;
        continue;
      }
      const JointVector near = first.measurement.dq_rad_per_s + random_vector(rng, kJoints, 1e-4);
      for (const LoopSolution& sol : {first, solve_motor_speed_loop(plant, *law, t, y, xc, near)}) {
        ASSERT_TRUE(sol.converged) << c.name << " trial " << trial;
        ++solves;
        if (sol.predicted) ++predicted;
        const JointVector& dq = sol.measurement.dq_rad_per_s;
        const JointVector& torque = sol.output.torque_N_m;
        // The plant's dead zone gives this speed for this torque (rad/s)...
        EXPECT_LT((plant.motor_speed(y, torque) - dq).norm(), 1e-12 * (1 + dq.norm()))
            << c.name << " trial " << trial;
        // ...and the law this torque at this speed (N m); MBC's compute
        // solves its own unknown at the speed, to its tolerance.
        const ControlOutput again = law->compute(sol.measurement, xc);
        ASSERT_TRUE(again.ok) << c.name << " trial " << trial;
        EXPECT_LT((again.torque_N_m - torque).norm(), 1e-10 * (1 + torque.norm())) << c.name << " trial " << trial;
      }
    }
    const std::string name = c.name + (law == &rigid ? "_rigid" : "_mbc");
    RecordProperty(name + "_predicted", predicted);
    RecordProperty(name + "_solves", solves);
    RecordProperty(name + "_unsolved", unsolved);
    // Measured (ctest -R LoopAcceptance, the test's properties): the rigid
    // law accepts 480, 495 and 480 of its 600 solves on their prediction
    // (smooth, the plant's dry friction, both's), MBC 2, 138 and 2 (its
    // start is a worse guess: three evaluations, the third confirming); MBC
    // leaves 17 of 300 states unsolved with the plant's dry friction alone,
    // as many as with the shortcut switched off.
    EXPECT_LE(unsolved, c.plant_dry_friction && !c.law_dry_friction && law == &mbc ? 20 : 0) << name;
    if (law == &rigid) {
      EXPECT_GT(predicted, solves / 4) << name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Puma, LoopAcceptance,
                         ::testing::Values(Case{"smooth", false, false}, Case{"plant_dry_friction", true, false},
                                           Case{"both_dry_friction", true, true}),
                         [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

}  // namespace
}  // namespace flextune
